// `teleopsim delay`: statistics of a delay model (sample next to analytic) and the GEV fit of
// a recorded trace. Thin: the models, statistics and fit live in teleop/ (docs/delay.md).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common/errors.h"
#include "src/cli/commands.h"
#include "teleop/delay.h"
#include "teleop/gev.h"

namespace teleopsim::cli {
namespace {

constexpr const char* kCmdLine = "command line";
constexpr std::int64_t kMaxSamples = 100'000'000;  // 800 MB of doubles: beyond that, a typo

struct DelayOptions {
  std::string model = "gev";
  double xi = 0.29, mu_ms = 200, sigma_ms = 9, constant_ms = 60;
  std::int64_t samples = 100'000;
  std::uint64_t seed = 1;
  std::string fit_file;
  bool json = false;
};

nlohmann::json Number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json ToJson(const teleop::DelayStatistics& s) {
  return {{"min_ms", Number(s.min_ms)},
          {"mean_ms", Number(s.mean_ms)},
          {"median_ms", Number(s.median_ms)},
          {"p99_ms", Number(s.p99_ms)},
          {"p999_ms", Number(s.p999_ms)}};
}

void PrintTable(const char* left_name, const teleop::DelayStatistics& left, const char* right_name,
                const teleop::DelayStatistics& right) {
  std::printf("%-10s %12s %12s\n", "[ms]", left_name, right_name);
  auto row = [](const char* name, double l, double r) { std::printf("%-10s %12.3f %12.3f\n", name, l, r); };
  row("min", left.min_ms, right.min_ms);
  row("mean", left.mean_ms, right.mean_ms);
  row("median", left.median_ms, right.median_ms);
  row("p99", left.p99_ms, right.p99_ms);
  row("p99.9", left.p999_ms, right.p999_ms);
}

// Median of the smallest of n draws: F_min(x) = 1 - (1 - F(x))^n = 1/2.
double MinOfNMedian(const teleop::DelaySpec& spec, std::int64_t n) {
  const double p = -std::expm1(std::log(0.5) / static_cast<double>(n));
  return teleop::GevQuantile({spec.xi, spec.mu_ms, spec.sigma_ms}, p);
}

void RunStatistics(const DelayOptions& o) {
  teleop::DelaySpec spec;
  if (o.model == "constant") {
    spec.kind = teleop::DelaySpec::Kind::kConstant;
    spec.constant_ms = o.constant_ms;
    if (!std::isfinite(o.constant_ms) || o.constant_ms < 0)
      throw InputError(kCmdLine, "--ms", "must be >= 0");
  } else {
    spec.kind = teleop::DelaySpec::Kind::kGev;
    spec.xi = o.xi;
    spec.mu_ms = o.mu_ms;
    spec.sigma_ms = o.sigma_ms;
    if (!std::isfinite(o.xi)) throw InputError(kCmdLine, "--xi", "must be finite");
    if (!std::isfinite(o.mu_ms)) throw InputError(kCmdLine, "--mu-ms", "must be finite");
    if (!std::isfinite(o.sigma_ms) || o.sigma_ms <= 0)
      throw InputError(kCmdLine, "--sigma-ms", "must be > 0");
  }
  if (o.samples <= 0) throw InputError(kCmdLine, "--samples", "must be > 0");
  if (o.samples > kMaxSamples) throw InputError(kCmdLine, "--samples", "must be <= 1e8");

  auto model = teleop::MakeDelayModel(spec, o.seed);
  std::vector<double> ms(static_cast<std::size_t>(o.samples));
  for (double& v : ms) v = ToSeconds(model->Sample(0)) * 1e3;
  const teleop::DelayStatistics sample = teleop::EmpiricalStatistics(std::move(ms));
  const teleop::DelayStatistics analytic = teleop::AnalyticStatistics(spec);

  if (o.json) {
    nlohmann::json j;
    j["model"] = o.model;
    if (o.model == "gev")
      j["params"] = {{"xi", o.xi}, {"mu_ms", o.mu_ms}, {"sigma_ms", o.sigma_ms}};
    else
      j["params"] = {{"ms", o.constant_ms}};
    j["n"] = o.samples;
    j["seed"] = o.seed;
    j["samples"] = ToJson(sample);
    j["analytic"] = ToJson(analytic);
    if (o.model == "gev") j["analytic"]["min_of_n_median_ms"] = MinOfNMedian(spec, o.samples);
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  if (o.model == "gev")
    std::printf("GEV(xi=%g, mu=%g ms, sigma=%g ms), %lld samples, seed %llu\n", o.xi, o.mu_ms, o.sigma_ms,
                static_cast<long long>(o.samples), static_cast<unsigned long long>(o.seed));
  else
    std::printf("constant %g ms, %lld samples\n", o.constant_ms, static_cast<long long>(o.samples));
  PrintTable("sample", sample, "analytic", analytic);
  if (o.model == "gev")
    std::printf("(analytic min: %s; the median of the minimum of %lld draws is %.3f ms)\n",
                o.xi > 0 ? "the lower bound mu - sigma/xi" : "none, xi <= 0 has no lower bound",
                static_cast<long long>(o.samples), MinOfNMedian(spec, o.samples));
}

void RunFit(const DelayOptions& o) {
  const std::vector<teleop::TracePoint> trace = teleop::LoadDelayTrace(o.fit_file);
  std::vector<double> ms;
  std::size_t lost = 0;
  for (const auto& p : trace) {
    if (p.lost)
      ++lost;
    else
      ms.push_back(p.delay_ms);
  }
  if (ms.size() < 10)
    throw InputError(o.fit_file, "delay_ms",
                     "need at least 10 delays to fit a GEV, found " + std::to_string(ms.size()));
  if (*std::max_element(ms.begin(), ms.end()) == *std::min_element(ms.begin(), ms.end()))
    throw InputError(o.fit_file, "delay_ms", "all delays are equal: use a constant delay model");
  const teleop::GevFit fit = teleop::FitGev(ms);
  const teleop::DelayStatistics sample = teleop::EmpiricalStatistics(ms);
  teleop::DelaySpec fitted;
  fitted.kind = teleop::DelaySpec::Kind::kGev;
  fitted.xi = fit.params.xi;
  fitted.mu_ms = fit.params.mu;
  fitted.sigma_ms = fit.params.sigma;
  const teleop::DelayStatistics analytic = teleop::AnalyticStatistics(fitted);
  if (o.json) {
    nlohmann::json j;
    j["file"] = o.fit_file;
    j["n"] = fit.n;
    j["lost"] = lost;
    j["method"] = "maximum likelihood (Nelder-Mead from probability-weighted moments)";
    j["xi"] = fit.params.xi;
    j["mu_ms"] = fit.params.mu;
    j["sigma_ms"] = fit.params.sigma;
    j["se"] = {{"xi", Number(fit.se_xi)}, {"mu_ms", Number(fit.se_mu)}, {"sigma_ms", Number(fit.se_sigma)}};
    j["pwm_start"] = {
        {"xi", fit.pwm_start.xi}, {"mu_ms", fit.pwm_start.mu}, {"sigma_ms", fit.pwm_start.sigma}};
    j["neg_log_likelihood"] = fit.neg_log_likelihood;
    j["ks_statistic"] = fit.ks_statistic;
    j["ks_sqrt_n"] = fit.ks_sqrt_n;
    j["anderson_darling"] = fit.anderson_darling;
    j["samples"] = ToJson(sample);
    j["analytic"] = ToJson(analytic);
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  std::printf("%s: %zu delays, GEV maximum-likelihood fit", o.fit_file.c_str(), fit.n);
  if (lost > 0)
    std::printf(" (%zu lost packets left out: %.2f %% loss)", lost,
                100.0 * static_cast<double>(lost) / static_cast<double>(trace.size()));
  std::printf("\n");
  std::printf("  xi       = %9.4f  (se %.4f)\n", fit.params.xi, fit.se_xi);
  std::printf("  mu_ms    = %9.3f  (se %.3f)\n", fit.params.mu, fit.se_mu);
  std::printf("  sigma_ms = %9.3f  (se %.3f)\n", fit.params.sigma, fit.se_sigma);
  std::printf("  Kolmogorov-Smirnov D = %.5f, sqrt(n) D = %.3f (5%% level 1.36 for known parameters)\n",
              fit.ks_statistic, fit.ks_sqrt_n);
  std::printf("  Anderson-Darling A^2 = %.3f (5%% level 2.49 for known parameters)\n", fit.anderson_darling);
  PrintTable("data", sample, "fitted GEV", analytic);
}

struct ImportOptions {
  std::string log, out, unit = "s";
  std::optional<double> offset_ms, min_delay_ms;
  bool json = false;
};

void RunImport(const ImportOptions& o) {
  teleop::SendReceiveImport opt;
  opt.unit_s = o.unit == "s" ? 1.0 : o.unit == "ms" ? 1e-3 : o.unit == "us" ? 1e-6 : 1e-9;
  if (o.offset_ms) {
    if (!std::isfinite(*o.offset_ms)) throw InputError(kCmdLine, "--offset-ms", "must be finite");
    opt.offset_ms = *o.offset_ms;
  }
  if (o.min_delay_ms) {
    if (!(*o.min_delay_ms >= 0 && *o.min_delay_ms < 60'000))
      throw InputError(kCmdLine, "--min-delay-ms", "must be in [0, 60000)");
    opt.min_delay_ms = o.min_delay_ms;
  }
  const teleop::ImportedTrace t = teleop::ImportSendReceiveLog(o.log, opt);
  std::vector<double> ms;
  for (const auto& p : t.points)
    if (!p.lost) ms.push_back(p.delay_ms);
  const double n = static_cast<double>(t.points.size());
  const double span_s = t.points.back().send_time_s;
  const double interval_ms = t.points.size() > 1 ? 1e3 * span_s / (n - 1.0) : 0.0;
  char comment[256];
  std::snprintf(comment, sizeof comment,
                "teleopsim delay import: %zu packets, %zu lost, clock offset %.3f ms (unit %s)",
                t.points.size(), t.lost, t.offset_ms, o.unit.c_str());
  teleop::WriteDelayTrace(o.out, t.points, comment);
  if (o.json) {
    nlohmann::json j;
    j["log"] = o.log;
    j["out"] = o.out;
    j["packets"] = t.points.size();
    j["lost"] = t.lost;
    j["loss_rate"] = static_cast<double>(t.lost) / n;
    j["offset_ms"] = t.offset_ms;
    j["duration_s"] = span_s;
    j["mean_send_interval_ms"] = interval_ms;
    if (!ms.empty()) j["delays"] = ToJson(teleop::EmpiricalStatistics(ms));
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  std::printf(
      "%s -> %s: %zu packets over %.3f s (mean send interval %.2f ms), %zu lost (%.2f %%), clock offset "
      "%.3f ms\n",
      o.log.c_str(), o.out.c_str(), t.points.size(), span_s, interval_ms, t.lost,
      100.0 * static_cast<double>(t.lost) / n, t.offset_ms);
  if (!ms.empty()) {
    const auto s = teleop::EmpiricalStatistics(ms);
    std::printf("  delay [ms]: min %.3f, mean %.3f, median %.3f, p99 %.3f, p99.9 %.3f\n", s.min_ms, s.mean_ms,
                s.median_ms, s.p99_ms, s.p999_ms);
  }
  std::printf("  use it: network.downlink: {model: trace, file: %s}; fit it: teleopsim delay --fit %s\n",
              o.out.c_str(), o.out.c_str());
}

}  // namespace

void AddDelayCommand(CLI::App& app) {
  auto opts = std::make_shared<DelayOptions>();
  CLI::App* sub = app.add_subcommand(
      "delay",
      "Delay model statistics (sample vs analytic) or a GEV fit of a recorded trace (docs/delay.md)");
  sub->add_option("--model", opts->model, "gev or constant")->check(CLI::IsMember({"gev", "constant"}));
  sub->add_option("--xi", opts->xi, "GEV shape [-] (paper downlink: 0.29)");
  sub->add_option("--mu-ms", opts->mu_ms, "GEV location [ms] (paper: 200)");
  sub->add_option("--sigma-ms", opts->sigma_ms, "GEV scale [ms], > 0 (paper: 9)");
  sub->add_option("--ms", opts->constant_ms, "constant delay [ms] for --model constant (paper uplink: 60)");
  sub->add_option("--samples", opts->samples, "number of draws (default 100000)");
  sub->add_option("--seed", opts->seed, "random seed (default 1)");
  CLI::Option* fit = sub->add_option("--fit", opts->fit_file,
                                     "fit a GEV by maximum likelihood to the delay_ms column of a trace CSV "
                                     "(send_time_s,delay_ms)");
  fit->excludes(sub->get_option("--model"));
  sub->add_flag("--json", opts->json, "print JSON instead of a table");
  auto imp = std::make_shared<ImportOptions>();
  CLI::App* im = sub->add_subcommand("import",
                                     "Convert a measured one-way delay log (one packet per line: send "
                                     "timestamp, receive timestamp; a missing, "
                                     "'-', 'nan' or 'lost' receive time is a lost packet) into a delay trace "
                                     "CSV (send_time_s,delay_ms, 'lost' "
                                     "for lost packets) that scenarios replay with network.<direction>: "
                                     "{model: trace, file: ...} (docs/delay.md)");
  im->add_option("log", imp->log, "the send/receive log (fields separated by commas, spaces, tabs or ';')")
      ->required();
  im->add_option("--out,-o", imp->out, "the trace CSV to write")->required();
  im->add_option("--unit", imp->unit, "unit of both timestamps: s (default), ms, us or ns")
      ->check(CLI::IsMember({"s", "ms", "us", "ns"}));
  CLI::Option* off =
      im->add_option("--offset-ms", imp->offset_ms,
                     "add this to every delay: the receiver's clock minus the sender's, when known");
  im->add_option(
        "--min-delay-ms", imp->min_delay_ms,
        "unsynchronised clocks: shift all delays so that the smallest equals this (e.g. half the minimum "
        "round-trip time)")
      ->excludes(off);
  im->add_flag("--json", imp->json, "print the summary as JSON");
  im->callback([imp] { RunImport(*imp); });
  sub->callback([opts, sub] {
    if (sub->got_subcommand("import")) return;
    if (!opts->fit_file.empty())
      RunFit(*opts);
    else
      RunStatistics(*opts);
  });
}

}  // namespace teleopsim::cli
