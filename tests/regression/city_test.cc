// Issue 13, real city networks: routes written by `teleopsim scenario init` on OpenStreetMap
// imports that ship with SUMO ($SUMO_HOME/tools/game: the DRT district of Berlin-Adlershof and
// the A10KW motorway junction), with background traffic (docs/networks.md, section 5). The
// runs are in tests/regression/bounds.yaml (keys city_<route>_<mode>[_s<seed>]); every number
// asserted here was measured there.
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

// The outcome, collisions and red lights as measured (bounds.yaml records them), and the
// tracking RMS per section under its bound where the run is expected to finish.
void ExpectAsMeasured(const std::string& key) {
  const RunDigest& d = GetRun(B(), key);
  const RunBounds& rb = B().Run(key);
  EXPECT_EQ(d.outcome, rb.outcome) << key;
  EXPECT_EQ(d.red_light_violations, 0) << key;
  if (!rb.check_rms) return;
  for (const SectionDigest& s : d.sections) {
    ASSERT_TRUE(rb.max_rms_m.count(s.id)) << key << ": no bound for " << s.id << " (run tools/rebaseline)";
    EXPECT_LE(s.rms_m, rb.max_rms_m.at(s.id)) << key << " " << s.id;
  }
}

// nodelay, smith and srpt on seeds 1-3 (SUMO's seed changes the drivers and so the queues
// and the signal phases the ego meets); one test per mode keeps each under its time limit.
void ExpectMode(const std::string& route, const std::string& mode) {
  for (int seed = 1; seed <= 3; ++seed) {
    const std::string key = Key(route, mode, seed);
    ExpectAsMeasured(key);
    const RunDigest& d = GetRun(B(), key);
    if (B().Run(key).outcome == "finished") {
      EXPECT_EQ(d.collisions, 0) << key;
    }
    if (mode == "srpt") {
      EXPECT_EQ(d.nmpc_failures, 0) << key;
    }
  }
}

TEST(CityAdlershofA, Nodelay) { ExpectMode("adlershof_a", "nodelay"); }
TEST(CityAdlershofA, Smith) { ExpectMode("adlershof_a", "smith"); }
TEST(CityAdlershofA, Srpt) { ExpectMode("adlershof_a", "srpt"); }
TEST(CityAdlershofA, DelayedAsMeasured) { ExpectAsMeasured(Key("adlershof_a", "delayed", 1)); }
TEST(CityAdlershofB, Nodelay) { ExpectMode("adlershof_b", "nodelay"); }
TEST(CityAdlershofB, Smith) { ExpectMode("adlershof_b", "smith"); }
TEST(CityAdlershofB, Srpt) { ExpectMode("adlershof_b", "srpt"); }
TEST(CityAdlershofB, DelayedAsMeasured) { ExpectAsMeasured(Key("adlershof_b", "delayed", 1)); }

// A finding on the motorway-junction import: the queue the ego joins at the second signal never
// moves again (the car at its head stands at red for the rest of the run), so the run ends at
// its time limit; one SUMO car brushes the standing ego's side. Recorded as measured.
TEST(CityA10kw, StandsInAQueueThatNeverMoves) {
  const RunDigest& d = GetRun(B(), "city_a10kw_nodelay");
  EXPECT_EQ(d.outcome, "stopped");
  EXPECT_EQ(d.red_light_violations, 0);
  EXPECT_EQ(d.collisions_ego_ran_into_other, 0);
  EXPECT_LE(d.collisions, 1);
}

}  // namespace
}  // namespace teleopsim::regression
