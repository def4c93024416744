// FifoChannel: FIFO order under heavy-tailed delays, delivery at the poll tick, outages and
// extra-delay windows.
#include "teleop/channel.h"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "teleop/messages.h"

namespace teleopsim::teleop {
namespace {

// A model that returns a scripted sequence of delays.
class ScriptedDelay final : public DelayModel {
 public:
  explicit ScriptedDelay(std::vector<SimTime> d) : d_(std::move(d)) {}
  SimTime Sample(SimTime) override { return d_[i_++ % d_.size()]; }

 private:
  std::vector<SimTime> d_;
  std::size_t i_ = 0;
};

TEST(FifoChannel, NoOvertakingUnderHeavyTailedDelays) {
  // Frames every 1 ms with GEV(0.29, 30 ms, 20 ms) delays: the spread (tens of ms) is far
  // above the send spacing, so without FIFO most packets would overtake.
  FifoChannel<StateFrame> ch(std::make_unique<GevDelay>(GevParams{0.29, 30.0, 20.0}, 17));
  GevDelay shadow(GevParams{0.29, 30.0, 20.0}, 17);  // same seed: the delays the channel draws
  std::vector<SimTime> unconstrained;
  constexpr int kN = 20'000;
  for (int k = 0; k < kN; ++k) {
    StateFrame f;
    f.capture_time = k * 1000;
    ASSERT_TRUE(ch.Send(f.capture_time, f));
    unconstrained.push_back(f.capture_time + shadow.Sample(0));
  }
  std::vector<FifoChannel<StateFrame>::Delivery> got;
  for (SimTime now = 0; got.size() < static_cast<std::size_t>(kN); now += 1000) {
    for (auto& d : ch.ReceiveDeliveries(now)) {
      EXPECT_LE(d.arrival_time, now);
      EXPECT_GT(d.arrival_time, now - 1000);  // delivered at the first tick >= arrival
      got.push_back(d);
    }
    ASSERT_LT(now, SimTime{1'000'000'000});
  }
  SimTime running_max = 0;
  int held_back = 0;
  for (int k = 0; k < kN; ++k) {
    EXPECT_EQ(got[k].packet.capture_time, k * 1000);  // send order kept
    running_max = std::max(running_max, unconstrained[k]);
    EXPECT_EQ(got[k].arrival_time, running_max);  // a_k = max(s_k + d_k, a_{k-1})
    held_back += got[k].arrival_time > unconstrained[k];
  }
  // The FIFO rule must actually have bitten (it does for most packets here).
  EXPECT_GT(held_back, kN / 2);
  EXPECT_EQ(ch.Delivered(), static_cast<std::uint64_t>(kN));
  EXPECT_EQ(ch.InFlight(), 0u);
}

TEST(FifoChannel, ReceiveReturnsAllArrivedInOrder) {
  FifoChannel<SteerCommand> ch(std::make_unique<ScriptedDelay>(std::vector<SimTime>{50, 10, 10}));
  for (SimTime t : {0, 5, 10}) {
    SteerCommand c;
    c.send_time = t;
    ch.Send(t, c);
  }
  // Arrivals: 50, max(15, 50) = 50, max(20, 50) = 50.
  EXPECT_TRUE(ch.Receive(49).empty());
  const auto r = ch.Receive(50);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].send_time, 0);
  EXPECT_EQ(r[2].send_time, 10);
}

TEST(FifoChannel, OutageDropsPacketsSentInsideAndKeepsTheOthersDelays) {
  auto make = [] { return std::make_unique<GevDelay>(GevParams{0.29, 200.0, 9.0}, 3); };
  FifoChannel<StateFrame> clean(make()), cut(make());
  cut.AddOutage(100'000, 200'000);  // [0.1 s, 0.2 s)
  std::vector<SimTime> sent_ok;
  for (SimTime t = 0; t < 400'000; t += 10'000) {
    StateFrame f;
    f.capture_time = t;
    clean.Send(t, f);
    const bool ok = cut.Send(t, f);
    EXPECT_EQ(ok, t < 100'000 || t >= 200'000) << t;
  }
  EXPECT_EQ(cut.Dropped(), 10u);
  const auto a = clean.ReceiveDeliveries(10'000'000), b = cut.ReceiveDeliveries(10'000'000);
  ASSERT_EQ(b.size(), a.size() - 10);
  // Packets before the outage are unaffected; after it, each has the same raw delay as in
  // the clean channel, so its arrival can only be earlier or equal (fewer to queue behind).
  for (std::size_t i = 0; i < 10; ++i) EXPECT_EQ(b[i].arrival_time, a[i].arrival_time);
  for (std::size_t i = 10; i < b.size(); ++i) {
    EXPECT_EQ(b[i].send_time, a[i + 10].send_time);
    EXPECT_LE(b[i].arrival_time, a[i + 10].arrival_time);
  }
}

TEST(FifoChannel, ExtraDelayWindowAddsToPacketsSentInside) {
  FifoChannel<SteerCommand> ch(std::make_unique<ConstantDelay>(60'000));
  ch.AddExtraDelay(1'000'000, 2'000'000, 500'000);
  for (SimTime t : {SimTime{999'999}, SimTime{1'000'000}, SimTime{1'999'999}, SimTime{2'000'000}})
    ch.Send(t, {});
  const auto d = ch.ReceiveDeliveries(100'000'000);
  ASSERT_EQ(d.size(), 4u);
  EXPECT_EQ(d[0].arrival_time, 1'059'999);
  EXPECT_EQ(d[1].arrival_time, 1'560'000);
  EXPECT_EQ(d[2].arrival_time, 2'559'999);
  // Sent at 2.0 s (window is half-open) with 60 ms, but FIFO holds it behind the previous.
  EXPECT_EQ(d[3].arrival_time, 2'559'999);
}

}  // namespace
}  // namespace teleopsim::teleop
