// Issue 12, traffic in the loop: the operator drives in the street it sees (docs/operators.md,
// "Driving in traffic"), on the shipped scenarios. Every number asserted here was measured
// (docs/operators.md, "Measured"); runs come from tests/regression/bounds.yaml.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "tests/regression/regression_support.h"

namespace teleopsim::regression {
namespace {

const Bounds& B() {
  static const Bounds b = LoadBounds();
  return b;
}

std::string UrbanKey(const std::string& mode, int seed) {
  return "urban_" + mode + (seed == 1 ? "" : "_s" + std::to_string(seed));
}

void ExpectSectionsUnderBounds(const std::string& key) {
  const RunDigest& d = GetRun(B(), key);
  const RunBounds& rb = B().Run(key);
  for (const SectionDigest& s : d.sections) {
    ASSERT_TRUE(rb.max_rms_m.count(s.id)) << key << ": no bound for " << s.id << " (run tools/rebaseline)";
    EXPECT_LE(s.rms_m, rb.max_rms_m.at(s.id)) << key << " " << s.id;
  }
}

// urban.yaml, seeds 1-4 (SUMO's seed changes the drivers' imperfection and so the queues and
// the signal phases the ego meets): nodelay, smith and srpt finish with no collision and no red
// light run; nobody runs into the ego while it stands at the lights or in queues.
TEST(TrafficUrban, NodelaySmithSrptFinishWithoutCollisionsOrRedLightRuns) {
  for (const char* mode : {"nodelay", "smith", "srpt"}) {
    for (int seed = 1; seed <= 4; ++seed) {
      const std::string key = UrbanKey(mode, seed);
      const RunDigest& d = GetRun(B(), key);
      EXPECT_EQ(d.outcome, "finished") << key;
      EXPECT_EQ(d.collisions, 0) << key;
      EXPECT_EQ(d.red_light_violations, 0) << key;
      EXPECT_GE(d.stops, 3) << key << ": the route has six signalised junctions; it stops at some";
      ExpectSectionsUnderBounds(key);
    }
  }
}

// delayed at its 12 km/h, as measured (docs/operators.md).
TEST(TrafficUrban, DelayedAtTwelveKmhAsMeasured) {
  for (int seed = 1; seed <= 4; ++seed) {
    const std::string key = UrbanKey("delayed", seed);
    const RunDigest& d = GetRun(B(), key);
    EXPECT_EQ(d.outcome, B().Run(key).outcome) << key;
    EXPECT_EQ(d.collisions, 0) << key;
    EXPECT_EQ(d.red_light_violations, 0) << key;
    EXPECT_NEAR(d.speed_kmh, 12.0, 1e-9);
    ExpectSectionsUnderBounds(key);
  }
}

// No rear-end collision caused by the traffic behind in any urban run: the ego stands at red
// lights and in queues dozens of times over the 16 runs with traffic arriving behind it.
TEST(TrafficUrban, NoVehicleRunsIntoTheEgo) {
  for (const char* mode : {"nodelay", "delayed", "smith", "srpt"})
    for (int seed = 1; seed <= 4; ++seed)
      EXPECT_EQ(GetRun(B(), UrbanKey(mode, seed)).collisions_other_ran_into_ego, 0) << mode << seed;
}

// Stop-and-go in srpt: every NMPC solve usable, the low-speed law covers standstill, and the
// car starts again after every stop (it finishes).
TEST(TrafficSrpt, StopAndGoWithoutFailedSolvesOrStalls) {
  for (const std::string& key : std::vector<std::string>{
           UrbanKey("srpt", 1), UrbanKey("srpt", 2), UrbanKey("srpt", 3), UrbanKey("srpt", 4),
           std::string("lead_brake_srpt"), std::string("yield_srpt")}) {
    const RunDigest& d = GetRun(B(), key);
    EXPECT_EQ(d.outcome, "finished") << key;
    EXPECT_GT(d.nmpc_solves, 1000) << key;
    EXPECT_EQ(d.nmpc_failures, 0) << key;
    EXPECT_EQ(d.nmpc_safe_stops, 0) << key;
    EXPECT_GT(d.nmpc_low_speed_updates, 0) << key << ": it did stand still";
  }
}

// lead_brake.yaml: the lead, followed at about 18 m, brakes at 6 m/s^2 to a stop. nodelay and
// srpt (its NMPC allowed to brake to the tyre limit, srpt.decel_max_per_mu: 8) stop behind it
// without a collision; smith and delayed as measured. The minimum TTC is recorded for each
// (docs/operators.md, "Measured").
TEST(TrafficLeadBrake, NodelayAndSrptStopBehindTheLead) {
  const RunDigest& nodelay = GetRun(B(), "lead_brake_nodelay");
  EXPECT_EQ(nodelay.outcome, "finished");
  EXPECT_EQ(nodelay.collisions, 0);
  EXPECT_GT(nodelay.min_ttc_s, 1.0);  // measured 1.49 s
  const RunDigest& srpt = GetRun(B(), "lead_brake_srpt");
  EXPECT_EQ(srpt.outcome, "finished");
  EXPECT_EQ(srpt.collisions, 0);
  EXPECT_GT(srpt.min_ttc_s, 0.2);  // measured 0.33 s: it stops late, after the dead time
}

// Finding: with the paper's bound a >= -4 mu_cons (-3.6 m/s^2 at mu_cons 0.9) srpt runs into
// the lead: its NMPC brakes at the bound from about 1 s after the lead does and is still at
// about 0.9 m/s when the gap closes (t = 29.04 s). The other modes brake through the cruise PI with the
// operator's acceleration (up to -8 m/s^2) and stop.
TEST(TrafficLeadBrake, SrptWithThePapersDecelerationBoundRunsIntoTheLead) {
  const RunDigest& d = GetRun(B(), "lead_brake_srpt_paper_decel");
  EXPECT_EQ(d.collisions, 1);
  EXPECT_EQ(d.collisions_ego_ran_into_other, 1);
  EXPECT_EQ(d.nmpc_failures, 0);
}

TEST(TrafficLeadBrake, SmithAndDelayedAsMeasured) {
  for (const char* key : {"lead_brake_smith", "lead_brake_delayed"}) {
    const RunDigest& d = GetRun(B(), key);
    EXPECT_EQ(d.outcome, "finished") << key;
    EXPECT_EQ(d.collisions, 0) << key;
    EXPECT_TRUE(std::isfinite(d.min_ttc_s)) << key;
    EXPECT_GT(d.min_ttc_s, 0.5) << key;
  }
}

// yield.yaml: every mode waits for a gap in the major-road traffic and crosses unhurt; the
// cruise operator (no yielding) on the same seed runs into a major-road car: the yielding is
// what keeps the others out of it.
TEST(TrafficYield, EveryModeYieldsAndCrosses) {
  for (const char* key : {"yield_nodelay", "yield_delayed", "yield_smith", "yield_srpt"}) {
    const RunDigest& d = GetRun(B(), key);
    EXPECT_EQ(d.outcome, "finished") << key;
    EXPECT_EQ(d.collisions, 0) << key;
    EXPECT_GE(d.stops, 1) << key << ": it stopped at the minor road's stop line";
  }
  const RunDigest& control = GetRun(B(), "yield_cruise_nodelay");
  EXPECT_GE(control.collisions, 1);
}

// The paper track with the traffic operator: the parked car in section C is beside the
// reference's double lane change, not in its corridor, so the car never stops and every
// section is driven at V_ref as before.
TEST(TrafficPaperTrack, TrafficOperatorDoesNotStopForTheParkedCar) {
  for (const char* key : {"paper_traffic_nodelay", "paper_traffic_srpt"}) {
    const RunDigest& d = GetRun(B(), key);
    EXPECT_EQ(d.outcome, "finished") << key;
    EXPECT_EQ(d.stops, 0) << key;
    for (const SectionDigest& s : d.sections) {
      EXPECT_TRUE(s.complete) << key << " " << s.id;
      // At most 5 % under V_ref anywhere in C: no braking for the parked car.
      if (s.id == "C") {
        EXPECT_GT(s.min_speed_mps, 0.95 * d.speed_kmh / 3.6) << key;
      }
    }
    ExpectSectionsUnderBounds(key);
  }
}

}  // namespace
}  // namespace teleopsim::regression
