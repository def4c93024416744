#include "src/drive/pacer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "common/errors.h"

namespace teleopsim::drive {
namespace {

class SteadyClock final : public PacerClock {
 public:
  double Now() override {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }
  void SleepFor(double s) override { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }
  void Yield() override { std::this_thread::yield(); }
};

}  // namespace

std::unique_ptr<PacerClock> MakeSteadyClock() { return std::make_unique<SteadyClock>(); }

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double pos = std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

WallClockPacer::WallClockPacer(double speed) : WallClockPacer(speed, MakeSteadyClock()) {}

WallClockPacer::WallClockPacer(double speed, std::unique_ptr<PacerClock> clock)
    : speed_(speed), clock_(std::move(clock)) {
  TELEOPSIM_CHECK(std::isfinite(speed_) && speed_ > 0, "WallClockPacer: speed must be > 0");
  TELEOPSIM_CHECK(clock_ != nullptr, "WallClockPacer: no clock");
}

void WallClockPacer::Start() {
  start_ = last_ = clock_->Now();
  started_ = true;
  late_ms_.clear();
  frames_ = 0;
}

double WallClockPacer::Elapsed() const { return started_ ? clock_->Now() - start_ : 0.0; }

void WallClockPacer::Touch() { last_ = std::max(last_, clock_->Now()); }

void WallClockPacer::WaitUntil(SimTime t) {
  TELEOPSIM_CHECK(started_, "WallClockPacer::WaitUntil before Start");
  const double due = Due(t);
  double now = clock_->Now();
  if (due - now > kSpinWindowS) {
    clock_->SleepFor(due - now - kSpinWindowS);
    now = clock_->Now();
  }
  while (now < due) {
    // The sleep woke early, or this is the last 0.2 ms: a short sleep when far, else yield.
    if (due - now > kSpinWindowS)
      clock_->SleepFor(due - now - kSpinWindowS);
    else
      clock_->Yield();
    now = clock_->Now();
  }
  last_ = std::max(last_, now);
}

void WallClockPacer::MarkDeadline(SimTime t) {
  TELEOPSIM_CHECK(started_, "WallClockPacer::MarkDeadline before Start");
  const double now = clock_->Now();
  late_ms_.push_back(std::max(0.0, now - Due(t)) * 1e3);
  last_ = std::max(last_, now);
}

void WallClockPacer::MarkFrameShown() {
  ++frames_;
  Touch();
}

PacerStats WallClockPacer::Stats() const {
  PacerStats s;
  s.deadlines = static_cast<long>(late_ms_.size());
  s.missed = static_cast<long>(
      std::count_if(late_ms_.begin(), late_ms_.end(), [](double l) { return l > kMissedMs; }));
  s.late_p50_ms = Quantile(late_ms_, 0.5);
  s.late_p99_ms = Quantile(late_ms_, 0.99);
  s.late_max_ms = late_ms_.empty() ? 0 : *std::max_element(late_ms_.begin(), late_ms_.end());
  s.frames_shown = frames_;
  s.wall_s = started_ ? last_ - start_ : 0;
  s.display_fps = s.wall_s > 0 ? static_cast<double>(frames_) / s.wall_s : 0;
  return s;
}

}  // namespace teleopsim::drive
