#pragma once
// One-way network delay models of the 4G link (paper Section II-A; docs/delay.md):
//  - kConstant: every packet takes constant_ms (the paper's uplink tau1 = 60 ms);
//  - kGev: i.i.d. draws from GEV(xi, mu_ms, sigma_ms) (the paper's downlink tau2:
//    GEV(0.29, 200 ms, 9 ms), lower bound ~169 ms, heavy right tail), seeded;
//  - kTrace: replay of a recorded CSV `send_time_s,delay_ms` (see LoadDelayTrace).
// A model only says how long one packet takes; the FIFO ordering (no overtaking), outages
// and extra-delay windows live in FifoChannel (teleop/channel.h).
//
// Inputs: send_time [us] of each packet, in non-decreasing order. Output: its delay [us],
// >= 0. State: the seeded mt19937_64 (kGev) or the replay position (kTrace).
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "common/sim_time.h"
#include "teleop/gev.h"

namespace teleopsim::teleop {

struct DelaySpec {
  enum class Kind { kConstant, kGev, kTrace };
  Kind kind = Kind::kConstant;
  double constant_ms = 60;                      // kConstant [ms], >= 0
  double xi = 0.29, mu_ms = 200, sigma_ms = 9;  // kGev; sigma_ms > 0
  std::string trace_path;                       // kTrace
  bool trace_loop = true;                       // kTrace: loop at its end, else hold the last delay

  // Throws InputError(file, field_prefix + ".<field>", ...) for a bad value, e.g.
  // "scenarios/x.yaml: network.downlink.sigma_ms: must be > 0".
  void Validate(const std::string& file, const std::string& field_prefix) const;
};

// The paper's defaults (Section II-A).
DelaySpec PaperDownlinkSpec();  // GEV(xi = 0.29, mu = 200 ms, sigma = 9 ms)
DelaySpec PaperUplinkSpec();    // constant 60 ms

// One packet's fate as a delay model sees it: its delay, or lost (only a trace that recorded
// the loss says so; random loss is the channel's LossModel, teleop/link_impairments.h).
struct DelayDraw {
  SimTime delay = 0;
  bool lost = false;
};

class DelayModel {
 public:
  virtual ~DelayModel() = default;
  virtual SimTime Sample(SimTime send_time) = 0;
  // What FifoChannel asks: the delay, or that the packet was lost.
  virtual DelayDraw Draw(SimTime send_time) { return {Sample(send_time), false}; }
};

class ConstantDelay final : public DelayModel {
 public:
  explicit ConstantDelay(SimTime delay);
  SimTime Sample(SimTime) override { return delay_; }

 private:
  SimTime delay_;
};

// GEV draws by the inverse CDF from the open uniform of teleop/gev.h, rounded to the
// microsecond. A draw below zero (only possible for xi <= 0 or mu < sigma/xi) is clamped
// to 0: a packet cannot arrive before it is sent.
class GevDelay final : public DelayModel {
 public:
  GevDelay(const GevParams& params_ms, std::uint64_t seed);
  SimTime Sample(SimTime) override;
  double SampleMs();  // the unrounded, unclamped draw [ms]

 private:
  GevParams params_;
  std::mt19937_64 rng_;
};

struct TracePoint {
  double send_time_s = 0, delay_ms = 0;
  bool lost = false;  // the delay cell reads `lost`: the packet never arrived (delay_ms 0)
};

// Reads a delay trace CSV. Format (docs/delay.md): two comma-separated numeric columns
// `send_time_s,delay_ms` per line; an optional header line first (a first line whose
// cells are not numbers, e.g. `send_time_s,delay_ms`); blank lines and lines starting with
// '#' are skipped; send times non-decreasing, delays >= 0 or the word `lost` (a packet that
// never arrived, as `teleopsim delay import` writes them). Throws InputError(path,
// "line N, column M", what) — M counts cells from 1 — for a non-numeric cell, a wrong
// number of columns, a negative delay or a decreasing send time, and InputError(path, "",
// ...) for a missing or empty file.
std::vector<TracePoint> LoadDelayTrace(const std::string& path);

// Replays a trace against simulation time: a packet sent at t (sim time, t = 0 at the
// trace's first send time) takes the delay of the last trace packet sent at or before t
// (zero-order hold, so the replayed delays are exactly the recorded values). The trace
// period is T = t_last - t_first + (t_last - t_prev) (the last record keeps the spacing of
// its predecessor). Beyond T: loop -> t mod T; stop -> the last delay is held. A packet
// whose record was lost is lost (Draw); Sample gives a lost record the delay of the last
// delivered record before it (the first delivered one at the start).
class TraceDelay final : public DelayModel {
 public:
  TraceDelay(std::vector<TracePoint> points, bool loop);
  SimTime Sample(SimTime send_time) override { return Draw(send_time).delay; }
  DelayDraw Draw(SimTime send_time) override;
  SimTime Period() const { return period_; }

 private:
  std::vector<SimTime> t_;      // send time relative to the first record [us]
  std::vector<SimTime> delay_;  // [us]
  std::vector<bool> lost_;
  SimTime period_ = 0;
  bool loop_;
};

// Summary statistics of a delay distribution [ms], as printed by `teleopsim delay`.
struct DelayStatistics {
  double min_ms = 0, mean_ms = 0, median_ms = 0, p99_ms = 0, p999_ms = 0;
};
// Of a sample: quantiles by linear interpolation between order statistics (Hyndman & Fan
// type 7, the R/NumPy default). Needs a non-empty sample.
DelayStatistics EmpiricalStatistics(std::vector<double> delays_ms);
// Of a kConstant or kGev spec (the GEV min is the lower bound mu - sigma/xi, -infinity for
// xi <= 0; the mean is +infinity for xi >= 1). Programmer check for kTrace.
DelayStatistics AnalyticStatistics(const DelaySpec& spec);

// `teleopsim delay import`: a log of one packet per line, "send_time receive_time" (two
// numbers separated by commas, spaces or tabs, in `unit_s` seconds per unit: 1 for seconds,
// 1e-3 for milliseconds, ...; a receive time that is missing, `-`, `nan` or `lost` marks a
// lost packet; '#' comments, blank lines and one header line are skipped), turned into trace
// points: send time relative to the first packet [s], delay = receive - send [ms] plus
// offset_ms (the clock offset between the two hosts when they were not synchronised: with
// `min_delay_ms` set, the offset is chosen so that the smallest delay equals it, the usual
// correction for one-way delays between unsynchronised clocks). Packets are sorted by send
// time (stable). Throws InputError(path, "line N", ...) for unreadable lines, a receive
// before send (with synchronised clocks), a delay above 60 s; InputError(path, "", ...) for no
// packets.
struct SendReceiveImport {
  double unit_s = 1.0;
  double offset_ms = 0.0;
  std::optional<double> min_delay_ms;
};
struct ImportedTrace {
  std::vector<TracePoint> points;
  std::size_t lost = 0;
  double offset_ms = 0.0;  // the offset applied
};
ImportedTrace ImportSendReceiveLog(const std::string& path, const SendReceiveImport& options);
// Writes points as a trace CSV (`send_time_s,delay_ms` header; microsecond resolution).
void WriteDelayTrace(const std::string& path, const std::vector<TracePoint>& points,
                     const std::string& comment);

// Builds the model of a validated spec (kTrace loads spec.trace_path). The seed matters for
// kGev only; pass different seeds for the two directions.
std::unique_ptr<DelayModel> MakeDelayModel(const DelaySpec& spec, std::uint64_t seed);

}  // namespace teleopsim::teleop
