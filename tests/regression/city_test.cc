// Issue 13, real city networks: routes written by `teleopsim scenario init` on OpenStreetMap
// imports that ship with SUMO ($SUMO_HOME/tools/game: the DRT district of Berlin-Adlershof and
// the A10KW motorway junction, its game signals as a fixed-time cycle), with background traffic
// (docs/networks.md, section 5). The runs are in tests/regression/bounds.yaml (keys
// city_<route>_<mode>[_s<seed>]); every number asserted here was measured there.
#include <gtest/gtest.h>

#include <string>

#include "tests/regression/regression_support.h"

namespace teleopsim::regression {
namespace {

const Bounds& B() {
  static const Bounds b = LoadBounds();
  return b;
}

std::string Key(const std::string& route, const std::string& mode, int seed) {
  return "city_" + route + "_" + mode + (seed == 1 ? "" : "_s" + std::to_string(seed));
}

// What the runs did that the "done" excludes, as measured (2026-12-17) and explained
// in docs/networks.md ("Measured on the shipped routes"); every other run has 0 of each.
struct Finding {
  int collisions = 0, red_lights = 0, nmpc_failures = 0;
};
Finding Measured(const std::string& key) {
  // Two Ipopt failures at the restart after the 7 m right turn; the fallback held the plan.
  if (key == "city_adlershof_a_srpt") return {0, 0, 2};
  // Seed 2, since the Riccati factorisation's reordered products (issue 16's speed work; the
  // same results to rounding on the paper track) and the nudge past car 98: four failed Ipopt
  // updates on the restarts from standstill in the queue before J6; the fallback held the plan,
  // the run finishes without a collision (measured 2026-12-18).
  if (key == "city_adlershof_a_srpt_s2") return {0, 0, 4};
  return {};
}

// The outcome and red lights as measured (bounds.yaml records the outcome), and the tracking
// RMS per section under its bound where the run is expected to finish.
void ExpectAsMeasured(const std::string& key) {
  const RunDigest& d = GetRun(B(), key);
  const RunBounds& rb = B().Run(key);
  EXPECT_EQ(d.outcome, rb.outcome) << key;
  EXPECT_EQ(d.red_light_violations, Measured(key).red_lights) << key;
  if (!rb.check_rms) return;
  for (const SectionDigest& s : d.sections) {
    ASSERT_TRUE(rb.max_rms_m.count(s.id)) << key << ": no bound for " << s.id << " (run tools/rebaseline)";
    EXPECT_LE(s.rms_m, rb.max_rms_m.at(s.id)) << key << " " << s.id;
  }
}

// nodelay, smith and srpt on seeds 1-3 (SUMO's seed changes the drivers and so the queues
// and the signal phases the ego meets); one test per mode keeps each under its time limit.
// The ego never runs into anyone; collisions and NMPC failures as measured.
void ExpectMode(const std::string& route, const std::string& mode) {
  for (int seed = 1; seed <= 3; ++seed) {
    const std::string key = Key(route, mode, seed);
    ExpectAsMeasured(key);
    const RunDigest& d = GetRun(B(), key);
    EXPECT_EQ(d.collisions_ego_ran_into_other, 0) << key;
    EXPECT_EQ(d.collisions, Measured(key).collisions) << key;
    if (mode == "srpt") {
      EXPECT_EQ(d.nmpc_failures, Measured(key).nmpc_failures) << key;
    }
  }
}

TEST(CityAdlershofA, Nodelay) { ExpectMode("adlershof_a", "nodelay"); }
TEST(CityAdlershofA, Smith) { ExpectMode("adlershof_a", "smith"); }
TEST(CityAdlershofA, Srpt) { ExpectMode("adlershof_a", "srpt"); }
// Seed 2, every mode: SUMO car 98 waits inside junction 1560592097 (its U-turn yields to the
// ego) with its front corner 0.84 m left of the reference, inside the corridor; the operator
// used to wait for it in turn, a deadlock until SUMO teleported it at 300 s and the run timed
// out. The operator now passes it with a lateral nudge (teleop/traffic_operator.h): the run
// finishes, and nobody is touched (docs/networks.md, "Measured on the shipped routes").
TEST(CityAdlershofA, Seed2PassesTheCarWaitingInJunction1560592097) {
  for (const char* mode : {"nodelay", "smith", "srpt"}) {
    const RunDigest& d = GetRun(B(), Key("adlershof_a", mode, 2));
    EXPECT_EQ(d.outcome, "finished") << mode;
    EXPECT_EQ(d.collisions, 0) << mode;
  }
}
TEST(CityAdlershofA, DelayedAsMeasured) { ExpectAsMeasured(Key("adlershof_a", "delayed", 1)); }
TEST(CityAdlershofB, Nodelay) { ExpectMode("adlershof_b", "nodelay"); }
TEST(CityAdlershofB, Smith) { ExpectMode("adlershof_b", "smith"); }
TEST(CityAdlershofB, Srpt) { ExpectMode("adlershof_b", "srpt"); }
// smith, seed 3: car 208 turns left from the opposite side of J4 (the permissive left turn) and
// stands inside the junction facing the ego, held by the car ahead of it; its lane passes 1.0 m
// from where the ego's bumper stood. The ego used to stop 3.8 m from its front bumper, and its
// turn swept the standing ego's front (1 collision, other_ran_into_ego). The operator now keeps
// its standstill distance to the room that car drives off into (teleop/corridor.h): it stands
// 7.8 m back, and the turn passes it (docs/networks.md, "Measured on the shipped routes").
TEST(CityAdlershofB, SmithSeed3StandsClearOfTheCarTurningOutOfJ4) {
  const RunDigest& d = GetRun(B(), Key("adlershof_b", "smith", 3));
  EXPECT_EQ(d.outcome, "finished");
  EXPECT_EQ(d.collisions, 0);
  EXPECT_EQ(d.collisions_other_ran_into_ego, 0);
}
TEST(CityAdlershofB, DelayedAsMeasured) { ExpectAsMeasured(Key("adlershof_b", "delayed", 1)); }

TEST(CityA10kw, Nodelay) { ExpectMode("a10kw", "nodelay"); }
TEST(CityA10kw, Smith) { ExpectMode("a10kw", "smith"); }
TEST(CityA10kw, Srpt) { ExpectMode("a10kw", "srpt"); }
TEST(CityA10kw, DelayedAsMeasured) { ExpectAsMeasured(Key("a10kw", "delayed", 1)); }

// Issue 16: srpt with the real-time-iteration solver where the restarts from standstill are
// (docs/nmpc.md, "Real-time iteration solver"): the A10KW run, whose one failed update was a
// cold QP jammed at the warm step rule (0.995 of the boundary), and Adlershof seed 3 (2 913
// low-speed updates), whose 5 failed updates and 4 safe stops were cold Gauss-Newton SQP
// solves circling the optimum at the steer limit and one warm QP at the IPM's iteration
// limit. Measured since: both finish, nobody touched, every update usable (Ipopt's own runs
// on these keys: 0 and 0 failed updates; on Adlershof seeds 1-2 it has 2 and 4, rti 0).
TEST(CityRti, RestartsFromStandstillWithoutAFailedUpdate) {
  for (const char* key : {"city_a10kw_srpt_rti", "city_adlershof_a_srpt_rti_s3"}) {
    ExpectAsMeasured(key);
    const RunDigest& d = GetRun(B(), key);
    EXPECT_EQ(d.outcome, "finished") << key;
    EXPECT_EQ(d.collisions, 0) << key;
    EXPECT_EQ(d.nmpc_failures, 0) << key;
    EXPECT_EQ(d.nmpc_safe_stops, 0) << key;
    EXPECT_GT(d.nmpc_low_speed_updates, 2000) << key;  // the restarts are there
  }
}

}  // namespace
}  // namespace teleopsim::regression
