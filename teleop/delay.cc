#include "teleop/delay.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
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

// As ParseNumber, in long double: its 64-bit mantissa holds epoch timestamps in nanoseconds
// (~1.7e18 < 2^63) exactly, where a double resolves only 256 ns.
bool ParseLongNumber(const std::string& cell, long double* out) {
  if (cell.empty()) return false;
  errno = 0;
  char* end = nullptr;
  const long double v = std::strtold(cell.c_str(), &end);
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
    if (cells[1] == "lost") {
      p.lost = true;
    } else if (!ParseNumber(cells[1], &p.delay_ms)) {
      throw InputError(path, Where(line_no, 2), "delay_ms is not a number (nor `lost`): '" + cells[1] + "'");
    }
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
  // A lost record's delay for Sample: the last delivered one before it, the first delivered
  // one at the start (0 if the trace lost everything).
  SimTime held = 0;
  for (const TracePoint& p : points)
    if (!p.lost) {
      held = FromMillis(p.delay_ms);
      break;
    }
  for (const TracePoint& p : points) {
    t_.push_back(FromSeconds(p.send_time_s - t0));
    if (!p.lost) held = FromMillis(p.delay_ms);
    delay_.push_back(held);
    lost_.push_back(p.lost);
  }
  const std::size_t n = t_.size();
  period_ = n >= 2 ? t_[n - 1] + (t_[n - 1] - t_[n - 2]) : 0;
}

DelayDraw TraceDelay::Draw(SimTime send_time) {
  SimTime t = std::max<SimTime>(0, send_time);
  // Past the end without looping, or a one-record trace: the last delay held, never lost.
  if (period_ <= 0 || (t >= period_ && !loop_)) return {delay_.back(), false};
  t %= period_;
  // Last record with t_i <= t (zero-order hold).
  const auto it = std::upper_bound(t_.begin(), t_.end(), t);
  const auto i = static_cast<std::size_t>(it - t_.begin()) - 1;
  return {delay_[i], lost_[i]};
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

ImportedTrace ImportSendReceiveLog(const std::string& path, const SendReceiveImport& options) {
  TELEOPSIM_CHECK(options.unit_s > 0, "ImportSendReceiveLog: unit must be > 0");
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open the send/receive log");
  // Raw timestamps in the log's unit: differences are taken before scaling, so epoch
  // timestamps in nanoseconds keep their resolution.
  struct Row {
    long double send;
    std::optional<long double> recv;
    int line;
  };
  std::vector<Row> rows;
  std::string raw;
  int line_no = 0;
  bool first_content_line = true;
  while (std::getline(in, raw)) {
    ++line_no;
    std::string line = Trim(raw);
    if (line.empty() || line[0] == '#') continue;
    for (char& c : line)
      if (c == ',' || c == '\t' || c == ';') c = ' ';
    std::stringstream ss(line);
    std::vector<std::string> cells;
    std::string cell;
    while (ss >> cell) cells.push_back(cell);
    long double send = 0;
    const bool send_ok = !cells.empty() && ParseLongNumber(cells[0], &send);
    if (first_content_line && !send_ok) {  // a header
      first_content_line = false;
      continue;
    }
    first_content_line = false;
    if (!send_ok)
      throw InputError(path, "line " + std::to_string(line_no),
                       "expected 'send_time receive_time', the send time is not a number");
    if (cells.size() > 2)
      throw InputError(path, "line " + std::to_string(line_no),
                       "expected 2 fields (send_time receive_time), found " + std::to_string(cells.size()));
    Row r{send, std::nullopt, line_no};
    long double recv = 0;
    if (cells.size() == 2 && ParseLongNumber(cells[1], &recv)) {
      r.recv = recv;
    } else if (cells.size() == 2 && cells[1] != "-" && cells[1] != "lost" && cells[1] != "nan" &&
               cells[1] != "NaN") {
      throw InputError(
          path, "line " + std::to_string(line_no),
          "receive time is not a number (nor '-', 'nan' or 'lost' for a lost packet): '" + cells[1] + "'");
    }
    rows.push_back(r);
  }
  if (rows.empty()) throw InputError(path, "", "the log holds no packets");
  std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.send < b.send; });
  const long double ms_per_unit = static_cast<long double>(options.unit_s) * 1e3L;
  ImportedTrace out;
  out.offset_ms = options.offset_ms;
  if (options.min_delay_ms) {
    std::optional<double> min_raw;
    for (const Row& r : rows)
      if (r.recv)
        min_raw = std::min(min_raw.value_or(1e300), static_cast<double>((*r.recv - r.send) * ms_per_unit));
    if (!min_raw) throw InputError(path, "", "every packet is lost: no delay to align the clocks on");
    out.offset_ms = *options.min_delay_ms - *min_raw;
  }
  const long double t0 = rows.front().send;
  for (const Row& r : rows) {
    TracePoint p;
    p.send_time_s = static_cast<double>((r.send - t0) * options.unit_s);
    if (!r.recv) {
      p.lost = true;
      ++out.lost;
    } else {
      p.delay_ms = static_cast<double>((*r.recv - r.send) * ms_per_unit) + out.offset_ms;
      if (p.delay_ms < 0)
        throw InputError(path, "line " + std::to_string(r.line),
                         "received before sent (delay " + std::to_string(p.delay_ms) +
                             " ms): the clocks are not synchronised; use --min-delay-ms or --offset-ms");
      if (p.delay_ms > kMaxTraceDelayMs)
        throw InputError(path, "line " + std::to_string(r.line),
                         "delay above 60000 ms: check --unit (a lost link is network.outages)");
    }
    out.points.push_back(p);
  }
  return out;
}

void WriteDelayTrace(const std::string& path, const std::vector<TracePoint>& points,
                     const std::string& comment) {
  std::ofstream out(path);
  if (!out) throw InputError(path, "", "cannot write the trace");
  if (!comment.empty()) out << "# " << comment << "\n";
  out << "send_time_s,delay_ms\n";
  out << std::fixed;
  for (const TracePoint& p : points) {
    out << std::setprecision(6) << p.send_time_s << ',';
    if (p.lost)
      out << "lost\n";
    else
      out << std::setprecision(3) << p.delay_ms << '\n';
  }
  if (!out) throw InputError(path, "", "write failed");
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
