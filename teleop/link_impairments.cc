#include "teleop/link_impairments.h"

#include <cmath>
#include <numbers>

#include "common/errors.h"
#include "teleop/gev.h"

namespace teleopsim::teleop {
namespace {

std::string Field(const std::string& prefix, const char* name) {
  return prefix.empty() ? std::string(name) : prefix + "." + name;
}

// Box-Muller on two open uniforms: one standard normal per call (the sine half is not kept,
// so every call consumes exactly two 64-bit outputs).
double StandardNormal(std::mt19937_64& rng) {
  const double u1 = OpenUniform(rng), u2 = OpenUniform(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace

void LossSpec::Validate(const std::string& file, const std::string& prefix) const {
  if (kind == Kind::kNone) return;
  if (!(rate >= 0.0 && rate < 1.0)) throw InputError(file, Field(prefix, "rate"), "must be in [0, 1)");
  if (kind == Kind::kBernoulli) return;
  if (!(loss_good >= 0.0 && loss_good < 1.0))
    throw InputError(file, Field(prefix, "loss_good"), "must be in [0, 1)");
  if (!(loss_bad > loss_good && loss_bad <= 1.0))
    throw InputError(file, Field(prefix, "loss_bad"), "must be in (loss_good, 1]");
  if (!(rate >= loss_good && rate < loss_bad))
    throw InputError(file, Field(prefix, "rate"),
                     "must be in [loss_good, loss_bad): the mean of the two states' loss probabilities");
  if (!(burst_packets >= 1.0 && burst_packets <= 1e6))
    throw InputError(file, Field(prefix, "burst_packets"), "must be in [1, 1e6] packets");
  const double pi_b = (rate - loss_good) / (loss_bad - loss_good);
  const double p_gb = pi_b / (1.0 - pi_b) / burst_packets;
  if (p_gb > 1.0)
    throw InputError(file, Field(prefix, "burst_packets"),
                     "too short for this rate: the good state would last less than one packet "
                     "(need burst_packets >= rate share / (1 - rate share))");
}

void JitterSpec::Validate(const std::string& file, const std::string& prefix) const {
  if (kind == Kind::kNone) return;
  if (!(sigma_ms >= 0.0 && sigma_ms <= 10'000.0))
    throw InputError(file, Field(prefix, "sigma_ms"), "must be in [0, 10000] ms");
  if (!(correlation >= 0.0 && correlation < 1.0))
    throw InputError(file, Field(prefix, "correlation"), "must be in [0, 1)");
}

LossModel::LossModel(const LossSpec& spec, std::uint64_t seed) : spec_(spec), rng_(seed) {
  if (spec_.kind == LossSpec::Kind::kGilbertElliott) {
    const double pi_b = (spec_.rate - spec_.loss_good) / (spec_.loss_bad - spec_.loss_good);
    p_bg_ = 1.0 / spec_.burst_packets;
    p_gb_ = p_bg_ * pi_b / (1.0 - pi_b);
    TELEOPSIM_CHECK(p_gb_ <= 1.0, "LossModel: validate the spec first (p_gb > 1)");
    bad_ = OpenUniform(rng_) < pi_b;  // start in the stationary distribution
  }
}

bool LossModel::NextLost() {
  switch (spec_.kind) {
    case LossSpec::Kind::kNone:
      return false;
    case LossSpec::Kind::kBernoulli:
      return OpenUniform(rng_) < spec_.rate;
    case LossSpec::Kind::kGilbertElliott: {
      // The packet's loss in the current state, then the state for the next packet: two
      // uniforms per packet whatever happens.
      const double u_loss = OpenUniform(rng_), u_move = OpenUniform(rng_);
      const bool lost = u_loss < (bad_ ? spec_.loss_bad : spec_.loss_good);
      bad_ = bad_ ? !(u_move < p_bg_) : (u_move < p_gb_);
      return lost;
    }
  }
  return false;
}

std::unique_ptr<LossModel> MakeLossModel(const LossSpec& spec, std::uint64_t seed) {
  if (spec.kind == LossSpec::Kind::kNone) return nullptr;
  return std::make_unique<LossModel>(spec, seed);
}

Ar1Jitter::Ar1Jitter(std::unique_ptr<DelayModel> base, const JitterSpec& spec, std::uint64_t seed)
    : base_(std::move(base)), spec_(spec), rng_(seed) {
  TELEOPSIM_CHECK(base_ != nullptr, "Ar1Jitter needs a base delay model");
}

DelayDraw Ar1Jitter::Draw(SimTime send_time) {
  DelayDraw d = base_->Draw(send_time);
  const double n = StandardNormal(rng_);
  const double rho = spec_.correlation;
  j_ms_ = started_ ? rho * j_ms_ + spec_.sigma_ms * std::sqrt(1.0 - rho * rho) * n : spec_.sigma_ms * n;
  started_ = true;
  d.delay = std::max<SimTime>(0, d.delay + FromMillis(j_ms_));
  return d;
}

std::unique_ptr<DelayModel> WithJitter(std::unique_ptr<DelayModel> base, const JitterSpec& spec,
                                       std::uint64_t seed) {
  if (spec.kind == JitterSpec::Kind::kNone) return base;
  return std::make_unique<Ar1Jitter>(std::move(base), spec, seed);
}

}  // namespace teleopsim::teleop
