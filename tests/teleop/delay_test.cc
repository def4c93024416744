// Delay models: constant, GEV (seeded), trace replay (loop/stop) and trace validation.
#include "teleop/delay.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/errors.h"

namespace teleopsim::teleop {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::string WriteFile(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "teleopsim_delay_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

TEST(DelayModel, PaperDefaults) {
  auto up = MakeDelayModel(PaperUplinkSpec(), 1);
  EXPECT_EQ(up->Sample(0), 60'000);  // tau1 = 60 ms
  EXPECT_EQ(up->Sample(12'345'678), 60'000);
  const DelaySpec down = PaperDownlinkSpec();
  EXPECT_EQ(down.kind, DelaySpec::Kind::kGev);
  EXPECT_DOUBLE_EQ(down.xi, 0.29);
  EXPECT_DOUBLE_EQ(down.mu_ms, 200);
  EXPECT_DOUBLE_EQ(down.sigma_ms, 9);
}

TEST(DelayModel, GevIsSeededAndAboveTheLowerBound) {
  auto a = MakeDelayModel(PaperDownlinkSpec(), 99);
  auto b = MakeDelayModel(PaperDownlinkSpec(), 99);
  auto c = MakeDelayModel(PaperDownlinkSpec(), 100);
  int differ = 0;
  for (int i = 0; i < 5000; ++i) {
    const SimTime da = a->Sample(i * 33'333), db = b->Sample(i * 33'333), dc = c->Sample(i * 33'333);
    EXPECT_EQ(da, db);
    differ += da != dc;
    EXPECT_GE(da, 168'966);  // lower bound 168.9655 ms, rounded up to the microsecond
  }
  EXPECT_GT(differ, 4900);  // another seed is another stream (ties at 1 us are rare)
}

TEST(DelayModel, GevRoundsTheDrawToTheMicrosecond) {
  GevDelay a({0.29, 200, 9}, 5), b({0.29, 200, 9}, 5);
  const double ms = a.SampleMs();
  EXPECT_EQ(b.Sample(0), FromMillis(ms));
}

TEST(DelayModel, GevBelowZeroIsClampedToZero) {
  // xi = -0.5, mu = 0: half of the mass is below zero -> those packets take 0 us.
  GevDelay d({-0.5, 0.0, 10.0}, 1);
  int zeros = 0;
  for (int i = 0; i < 1000; ++i) {
    const SimTime s = d.Sample(0);
    EXPECT_GE(s, 0);
    zeros += s == 0;
  }
  // F(0) = exp(-1) = 0.368 for z = 0; binomial sd for n = 1000 is 15.
  EXPECT_NEAR(zeros, 368, 5 * 15);
}

TEST(DelayModel, ValidateNamesTheField) {
  DelaySpec s = PaperDownlinkSpec();
  s.sigma_ms = 0;
  EXPECT_THAT([&] { s.Validate("scen.yaml", "network.downlink"); },
              ThrowsMessage<InputError>(HasSubstr("scen.yaml: network.downlink.sigma_ms: must be > 0")));
  DelaySpec c = PaperUplinkSpec();
  c.constant_ms = -1;
  EXPECT_THAT([&] { c.Validate("scen.yaml", "network.uplink"); },
              ThrowsMessage<InputError>(HasSubstr("network.uplink.constant_ms")));
  DelaySpec t;
  t.kind = DelaySpec::Kind::kTrace;
  EXPECT_THAT([&] { t.Validate("f", "up"); }, ThrowsMessage<InputError>(HasSubstr("up.trace_path")));
}

TEST(TraceDelay, ReplaysWithZeroOrderHoldAndLoops) {
  // Records at 10.0, 10.1, 10.2 s (t = 0, 0.1, 0.2 s relative); period 0.3 s.
  const std::string path = WriteFile("loop.csv", "send_time_s,delay_ms\n10.0,50\n10.1,70.5\n10.2,90\n");
  DelaySpec spec;
  spec.kind = DelaySpec::Kind::kTrace;
  spec.trace_path = path;
  auto d = MakeDelayModel(spec, 0);
  EXPECT_EQ(d->Sample(0), 50'000);
  EXPECT_EQ(d->Sample(99'999), 50'000);
  EXPECT_EQ(d->Sample(100'000), 70'500);
  EXPECT_EQ(d->Sample(299'999), 90'000);
  EXPECT_EQ(d->Sample(300'000), 50'000);  // wrapped: 0.3 s mod 0.3 s = 0
  EXPECT_EQ(d->Sample(450'000), 70'500);  // 0.45 mod 0.3 = 0.15 -> second record
  EXPECT_EQ(static_cast<TraceDelay*>(d.get())->Period(), 300'000);
}

TEST(TraceDelay, StopHoldsTheLastDelay) {
  const std::string path = WriteFile("stop.csv", "# measured 2024\n0,50\n0.1,70\n\n0.2,90\n");
  TraceDelay d(LoadDelayTrace(path), /*loop=*/false);
  EXPECT_EQ(d.Sample(150'000), 70'000);
  EXPECT_EQ(d.Sample(300'000), 90'000);
  EXPECT_EQ(d.Sample(1'000'000'000), 90'000);
}

TEST(TraceDelay, HeaderIsOptional) {
  EXPECT_EQ(LoadDelayTrace(WriteFile("nohdr.csv", "0,1\n1,2\n")).size(), 2u);
  const auto with = LoadDelayTrace(WriteFile("hdr.csv", " send_time_s , delay_ms \r\n0,1\r\n1,2\r\n"));
  ASSERT_EQ(with.size(), 2u);
  EXPECT_DOUBLE_EQ(with[1].delay_ms, 2.0);
}

struct BadTrace {
  const char* name;
  const char* text;
  const char* where;
  const char* what;
};

class MalformedTrace : public ::testing::TestWithParam<BadTrace> {};

TEST_P(MalformedTrace, NamesFileLineAndColumn) {
  const BadTrace& b = GetParam();
  const std::string path = WriteFile(std::string(b.name) + ".csv", b.text);
  EXPECT_THAT([&] { LoadDelayTrace(path); },
              ThrowsMessage<InputError>(AllOf(HasSubstr(path), HasSubstr(b.where), HasSubstr(b.what))));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, MalformedTrace,
    ::testing::Values(
        BadTrace{"nonnumeric", "send_time_s,delay_ms\n0,50\n0.1,abc\n", "line 3, column 2", "not a number"},
        BadTrace{"nonnumeric_time", "0,50\nx1,50\n", "line 2, column 1", "not a number"},
        BadTrace{"three_columns", "0,50\n0.1,60,7\n", "line 2, column 3", "expected 2 columns"},
        BadTrace{"one_column", "0,50\n0.1\n", "line 2, column 2", "expected 2 columns"},
        BadTrace{"negative", "0,50\n0.1,-3\n", "line 2, column 2", "must be >= 0"},
        // libFuzzer found this one: 4.4e77 ms overflowed SimTime to a negative delay.
        BadTrace{"huge_delay",
                 "21.5,44444444444444444444444444444444444444444444444444444444444444444444444444448\n",
                 "line 1, column 2", "must be <= 60000"},
        BadTrace{"huge_time", "0,50\n2e12,60\n", "line 2, column 1", "must be <= 1e12"},
        BadTrace{"decreasing", "0,50\n0.2,60\n0.1,60\n", "line 3, column 1", "decreases"},
        BadTrace{"empty", "", "", "no data rows"},
        BadTrace{"header_only", "send_time_s,delay_ms\n", "", "no data rows"}),
    [](const auto& case_info) { return std::string(case_info.param.name); });

TEST(TraceDelay, MissingFileIsAnInputError) {
  EXPECT_THAT([] { LoadDelayTrace("/nonexistent/trace.csv"); },
              ThrowsMessage<InputError>(HasSubstr("/nonexistent/trace.csv: cannot open")));
}

}  // namespace
}  // namespace teleopsim::teleop
