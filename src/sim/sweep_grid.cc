#include "src/sim/sweep_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "common/errors.h"
#include "src/render/heatmap.h"
#include "src/sim/results.h"

namespace teleopsim::sim {
namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool ParseNumber(const std::string& s, double* v) {
  if (s.empty()) return false;
  char* end = nullptr;
  *v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(*v);
}

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::stringstream ss(s);
  while (std::getline(ss, item, sep)) out.push_back(item);
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

void AddOnce(std::vector<std::string>& order, const std::string& item) {
  if (std::find(order.begin(), order.end(), item) == order.end()) order.push_back(item);
}

// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string Num(double v, int decimals) {
  if (!std::isfinite(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, Round(v, decimals));
  return buf;
}

// Mean, std and CI half-width as CSV fields (std and CI only with n >= 2).
std::string StatsFields(const SampleStats& s) {
  if (s.n == 0) return ",,";
  if (s.n < 2) return Num(s.mean, 4) + ",,";
  return Num(s.mean, 4) + "," + Num(s.stddev, 4) + "," + Num(s.ci95_high - s.mean, 4);
}

const RunResult* FindMode(const std::vector<RunResult>& runs, Mode mode) {
  for (const auto& r : runs)
    if (r.mode == mode) return &r;
  return nullptr;
}

}  // namespace

std::string FormatVaryNumber(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.12g", v == 0.0 ? 0.0 : v);
  return buf;
}

std::vector<std::string> ParseVaryValues(const std::string& text) {
  std::vector<std::string> values;
  if (text.find(':') != std::string::npos) {
    const std::vector<std::string> p = Split(text, ':');
    double a = 0, b = 0, step = 0;
    if (p.size() != 3 || !ParseNumber(p[0], &a) || !ParseNumber(p[1], &b) || !ParseNumber(p[2], &step))
      throw InputError("", "--vary", "a range is start:stop:step, three numbers; got '" + text + "'");
    if (!(step > 0)) throw InputError("", "--vary", "the step of '" + text + "' must be > 0");
    if (b < a) throw InputError("", "--vary", "the range '" + text + "' ends before it starts");
    // Points a + i step up to b, b itself included when within 1e-9 step of a point.
    const double count = std::floor((b - a) / step + 1e-9) + 1;
    if (count > kMaxVaryValues)
      throw InputError("", "--vary",
                       "'" + text + "' has more than " + std::to_string(kMaxVaryValues) + " values");
    for (int i = 0; i < static_cast<int>(count); ++i) values.push_back(FormatVaryNumber(a + i * step));
    return values;
  }
  for (const std::string& item : Split(text, ',')) {
    if (item.empty()) throw InputError("", "--vary", "empty value in '" + text + "'");
    values.push_back(item);
  }
  if (values.empty()) throw InputError("", "--vary", "no values given");
  if (static_cast<int>(values.size()) > kMaxVaryValues)
    throw InputError("", "--vary", "more than " + std::to_string(kMaxVaryValues) + " values");
  return values;
}

VaryAxis ParseVaryAxis(const std::string& spec) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("", "--vary",
                     "expected KEY=a,b,c or KEY=start:stop:step (KEY as for run --set), got '" + spec + "'");
  VaryAxis axis{spec.substr(0, eq), ParseVaryValues(spec.substr(eq + 1))};
  if (axis.key == "speed_kmh") {
    for (const auto& v : axis.values) {
      double x = 0;
      if (!ParseNumber(v, &x)) throw InputError("", "--vary", "not a number: '" + v + "'");
      if (!(x > 0 && x <= 150)) throw InputError("", "--vary", "speed_kmh must be in (0, 150]");
    }
  }
  return axis;
}

std::string GridLabel(const std::vector<ScenarioOverride>& settings) {
  std::string label;
  for (const auto& [key, value] : settings) label += (label.empty() ? "" : ",") + key + "=" + value;
  for (char& c : label) {
    const bool ok =
        std::isalnum(static_cast<unsigned char>(c)) || std::string("._+=,[]-").find(c) != std::string::npos;
    if (!ok) c = '_';
  }
  return label;
}

std::vector<SweepPoint> MakeGrid(const std::vector<VaryAxis>& axes) {
  if (axes.empty()) return {{"", {}}};
  if (axes.size() > 2) throw InputError("", "--vary", "at most two --vary options (a 2-D grid)");
  if (axes.size() == 2 && axes[0].key == axes[1].key)
    throw InputError("", "--vary", "the two --vary options vary the same key " + axes[0].key);
  std::vector<SweepPoint> grid;
  const std::vector<std::string> none{""};
  const auto& inner = axes.size() == 2 ? axes[1].values : none;
  for (const auto& a : axes[0].values) {
    for (const auto& b : inner) {
      SweepPoint p;
      p.settings.push_back({axes[0].key, a});
      if (axes.size() == 2) p.settings.push_back({axes[1].key, b});
      p.label = GridLabel(p.settings);
      grid.push_back(std::move(p));
    }
  }
  std::set<std::string> labels;
  for (const auto& p : grid)
    if (!labels.insert(p.label).second)
      throw InputError("", "--vary",
                       "two grid points have the same directory name " + p.label +
                           " (a value given twice, or values that differ only in characters "
                           "replaced by '_')");
  return grid;
}

std::vector<SweepTask> MakeSweepTasks(const SweepTaskRequest& rq, const std::vector<SweepPoint>& grid) {
  std::vector<SweepTask> tasks;
  for (const auto& point : grid) {
    for (long long seed : rq.seeds) {
      SweepTask t;
      t.dir = SweepRunDir(rq.out, point.label, seed);
      t.out_dir = t.dir.string() + ".tmp";
      t.argv = {rq.program, "run",        "--scenario",         rq.scenario, "--mode",
                rq.modes,   "--seed",     std::to_string(seed), "--out",     t.out_dir.string(),
                "--quiet",  "--no-images"};
      for (const auto& [key, value] : rq.sets) t.argv.insert(t.argv.end(), {"--set", key + "=" + value});
      for (const auto& [key, value] : point.settings) {
        if (key == "speed_kmh")
          t.argv.insert(t.argv.end(), {"--speed-kmh", value});
        else
          t.argv.insert(t.argv.end(), {"--set", key + "=" + value});
      }
      t.label = (point.label.empty() ? "" : point.label + " ") + "seed " + std::to_string(seed);
      tasks.push_back(std::move(t));
    }
  }
  return tasks;
}

bool SweepTaskDone(const SweepTask& task) { return fs::exists(task.dir / "summary.json"); }

void CheckGridPoint(const std::string& scenario, const std::vector<ScenarioOverride>& sets,
                    const SweepPoint& point) {
  std::vector<ScenarioOverride> all = sets;
  for (const auto& s : point.settings)
    if (s.key != "speed_kmh") all.push_back(s);  // passed as --speed-kmh, checked by ParseVaryAxis
  (void)LoadScenario(scenario, all);
}

bool CiExcludesZero(const SampleStats& s) { return s.n >= 2 && (s.ci95_low > 0 || s.ci95_high < 0); }

GridTable AggregateGrid(const std::vector<VaryAxis>& axes, const std::vector<SweepPoint>& grid,
                        const std::vector<long long>& seeds, const fs::path& out) {
  GridTable t;
  t.axes = axes;
  // Read every point first: the modes and sections are those seen anywhere in the grid.
  std::vector<std::vector<std::vector<RunResult>>> loaded(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) {
    for (long long seed : seeds) {
      auto runs = LoadSummary(SweepRunDir(out, grid[i].label, seed).string());
      if (!runs) continue;
      for (const auto& r : *runs) {
        AddOnce(t.modes, ModeName(r.mode));
        for (const auto& s : r.sections) AddOnce(t.section_ids, s.range.id);
      }
      loaded[i].push_back(std::move(*runs));
    }
  }
  for (std::size_t i = 0; i < grid.size(); ++i) {
    GridCell cell;
    cell.point = grid[i];
    for (const auto& mode : t.modes) {
      GridModeStats m;
      m.mode = mode;
      m.min_ttc_s = kNaN;
      std::vector<double> overall;
      std::vector<std::vector<double>> sec(t.section_ids.size());
      for (const auto& runs : loaded[i]) {
        const RunResult* r = FindMode(runs, *ParseMode(mode));
        if (!r) continue;
        ++m.runs;
        m.completed += r->completed ? 1 : 0;
        overall.push_back(r->overall.rms_lateral_m);
        for (const auto& s : r->sections) {
          const auto k =
              std::find(t.section_ids.begin(), t.section_ids.end(), s.range.id) - t.section_ids.begin();
          if (s.metrics.covered_m > 0) sec[static_cast<std::size_t>(k)].push_back(s.metrics.rms_lateral_m);
        }
        const int collisions = r->collisions;
        m.collisions += collisions;
        m.runs_with_collisions += collisions > 0 ? 1 : 0;
        m.red_light_violations += r->safety.red_light_violations;
        m.hard_brakes += r->safety.hard_brakes;
        m.aeb_activations += r->safety.aeb_activations;
        if (std::isfinite(r->safety.min_ttc_s))
          m.min_ttc_s =
              std::isfinite(m.min_ttc_s) ? std::min(m.min_ttc_s, r->safety.min_ttc_s) : r->safety.min_ttc_s;
      }
      m.overall = ComputeStats(overall);
      for (const auto& v : sec) m.sections.push_back(ComputeStats(v));
      cell.modes.push_back(std::move(m));
    }
    std::vector<double> diff;
    for (const auto& runs : loaded[i]) {
      const RunResult* smith = FindMode(runs, Mode::kSmith);
      const RunResult* srpt = FindMode(runs, Mode::kSrpt);
      if (smith && srpt) {
        cell.has_pairs = true;
        if (smith->completed && srpt->completed)
          diff.push_back(srpt->overall.rms_lateral_m - smith->overall.rms_lateral_m);
      }
    }
    cell.srpt_minus_smith.overall = ComputeStats(diff);
    cell.srpt_minus_smith.ci_excludes_zero = CiExcludesZero(cell.srpt_minus_smith.overall);
    t.cells.push_back(std::move(cell));
  }
  return t;
}

std::string GridCsv(const GridTable& t) {
  std::ostringstream os;
  for (const auto& a : t.axes) os << CsvField(a.key) << ",";
  os << "mode,runs,completed,completion_rate,rms_overall_mean_m,rms_overall_std_m,rms_overall_ci95_m";
  for (const auto& id : t.section_ids)
    for (const char* f : {"_n", "_mean_m", "_std_m", "_ci95_m"}) os << "," << CsvField("rms_" + id + f);
  os << ",collisions,runs_with_collisions,red_light_violations,hard_brakes,aeb_activations,min_ttc_s\n";
  for (const auto& cell : t.cells) {
    for (const auto& m : cell.modes) {
      for (const auto& s : cell.point.settings) os << CsvField(s.value) << ",";
      os << m.mode << "," << m.runs << "," << m.completed << ","
         << (m.runs ? Num(static_cast<double>(m.completed) / m.runs, 4) : "") << ","
         << StatsFields(m.overall);
      for (const auto& s : m.sections) os << "," << s.n << "," << StatsFields(s);
      os << "," << m.collisions << "," << m.runs_with_collisions << "," << m.red_light_violations << ","
         << m.hard_brakes << "," << m.aeb_activations << "," << Num(m.min_ttc_s, 3) << "\n";
    }
  }
  return os.str();
}

std::string GridPairedCsv(const GridTable& t) {
  std::ostringstream os;
  for (const auto& a : t.axes) os << CsvField(a.key) << ",";
  os << "pairs,srpt_minus_smith_rms_overall_mean_m,srpt_minus_smith_rms_overall_std_m,"
        "srpt_minus_smith_rms_overall_ci95_m,ci95_excludes_0\n";
  for (const auto& cell : t.cells) {
    if (!cell.has_pairs) continue;
    for (const auto& s : cell.point.settings) os << CsvField(s.value) << ",";
    const SampleStats& d = cell.srpt_minus_smith.overall;
    os << d.n << "," << StatsFields(d) << "," << (cell.srpt_minus_smith.ci_excludes_zero ? 1 : 0) << "\n";
  }
  return os.str();
}

namespace {

// The map frame of the table: x = the first --vary key, y = the second (or one row).
render::Heatmap MapFrame(const GridTable& t) {
  render::Heatmap h;
  h.x_label = t.axes.empty() ? "" : t.axes[0].key;
  h.x_values = t.axes.empty() ? std::vector<std::string>{""} : t.axes[0].values;
  if (t.axes.size() == 2) {
    h.y_label = t.axes[1].key;
    h.y_values = t.axes[1].values;
  } else {
    h.y_values = {""};
    h.height_px = 560;
  }
  h.values.assign(h.x_values.size() * h.y_values.size(), kNaN);
  return h;
}

// Cell i of MakeGrid order (x outer, y inner) -> its index in the heatmap (row-major, row = y).
std::size_t MapIndex(const render::Heatmap& h, std::size_t i) {
  const std::size_t ny = h.y_values.size();
  return (i % ny) * h.x_values.size() + i / ny;
}

void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path.string(), "", "cannot write file");
  out << text;
}

}  // namespace

void WriteGridResults(const GridTable& t, const fs::path& out) {
  fs::create_directories(out);
  WriteText(out / "grid.csv", GridCsv(t));
  for (std::size_t mi = 0; mi < t.modes.size(); ++mi) {
    const std::string& mode = t.modes[mi];
    render::Heatmap rms = MapFrame(t), done = MapFrame(t);
    for (std::size_t i = 0; i < t.cells.size(); ++i) {
      const GridModeStats& m = t.cells[i].modes[mi];
      if (m.overall.n) rms.values[MapIndex(rms, i)] = m.overall.mean;
      if (m.runs) done.values[MapIndex(done, i)] = static_cast<double>(m.completed) / m.runs;
    }
    rms.title = mode + ": overall RMS lateral deviation, mean over seeds";
    rms.colorbar_label = "RMS lateral deviation [m]";
    render::RenderHeatmap(rms, (out / ("map_rms_" + mode + ".png")).string());
    done.title = mode + ": completion rate (runs that reached the finish)";
    done.colorbar_label = "completed runs / runs";
    done.decimals = 2;
    done.range = std::make_pair(0.0, 1.0);
    render::RenderHeatmap(done, (out / ("map_completed_" + mode + ".png")).string());
  }
  const bool pairs =
      std::any_of(t.cells.begin(), t.cells.end(), [](const GridCell& c) { return c.has_pairs; });
  if (!pairs) return;
  WriteText(out / "grid_paired.csv", GridPairedCsv(t));
  render::Heatmap d = MapFrame(t);
  d.marked.assign(d.values.size(), false);
  for (std::size_t i = 0; i < t.cells.size(); ++i) {
    const PairedDifference& p = t.cells[i].srpt_minus_smith;
    if (p.overall.n) d.values[MapIndex(d, i)] = p.overall.mean;
    d.marked[MapIndex(d, i)] = p.ci_excludes_zero;
  }
  d.title = "srpt - smith: overall RMS lateral deviation, mean of the per-seed difference";
  d.colorbar_label = "srpt - smith [m] (< 0: srpt better)";
  d.signed_values = true;
  d.note =
      "Seeds where both completed. Bold border: the 95 % CI (Student t) of the mean difference excludes 0.";
  render::RenderHeatmap(d, (out / "map_rms_srpt_minus_smith.png").string());
}

}  // namespace teleopsim::sim
