#include "teleop/delay.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "common/errors.h"

namespace teleopsim::teleop {

void DelaySpec::Validate(const std::string& file, const std::string& field_prefix) const {
  auto field = [&](const char* name) {
    return field_prefix.empty() ? std::string(name) : field_prefix + "." + name;
  };
  switch (kind) {
    case Kind::kConstant:
      if (!std::isfinite(constant_ms) || constant_ms < 0)
        throw InputError(file, field("constant_ms"), "must be a finite delay >= 0 ms");
      break;
    case Kind::kGev:
      if (!std::isfinite(xi)) throw InputError(file, field("xi"), "must be finite");
      if (!std::isfinite(mu_ms)) throw InputError(file, field("mu_ms"), "must be finite");
      if (!std::isfinite(sigma_ms) || sigma_ms <= 0) throw InputError(file, field("sigma_ms"), "must be > 0");
      break;
    case Kind::kTrace:
      if (trace_path.empty())
        throw InputError(file, field("trace_path"), "is required for a trace delay model");
      break;
  }
}

DelaySpec PaperDownlinkSpec() {
  DelaySpec s;
  s.kind = DelaySpec::Kind::kGev;
  s.xi = 0.29;
  s.mu_ms = 200;
  s.sigma_ms = 9;
  return s;
}

DelaySpec PaperUplinkSpec() {
  DelaySpec s;
  s.kind = DelaySpec::Kind::kConstant;
  s.constant_ms = 60;
  return s;
}

ConstantDelay::ConstantDelay(SimTime delay) : delay_(delay) {
  TELEOPSIM_CHECK(delay >= 0, "ConstantDelay: negative delay");
}

GevDelay::GevDelay(const GevParams& params_ms, std::uint64_t seed) : params_(params_ms), rng_(seed) {
  TELEOPSIM_CHECK(params_ms.sigma > 0, "GevDelay: sigma must be > 0 (validate the spec first)");
}

double GevDelay::SampleMs() { return SampleGev(params_, rng_); }

SimTime GevDelay::Sample(SimTime) { return std::max<SimTime>(0, FromMillis(SampleMs())); }

namespace {

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

constexpr double kMaxTraceDelayMs = 60'000.0;
constexpr double kMaxTraceTimeS = 1e12;  // SimTime holds +-9.2e12 s

bool ParseNumber(const std::string& cell, double* out) {
  if (cell.empty()) return false;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (end != cell.c_str() + cell.size() || errno == ERANGE || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

std::string Where(int line, int column) {
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

}  // namespace

std::vector<TracePoint> LoadDelayTrace(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open delay trace");
  std::vector<TracePoint> points;
  std::string raw;
  int line_no = 0;
  bool first_content_line = true;
  while (std::getline(in, raw)) {
    ++line_no;
    const std::string line = Trim(raw);
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(Trim(cell));
    if (line.back() == ',') cells.push_back("");
    const bool header =
        first_content_line && std::none_of(cells.begin(), cells.end(), [](const std::string& c) {
          double v;
          return ParseNumber(c, &v);
        });
    first_content_line = false;
    if (header) continue;
    if (cells.size() != 2)
      throw InputError(path, Where(line_no, cells.size() < 2 ? static_cast<int>(cells.size()) + 1 : 3),
                       "expected 2 columns (send_time_s,delay_ms), found " + std::to_string(cells.size()));
    TracePoint p;
    if (!ParseNumber(cells[0], &p.send_time_s))
      throw InputError(path, Where(line_no, 1), "send_time_s is not a number: '" + cells[0] + "'");
    if (!ParseNumber(cells[1], &p.delay_ms))
      throw InputError(path, Where(line_no, 2), "delay_ms is not a number: '" + cells[1] + "'");
    if (p.delay_ms < 0) throw InputError(path, Where(line_no, 2), "delay_ms must be >= 0, found " + cells[1]);
    // Upper limits keep every time in SimTime (int64 us) without overflow, including the
    // loop period and send time + delay; a one-way delay of a minute is an outage
    // (network.outages), not a delay.
    if (p.delay_ms > kMaxTraceDelayMs)
      throw InputError(path, Where(line_no, 2),
                       "delay_ms must be <= 60000 (use network.outages for a lost link), found " + cells[1]);
    if (std::abs(p.send_time_s) > kMaxTraceTimeS)
      throw InputError(path, Where(line_no, 1), "|send_time_s| must be <= 1e12 s, found " + cells[0]);
    if (!points.empty() && p.send_time_s < points.back().send_time_s)
      throw InputError(path, Where(line_no, 1),
                       "send_time_s decreases (" + cells[0] + " after " +
                           std::to_string(points.back().send_time_s) +
                           "); the trace must be sorted by send time");
    points.push_back(p);
  }
  if (points.empty()) throw InputError(path, "", "delay trace holds no data rows");
  return points;
}

TraceDelay::TraceDelay(std::vector<TracePoint> points, bool loop) : loop_(loop) {
  TELEOPSIM_CHECK(!points.empty(), "TraceDelay: empty trace (LoadDelayTrace rejects these)");
  const double t0 = points.front().send_time_s;
  for (const TracePoint& p : points) {
    t_.push_back(FromSeconds(p.send_time_s - t0));
    delay_.push_back(FromMillis(p.delay_ms));
  }
  const std::size_t n = t_.size();
  period_ = n >= 2 ? t_[n - 1] + (t_[n - 1] - t_[n - 2]) : 0;
}

SimTime TraceDelay::Sample(SimTime send_time) {
  SimTime t = std::max<SimTime>(0, send_time);
  if (period_ <= 0) return delay_.back();
  if (t >= period_) {
    if (!loop_) return delay_.back();
    t %= period_;
  }
  // Last record with t_i <= t (zero-order hold).
  const auto it = std::upper_bound(t_.begin(), t_.end(), t);
  return delay_[static_cast<std::size_t>(it - t_.begin()) - 1];
}

DelayStatistics EmpiricalStatistics(std::vector<double> d) {
  TELEOPSIM_CHECK(!d.empty(), "EmpiricalStatistics of an empty sample");
  std::sort(d.begin(), d.end());
  auto quantile = [&](double p) {
    const double h = p * static_cast<double>(d.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(h));
    const std::size_t hi = std::min(lo + 1, d.size() - 1);
    return d[lo] + (h - static_cast<double>(lo)) * (d[hi] - d[lo]);
  };
  DelayStatistics s;
  s.min_ms = d.front();
  double sum = 0;
  for (double v : d) sum += v;
  s.mean_ms = sum / static_cast<double>(d.size());
  s.median_ms = quantile(0.5);
  s.p99_ms = quantile(0.99);
  s.p999_ms = quantile(0.999);
  return s;
}

DelayStatistics AnalyticStatistics(const DelaySpec& spec) {
  DelayStatistics s;
  if (spec.kind == DelaySpec::Kind::kConstant) {
    s.min_ms = s.mean_ms = s.median_ms = s.p99_ms = s.p999_ms = spec.constant_ms;
    return s;
  }
  TELEOPSIM_CHECK(spec.kind == DelaySpec::Kind::kGev, "AnalyticStatistics: a trace has no analytic law");
  const GevParams p{spec.xi, spec.mu_ms, spec.sigma_ms};
  s.min_ms = GevLowerBound(p);
  s.mean_ms = GevMean(p);
  s.median_ms = GevMedian(p);
  s.p99_ms = GevQuantile(p, 0.99);
  s.p999_ms = GevQuantile(p, 0.999);
  return s;
}

std::unique_ptr<DelayModel> MakeDelayModel(const DelaySpec& spec, std::uint64_t seed) {
  switch (spec.kind) {
    case DelaySpec::Kind::kConstant:
      return std::make_unique<ConstantDelay>(FromMillis(spec.constant_ms));
    case DelaySpec::Kind::kGev:
      return std::make_unique<GevDelay>(GevParams{spec.xi, spec.mu_ms, spec.sigma_ms}, seed);
    case DelaySpec::Kind::kTrace:
      return std::make_unique<TraceDelay>(LoadDelayTrace(spec.trace_path), spec.trace_loop);
  }
  TELEOPSIM_CHECK(false, "MakeDelayModel: unknown kind");
  return nullptr;
}

}  // namespace teleopsim::teleop
