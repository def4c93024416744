#include "src/sim/sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "src/sim/results.h"
#include "src/sim/sweep_stats.h"

namespace teleopsim::sim {
namespace fs = std::filesystem;
using nlohmann::ordered_json;

fs::path SweepRunDir(const fs::path& out, const std::string& label, long long seed) {
  return (label.empty() ? out : out / label) / ("seed_" + std::to_string(seed));
}

namespace {

void AddOnce(std::vector<std::string>& order, const std::string& item) {
  if (std::find(order.begin(), order.end(), item) == order.end()) order.push_back(item);
}

const RunResult* FindMode(const std::vector<RunResult>& runs, Mode mode) {
  for (const auto& r : runs)
    if (r.mode == mode) return &r;
  return nullptr;
}

ordered_json StatsJson(const SampleStats& st) {
  return {{"n", st.n},
          {"mean_rms_lateral_m", Round(st.mean, 4)},
          {"std_rms_lateral_m", Round(st.stddev, 4)},
          {"ci95_low_m", Round(st.ci95_low, 4)},
          {"ci95_high_m", Round(st.ci95_high, 4)}};
}

// The samples of one grid point, gathered over its seeds.
struct PointSamples {
  int runs = 0;
  std::vector<std::string> section_ids, mode_order;
  std::map<std::string, std::map<std::string, std::vector<double>>> rms;  // mode -> section -> RMS
  std::map<std::string, std::vector<double>> overall;                     // mode -> overall RMS
  std::map<std::string, int> completed;                                   // mode -> runs completed
  std::map<std::string, int> srpt_beats_smith, compared;                  // section -> count
};

PointSamples Gather(const SweepPoint& point, const std::vector<long long>& seeds, const fs::path& out) {
  PointSamples p;
  for (long long seed : seeds) {
    const std::optional<std::vector<RunResult>> runs =
        LoadSummary(SweepRunDir(out, point.label, seed).string());
    if (!runs) continue;
    ++p.runs;
    for (const RunResult& r : *runs) {
      const std::string mode = ModeName(r.mode);
      AddOnce(p.mode_order, mode);
      p.overall[mode].push_back(r.overall.rms_lateral_m);
      p.completed[mode] += r.completed ? 1 : 0;
      for (const auto& sec : r.sections) {
        AddOnce(p.section_ids, sec.range.id);
        if (sec.metrics.covered_m > 0) p.rms[mode][sec.range.id].push_back(sec.metrics.rms_lateral_m);
      }
    }
    const RunResult* smith = FindMode(*runs, Mode::kSmith);
    const RunResult* srpt = FindMode(*runs, Mode::kSrpt);
    if (smith && srpt) {
      for (std::size_t i = 0; i < smith->sections.size() && i < srpt->sections.size(); ++i) {
        const SectionResult& a = smith->sections[i];
        const SectionResult& b = srpt->sections[i];
        if (!a.metrics.complete || !b.metrics.complete) continue;
        ++p.compared[a.range.id];
        if (b.metrics.rms_lateral_m < a.metrics.rms_lateral_m) ++p.srpt_beats_smith[a.range.id];
      }
    }
  }
  return p;
}

}  // namespace

SweepAggregate AggregateSweep(const std::vector<SweepPoint>& grid, const std::vector<long long>& seeds,
                              const fs::path& out) {
  SweepAggregate agg;
  agg.json["seeds"] = seeds;
  ordered_json groups = ordered_json::array();
  std::ostringstream os;
  for (std::size_t gi = 0; gi < grid.size(); ++gi) {
    const std::string& label = grid[gi].label;
    PointSamples p = Gather(grid[gi], seeds, out);
    ordered_json g;
    if (!label.empty()) g["vary"] = label;
    g["runs"] = p.runs;
    ordered_json modes = ordered_json::object();
    os << "\n## " << (label.empty() ? "all runs" : label) << " (" << p.runs << " seeds)\n\n";
    os << "RMS lateral deviation [m]: mean +- std [95 % CI]\n\n| mode | completed |";
    for (const auto& id : p.section_ids) os << " " << id << " |";
    os << " overall |\n|---|---|";
    for (std::size_t i = 0; i <= p.section_ids.size(); ++i) os << "---|";
    os << "\n";
    char buf[128];
    for (const auto& mode : p.mode_order) {
      ordered_json mj;
      mj["completed"] = p.completed[mode];
      ordered_json secs = ordered_json::array();
      os << "| " << mode << " | " << p.completed[mode] << "/" << p.runs << " |";
      for (const auto& id : p.section_ids) {
        const SampleStats st = ComputeStats(p.rms[mode][id]);
        ordered_json sj = {{"id", id}};
        sj.update(StatsJson(st));
        secs.push_back(sj);
        std::snprintf(buf, sizeof buf, " %.3f +- %.3f [%.3f, %.3f] |", st.mean, st.stddev, st.ci95_low,
                      st.ci95_high);
        os << (st.n ? buf : " - |");
      }
      const SampleStats ov = ComputeStats(p.overall[mode]);
      mj["overall"] = StatsJson(ov);
      std::snprintf(buf, sizeof buf, " %.3f +- %.3f |\n", ov.mean, ov.stddev);
      os << buf;
      mj["sections"] = secs;
      modes[mode] = mj;
    }
    g["modes"] = modes;
    if (!p.compared.empty()) {
      ordered_json beat = ordered_json::object();
      os << "\nSRPT below Smith (runs where both completed the section):";
      for (const auto& id : p.section_ids) {
        if (!p.compared.count(id)) continue;
        beat[id] = {{"srpt_better", p.srpt_beats_smith[id]}, {"compared", p.compared[id]}};
        os << " " << id << " " << p.srpt_beats_smith[id] << "/" << p.compared[id] << ";";
      }
      os << "\n";
      g["srpt_beats_smith"] = beat;
    }
    groups.push_back(g);
    if (gi == 0) {  // bar chart of the first grid point
      agg.bar_modes = p.mode_order;
      for (const auto& id : p.section_ids) {
        render::BarGroup bg;
        bg.section = id;
        for (const auto& mode : p.mode_order) {
          const SampleStats st = ComputeStats(p.rms[mode][id]);
          bg.values.push_back(st.n ? st.mean : std::nan(""));
          bg.errors.push_back(st.n > 1 ? st.ci95_high - st.mean : std::nan(""));
        }
        agg.bars.push_back(bg);
      }
    }
  }
  agg.json["groups"] = groups;
  agg.markdown = os.str();
  return agg;
}

void WriteSweepResults(const SweepAggregate& aggregate, const std::string& scenario, const fs::path& out) {
  ordered_json j = aggregate.json;
  j["scenario"] = scenario;
  fs::create_directories(out);
  std::ofstream(out / "sweep.json") << j.dump(2) << "\n";
  std::ofstream(out / "sweep.md") << "# Sweep of " << scenario << "\n" << aggregate.markdown;
  if (!aggregate.bars.empty())
    render::RenderRmsBars(aggregate.bar_modes, aggregate.bars, (out / "rms_by_section.png").string(),
                          "RMS lateral deviation by section, mean and 95 % CI over seeds");
}

}  // namespace teleopsim::sim
