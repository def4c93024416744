#include "src/sim/stability_map.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "teleop/gev.h"

namespace teleopsim::sim {
namespace fs = std::filesystem;

double StabilityMeanDelayMs(const StabilityConfig& c, double mu_ms) {
  return teleop::GevMean({c.xi, mu_ms, c.sigma_ms});
}

bool StabilitySearch::Done(const StabilityConfig& c) const {
  if (below_range || above_range) return true;
  return drivable_mu && failed_mu && *failed_mu - *drivable_mu <= c.tolerance_ms + 1e-9;
}

std::vector<double> StabilitySearch::Next(const StabilityConfig& c) const {
  if (Done(c)) return {};
  std::vector<double> ends;
  for (double end : {c.mu_lo_ms, c.mu_hi_ms}) {
    bool have = false;
    for (const auto& e : evaluations) have |= e.first == end;
    if (!have) ends.push_back(end);
  }
  if (!ends.empty()) return ends;
  // Both ends known and neither outside: lo drivable, hi not.
  const double mid = std::round((*drivable_mu + *failed_mu) / 2.0 * 10.0) / 10.0;
  return {mid};
}

void StabilitySearch::Record(const StabilityConfig& c, double mu, double completion) {
  evaluations.emplace_back(mu, completion);
  const bool drivable = completion >= c.min_completion - 1e-12;
  if (drivable && (!drivable_mu || mu > *drivable_mu)) drivable_mu = mu;
  if (!drivable && (!failed_mu || mu < *failed_mu)) failed_mu = mu;
  // Only the range ends decide "outside the range", once both are known.
  std::optional<double> at_lo, at_hi;
  for (const auto& [m, r] : evaluations) {
    if (m == c.mu_lo_ms) at_lo = r;
    if (m == c.mu_hi_ms) at_hi = r;
  }
  if (at_lo && at_hi) {
    below_range = *at_lo < c.min_completion - 1e-12;
    above_range = !below_range && *at_hi >= c.min_completion - 1e-12;
  }
}

std::string StabilityMuLabel(double mu_ms) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", mu_ms);
  std::string s = buf;
  if (s.size() > 2 && s.compare(s.size() - 2, 2, ".0") == 0) s.resize(s.size() - 2);
  return s;
}

SweepPoint StabilityPoint(const std::string& speed_kmh, double mu_ms) {
  SweepPoint p;
  p.settings = {{"speed_kmh", speed_kmh}, {"network.downlink.mu_ms", StabilityMuLabel(mu_ms)}};
  p.label = GridLabel(p.settings);
  return p;
}

std::optional<double> StabilityCompletion(const fs::path& mode_dir, const SweepPoint& point,
                                          const std::vector<long long>& seeds, const std::string& mode) {
  int finished = 0;
  for (long long seed : seeds) {
    const fs::path dir = SweepRunDir(mode_dir, point.label, seed);
    if (!fs::exists(dir / "summary.json")) return std::nullopt;
    std::ifstream in(dir / mode / "metrics.json");
    const auto j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
    if (j.is_object() && j.value("outcome", "") == "finished") ++finished;
  }
  return seeds.empty() ? 0.0 : static_cast<double>(finished) / static_cast<double>(seeds.size());
}

namespace {

nlohmann::ordered_json Num(std::optional<double> v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

// The critical mu: the bracket's midpoint when found inside the range.
std::optional<double> CriticalMu(const StabilitySearch& s) {
  if (s.below_range || s.above_range || !s.drivable_mu || !s.failed_mu) return std::nullopt;
  return (*s.drivable_mu + *s.failed_mu) / 2.0;
}

std::string Status(const StabilityConfig& c, const StabilitySearch& s) {
  if (s.below_range) return "below_range";
  if (s.above_range) return "above_range";
  return s.Done(c) ? "found" : "incomplete";
}

}  // namespace

nlohmann::ordered_json StabilityJson(const StabilityConfig& c, const std::vector<StabilitySearch>& searches) {
  nlohmann::ordered_json j;
  j["scenario"] = c.scenario;
  j["quantity"] = "downlink GEV location mu [ms]; delays reported as the GEV mean";
  j["downlink"] = {{"xi", c.xi}, {"sigma_ms", c.sigma_ms}};
  j["range_mu_ms"] = {c.mu_lo_ms, c.mu_hi_ms};
  j["tolerance_ms"] = c.tolerance_ms;
  j["criterion"] = "completion rate (outcome finished) over the seeds >= min_completion";
  j["min_completion"] = c.min_completion;
  j["seeds"] = c.seeds;
  j["results"] = nlohmann::ordered_json::array();
  for (const auto& s : searches) {
    nlohmann::ordered_json r;
    r["speed_kmh"] = std::stod(s.speed_kmh);
    r["mode"] = s.mode;
    r["status"] = Status(c, s);
    const auto crit = CriticalMu(s);
    r["critical_mu_ms"] = Num(crit);
    r["critical_mean_delay_ms"] =
        Num(crit ? std::optional<double>(StabilityMeanDelayMs(c, *crit)) : std::nullopt);
    r["drivable_mu_ms"] = Num(s.drivable_mu);
    r["failed_mu_ms"] = Num(s.failed_mu);
    r["evaluations"] = nlohmann::ordered_json::array();
    for (const auto& [mu, rate] : s.evaluations)
      r["evaluations"].push_back({{"mu_ms", mu}, {"completion", rate}});
    j["results"].push_back(r);
  }
  return j;
}

std::string StabilityCsv(const StabilityConfig& c, const std::vector<StabilitySearch>& searches) {
  std::ostringstream o;
  o << "speed_kmh,mode,status,critical_mu_ms,critical_mean_delay_ms,drivable_mu_ms,failed_mu_ms,"
       "evaluations\n";
  auto f = [](std::optional<double> v) {
    if (!v) return std::string();
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", *v);
    return std::string(buf);
  };
  for (const auto& s : searches) {
    const auto crit = CriticalMu(s);
    o << s.speed_kmh << ',' << s.mode << ',' << Status(c, s) << ',' << f(crit) << ','
      << f(crit ? std::optional<double>(StabilityMeanDelayMs(c, *crit)) : std::nullopt) << ','
      << f(s.drivable_mu) << ',' << f(s.failed_mu) << ',' << s.evaluations.size() << '\n';
  }
  return o.str();
}

}  // namespace teleopsim::sim
