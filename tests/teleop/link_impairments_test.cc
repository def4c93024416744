// Packet loss (Bernoulli, Gilbert-Elliott), AR(1) jitter, their independence from the delay
// draws, lost trace records, and the send/receive log import (docs/delay.md, "Loss and
// jitter", "Importing a measurement").
#include "teleop/link_impairments.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/errors.h"
#include "teleop/channel.h"
#include "teleop/delay.h"

namespace teleopsim::teleop {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr int kPackets = 200'000;

std::string WriteFile(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "teleopsim_link_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

LossSpec Gilbert(double rate, double burst) {
  LossSpec s;
  s.kind = LossSpec::Kind::kGilbertElliott;
  s.rate = rate;
  s.burst_packets = burst;
  return s;
}

struct LossRuns {
  double rate = 0, mean_burst = 0;
};
LossRuns Measure(LossModel& m) {
  int lost = 0, bursts = 0;
  bool prev = false;
  for (int k = 0; k < kPackets; ++k) {
    const bool l = m.NextLost();
    lost += l;
    bursts += l && !prev;
    prev = l;
  }
  return {static_cast<double>(lost) / kPackets, bursts > 0 ? static_cast<double>(lost) / bursts : 0.0};
}

TEST(LossModel, BernoulliRate) {
  LossSpec s;
  s.kind = LossSpec::Kind::kBernoulli;
  s.rate = 0.05;
  LossModel m(s, 7);
  const LossRuns r = Measure(m);
  // Binomial standard error sqrt(p (1 - p) / n) = 0.00049: 4 of them.
  EXPECT_NEAR(r.rate, 0.05, 0.002);
  // Independent losses: runs of mean length 1 / (1 - p) = 1.053.
  EXPECT_NEAR(r.mean_burst, 1.0 / 0.95, 0.02);
}

TEST(LossModel, GilbertRateAndBurstLength) {
  LossModel m(Gilbert(0.05, 4.0), 11);
  EXPECT_NEAR(m.p_bad_to_good(), 0.25, 1e-12);
  EXPECT_NEAR(m.p_good_to_bad(), 0.25 * 0.05 / 0.95, 1e-12);
  const LossRuns r = Measure(m);
  // The chain's correlation 1 - p_gb - p_bg = 0.737 inflates the variance of the mean by
  // (1 + 0.737) / (1 - 0.737) = 6.6: standard error 0.00126, tolerance ~5 of them.
  EXPECT_NEAR(r.rate, 0.05, 0.006);
  // ~2,500 geometric bursts of mean 4 (sd 3.5): standard error 0.07.
  EXPECT_NEAR(r.mean_burst, 4.0, 0.3);
}

TEST(LossModel, ElliottStatesLoseWithTheirOwnProbability) {
  LossSpec s = Gilbert(0.10, 10.0);
  s.loss_good = 0.01;
  s.loss_bad = 0.5;  // pi_B = (0.10 - 0.01) / 0.49 = 0.184
  LossModel m(s, 3);
  EXPECT_NEAR(Measure(m).rate, 0.10, 0.01);  // variance inflated by the 10-packet stays
}

TEST(LossModel, SameSeedSameLosses) {
  LossModel a(Gilbert(0.2, 3.0), 5), b(Gilbert(0.2, 3.0), 5), c(Gilbert(0.2, 3.0), 6);
  int same = 0, differ = 0;
  for (int k = 0; k < 1000; ++k) {
    const bool la = a.NextLost(), lb = b.NextLost(), lc = c.NextLost();
    same += la == lb;
    differ += la != lc;
  }
  EXPECT_EQ(same, 1000);
  EXPECT_GT(differ, 50);
}

TEST(LossSpec, ValidationNamesTheField) {
  LossSpec s = Gilbert(0.9, 1.0);  // pi_B = 0.9: the good state would last 1/9 packet
  EXPECT_THAT([&] { s.Validate("x.yaml", "network.downlink.loss"); },
              ThrowsMessage<InputError>(HasSubstr("network.downlink.loss.burst_packets")));
  s = Gilbert(0.6, 5.0);
  s.loss_bad = 0.5;
  EXPECT_THAT([&] { s.Validate("x.yaml", "network.uplink.loss"); },
              ThrowsMessage<InputError>(HasSubstr("network.uplink.loss.rate")));
  JitterSpec j;
  j.kind = JitterSpec::Kind::kAr1;
  j.sigma_ms = 5;
  j.correlation = 1.0;
  EXPECT_THAT([&] { j.Validate("x.yaml", "network.downlink.jitter"); },
              ThrowsMessage<InputError>(HasSubstr("network.downlink.jitter.correlation")));
}

TEST(Ar1Jitter, StationaryDeviationAndCorrelation) {
  DelaySpec base;
  base.kind = DelaySpec::Kind::kConstant;
  base.constant_ms = 100;
  JitterSpec j;
  j.kind = JitterSpec::Kind::kAr1;
  j.sigma_ms = 10;
  j.correlation = 0.8;
  auto model = WithJitter(MakeDelayModel(base, 1), j, 42);
  std::vector<double> d(kPackets);
  for (int k = 0; k < kPackets; ++k) d[k] = ToSeconds(model->Sample(static_cast<SimTime>(k) * 33'333)) * 1e3;
  double mean = 0;
  for (double v : d) mean += v;
  mean /= kPackets;
  double var = 0, cov = 0;
  for (int k = 0; k < kPackets; ++k) {
    var += (d[k] - mean) * (d[k] - mean);
    if (k > 0) cov += (d[k] - mean) * (d[k - 1] - mean);
  }
  var /= kPackets;
  cov /= kPackets - 1;
  // Standard errors for an AR(1) with rho = 0.8 and n = 2e5: mean 10 sqrt(9 / n) = 0.067 ms,
  // sd ~0.026 ms, lag-1 correlation (1 - rho^2) / sqrt(n) = 0.0008. Tolerances ~4-6 of them.
  // (Clamping at 0 never acts: 100 ms is 10 sigma above it.)
  EXPECT_NEAR(mean, 100.0, 0.3);
  EXPECT_NEAR(std::sqrt(var), 10.0, 0.15);
  EXPECT_NEAR(cov / var, 0.8, 0.005);
}

TEST(FifoChannelLoss, LossLeavesTheOtherPacketsDelaysAndCountsApart) {
  // Same seeds with and without loss (and an outage): the lossy channel delivers every
  // packet it does not lose no later than the clean one.
  DelaySpec base;
  base.kind = DelaySpec::Kind::kGev;
  FifoChannel<int> clean(MakeDelayModel(base, 9)), lossy(MakeDelayModel(base, 9));
  lossy.SetLoss(MakeLossModel(Gilbert(0.1, 3.0), 4));
  lossy.AddOutage(FromSeconds(10.0), FromSeconds(11.0));
  std::vector<SimTime> clean_arrival(3000, -1), lossy_arrival(3000, -1);
  for (int k = 0; k < 3000; ++k) {
    const SimTime t = k * 33'333;
    clean.Send(t, k);
    lossy.Send(t, k);
  }
  for (const auto& d : clean.ReceiveDeliveries(FromSeconds(1000))) clean_arrival[d.packet] = d.arrival_time;
  for (const auto& d : lossy.ReceiveDeliveries(FromSeconds(1000))) lossy_arrival[d.packet] = d.arrival_time;
  int delivered = 0, equal = 0, later = 0;
  for (int k = 0; k < 3000; ++k) {
    if (lossy_arrival[k] < 0) continue;
    ++delivered;
    equal += lossy_arrival[k] == clean_arrival[k];
    later += lossy_arrival[k] > clean_arrival[k];
  }
  EXPECT_EQ(lossy.Sent(), 3000u);
  EXPECT_EQ(lossy.Dropped(), 30u);  // 1 s of 30 Hz packets in the outage
  EXPECT_EQ(static_cast<std::uint64_t>(delivered), 3000u - 30u - lossy.Lost());
  EXPECT_NEAR(static_cast<double>(lossy.Lost()) / 2970.0, 0.1, 0.04);  // bursts of 3: se ~0.01
  // A delivered packet arrives at its own s + d or behind a delivered predecessor: losing
  // packets can only release a FIFO hold, never add one, and the draws are the same.
  EXPECT_EQ(later, 0);
  // GEV(0.29, 200, 9) at 33 ms spacing rarely makes FIFO hold a packet: nearly all equal.
  EXPECT_GT(equal, delivered * 99 / 100);
}

TEST(TraceDelay, LostRecordsAreLost) {
  const std::string path = WriteFile("lost.csv", "send_time_s,delay_ms\n0,200\n0.1,lost\n0.2,210\n");
  const auto points = LoadDelayTrace(path);
  ASSERT_EQ(points.size(), 3u);
  EXPECT_TRUE(points[1].lost);
  TraceDelay t(points, true);
  EXPECT_FALSE(t.Draw(FromSeconds(0.05)).lost);
  EXPECT_TRUE(t.Draw(FromSeconds(0.15)).lost);
  EXPECT_EQ(t.Draw(FromSeconds(0.15)).delay, FromMillis(200));  // the held delay
  EXPECT_FALSE(t.Draw(FromSeconds(0.25)).lost);
  EXPECT_TRUE(t.Draw(FromSeconds(0.45)).lost);  // looped: 0.45 mod 0.3 = 0.15
  FifoChannel<int> ch(std::make_unique<TraceDelay>(points, true));
  for (int k = 0; k < 30; ++k) ch.Send(k * 10'000, k);  // 10 ms apart over one period
  EXPECT_EQ(ch.Lost(), 10u);
}

TEST(ImportSendReceiveLog, UnsynchronisedNanosecondEpochClocks) {
  // Epoch nanoseconds (1.7e18): differences must be taken before scaling to keep 1 us.
  const std::string path = WriteFile("ns.log",
                                     "# sender receiver\n"
                                     "tx_ns rx_ns\n"
                                     "1700000000020000000 1700000005220123000\n"
                                     "1700000000000000000 1700000005210000000\n"
                                     "1700000000040000000 -\n"
                                     "1700000000060000000\t1700000005265000000\n");
  SendReceiveImport opt;
  opt.unit_s = 1e-9;
  opt.min_delay_ms = 20.0;
  const ImportedTrace t = ImportSendReceiveLog(path, opt);
  ASSERT_EQ(t.points.size(), 4u);
  EXPECT_EQ(t.lost, 1u);
  // Sorted by send time. Raw delays 5210, 5200.123, lost, 5205 ms; the smallest becomes
  // 20 ms. Tolerance 1 ns: long double parsing keeps the nanoseconds (a double would not).
  EXPECT_DOUBLE_EQ(t.points[0].send_time_s, 0.0);
  EXPECT_NEAR(t.points[1].send_time_s, 0.020, 1e-12);
  EXPECT_NEAR(t.offset_ms, 20.0 - 5200.123, 1e-6);
  EXPECT_NEAR(t.points[0].delay_ms, 29.877, 1e-6);
  EXPECT_NEAR(t.points[1].delay_ms, 20.0, 1e-6);
  EXPECT_TRUE(t.points[2].lost);
  EXPECT_NEAR(t.points[3].delay_ms, 24.877, 1e-6);
  // Round trip through the trace CSV.
  const std::string csv = WriteFile("ns_trace.csv", "");
  WriteDelayTrace(csv, t.points, "test");
  const auto back = LoadDelayTrace(csv);
  ASSERT_EQ(back.size(), 4u);
  EXPECT_TRUE(back[2].lost);
  EXPECT_NEAR(back[0].delay_ms, 29.877, 1e-9);  // written with 3 decimals (1 us)
}

TEST(ImportSendReceiveLog, ErrorsNameTheLine) {
  const std::string early = WriteFile("early.log", "0.0 0.2\n0.1 0.05\n");
  EXPECT_THAT([&] { (void)ImportSendReceiveLog(early, {}); },
              ThrowsMessage<InputError>(HasSubstr("line 2: received before sent")));
  const std::string junk = WriteFile("junk.log", "0.0 0.2\n0.1 soon\n");
  EXPECT_THAT([&] { (void)ImportSendReceiveLog(junk, {}); },
              ThrowsMessage<InputError>(HasSubstr("line 2: receive time is not a number")));
}

}  // namespace
}  // namespace teleopsim::teleop
