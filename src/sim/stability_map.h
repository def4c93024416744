#pragma once
// The stability map (`teleopsim map stability`, docs/results.md "The stability map"): for
// each speed and mode, the downlink delay beyond which the mode no longer completes the
// scenario, found by bisection over the GEV location mu of the downlink (shape xi and scale
// sigma as the scenario has them: the paper's 0.29 and 9 ms by default). The delay reported
// is the GEV mean, mu + sigma (Gamma(1 - xi) - 1) / xi (mu + 8.77 ms for the paper's law),
// with mu beside it.
//
// Criterion: a delay is drivable when at least min_completion of the seeds finish (outcome
// `finished`; a collision, leaving the road, a timeout or a stop is not). The same seeds are
// used at every delay: a GEV draw is mu + f(U) for the seed's uniform U, so raising mu shifts
// every delay of a run by the same amount and the runs at two delays differ only by that
// shift (common random numbers). Bisection assumes drivability falls with delay once; it
// reports the bracket [drivable, not drivable] it found, not a proof of monotonicity.
//
// Search, per (speed, mode), in rounds so that one round's runs of every pair go to the
// engine together:
//   round 1: mu_lo and mu_hi. Not drivable at mu_lo: critical below the range; drivable at
//            mu_hi: above it (both stated as such, never as a number).
//   then:    mu = (lo + hi) / 2 rounded to 0.1 ms, until hi - lo <= tolerance_ms.
// Run directories: OUT/<mode>/speed_kmh=V,network.downlink.mu_ms=X/seed_N (a sweep point's
// layout), so an interrupted map resumes: every run with a summary.json is reused.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "src/sim/sweep_grid.h"

namespace teleopsim::sim {

struct StabilityConfig {
  std::string scenario;
  std::vector<std::string> speeds_kmh;  // as typed (labels), numbers in (0, 150]
  std::vector<std::string> modes;       // delayed, smith, srpt (nodelay has no delay)
  std::vector<long long> seeds;
  double mu_lo_ms = 0, mu_hi_ms = 1500, tolerance_ms = 10;
  double min_completion = 1.0;     // share of the seeds that must finish
  double xi = 0.29, sigma_ms = 9;  // the scenario's downlink law (for the mean)
};

// The mean of the downlink GEV at location mu.
double StabilityMeanDelayMs(const StabilityConfig& c, double mu_ms);

// One (speed, mode) search.
struct StabilitySearch {
  std::string speed_kmh, mode;
  std::optional<double> drivable_mu, failed_mu;  // the bracket so far
  bool below_range = false, above_range = false;
  std::vector<std::pair<double, double>> evaluations;  // (mu, completion rate), in order
  bool Done(const StabilityConfig& c) const;
  // The delays to run next: both ends first, then the midpoint.
  std::vector<double> Next(const StabilityConfig& c) const;
  void Record(const StabilityConfig& c, double mu, double completion);
};

std::string StabilityMuLabel(double mu_ms);  // "%.1f" without a trailing ".0"

// The point of one evaluation: speed_kmh=V, network.downlink.mu_ms=X.
SweepPoint StabilityPoint(const std::string& speed_kmh, double mu_ms);

// The completion rate at a point from its run directories (seeds without a summary.json
// count as not run: nullopt unless every seed has one).
std::optional<double> StabilityCompletion(const std::filesystem::path& mode_dir, const SweepPoint& point,
                                          const std::vector<long long>& seeds, const std::string& mode);

// stability.json / stability.csv content.
nlohmann::ordered_json StabilityJson(const StabilityConfig& c, const std::vector<StabilitySearch>& searches);
std::string StabilityCsv(const StabilityConfig& c, const std::vector<StabilitySearch>& searches);

}  // namespace teleopsim::sim
