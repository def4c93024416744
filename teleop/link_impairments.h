#pragma once
// What a link direction does to packets besides delaying them (docs/delay.md, "Loss and
// jitter"): random packet loss and time-correlated delay variation. Both are seeded streams
// of their own, drawn for every packet sent, so switching one on does not change the delays
// of the other packets (same seed, same GEV draws) and an outage does not shift the loss
// pattern.
//
// Loss (LossModel, one decision per packet sent, in send order):
//   bernoulli        each packet is lost with probability `rate`, independently;
//   gilbert_elliott  a two-state Markov chain over packets (Gilbert 1960, Elliott 1963): in
//                    the good state a packet is lost with probability loss_good, in the bad
//                    state with loss_bad. Parametrised by what a measurement gives: the mean
//                    loss rate r and the mean length B of a stay in the bad state (in
//                    packets). Stationary bad-state share pi_B = (r - loss_good) /
//                    (loss_bad - loss_good); bad -> good p_bg = 1 / B; good -> bad
//                    p_gb = p_bg pi_B / (1 - pi_B). With the defaults loss_good = 0 and
//                    loss_bad = 1 (Gilbert's model) the bursts of lost packets have mean
//                    length B and the long-run loss rate is r. The chain starts in its
//                    stationary distribution (bad with probability pi_B).
// Jitter (Ar1Jitter, a DelayModel wrapped around the direction's delay model):
//   ar1   d_k = max(0, base_k + j_k), j_k = rho j_{k-1} + sigma sqrt(1 - rho^2) n_k,
//         j_0 = sigma n_0, n_k standard normal: a stationary Gaussian delay variation of
//         standard deviation sigma_ms whose correlation between consecutive packets is rho
//         (0: independent). Real cellular links show delay that drifts over many packets
//         (scheduling, buffers); the paper's i.i.d. GEV does not.
// Uniforms come from the raw mt19937_64 output (teleop/gev.h's OpenUniform, fixed by the C++
// standard); normals from Box-Muller on two of them: the same seed gives the same loss and
// jitter on every platform.
#include <cstdint>
#include <memory>
#include <random>
#include <string>

#include "teleop/delay.h"

namespace teleopsim::teleop {

struct LossSpec {
  enum class Kind { kNone, kBernoulli, kGilbertElliott };
  Kind kind = Kind::kNone;
  double rate = 0.0;           // mean loss rate, in [0, 1)
  double burst_packets = 1.0;  // gilbert_elliott: mean stay in the bad state [packets], >= 1
  double loss_good = 0.0;      // gilbert_elliott: loss probability in the good state
  double loss_bad = 1.0;       // gilbert_elliott: loss probability in the bad state
  // Throws InputError(file, field_prefix + ".<field>", ...), e.g. a rate outside
  // [loss_good, loss_bad) for gilbert_elliott.
  void Validate(const std::string& file, const std::string& field_prefix) const;
};

struct JitterSpec {
  enum class Kind { kNone, kAr1 };
  Kind kind = Kind::kNone;
  double sigma_ms = 0.0;     // standard deviation of the variation [ms], >= 0
  double correlation = 0.0;  // rho between consecutive packets, in [0, 1)
  void Validate(const std::string& file, const std::string& field_prefix) const;
};

class LossModel {
 public:
  LossModel(const LossSpec& spec, std::uint64_t seed);
  // The decision for the next packet sent (advances the chain).
  bool NextLost();
  // gilbert_elliott's transition probabilities (0 for bernoulli).
  double p_good_to_bad() const { return p_gb_; }
  double p_bad_to_good() const { return p_bg_; }

 private:
  LossSpec spec_;
  std::mt19937_64 rng_;
  double p_gb_ = 0, p_bg_ = 0;
  bool bad_ = false;
};

// nullptr for kNone.
std::unique_ptr<LossModel> MakeLossModel(const LossSpec& spec, std::uint64_t seed);

class Ar1Jitter final : public DelayModel {
 public:
  Ar1Jitter(std::unique_ptr<DelayModel> base, const JitterSpec& spec, std::uint64_t seed);
  SimTime Sample(SimTime send_time) override { return Draw(send_time).delay; }
  DelayDraw Draw(SimTime send_time) override;

 private:
  std::unique_ptr<DelayModel> base_;
  JitterSpec spec_;
  std::mt19937_64 rng_;
  double j_ms_ = 0.0;
  bool started_ = false;
};

// The base model itself for kNone, else wrapped in the jitter.
std::unique_ptr<DelayModel> WithJitter(std::unique_ptr<DelayModel> base, const JitterSpec& spec,
                                       std::uint64_t seed);

}  // namespace teleopsim::teleop
