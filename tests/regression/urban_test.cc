// Issue 3: the urban scenario (scenarios/urban.yaml: 5 x 5 signalised grid, 600 random
// background vehicles, four right turns) driven in nodelay completes, with background
// traffic present around the ego, and tracks every section under the bounds of
// tests/regression/bounds.yaml (margin stated there).
#include <gtest/gtest.h>

#include "tests/regression/regression_support.h"

namespace teleopsim::regression {
namespace {

const Bounds& B() {
  static const Bounds b = LoadBounds();
  return b;
}

TEST(UrbanNoDelay, CompletesWithBackgroundTrafficPresent) {
  const RunDigest& d = GetRun(B(), "urban_nodelay");
  EXPECT_EQ(d.outcome, "finished");
  EXPECT_TRUE(d.completed);
  EXPECT_EQ(d.collisions, 0);
  // Traffic snapshots are taken every 0.5 s (schedule.h snapshot_period) over a ~390 s run,
  // keeping the vehicles within 100 m of the ego (loop.h kSnapshotRadiusM); the 120 s warm-up
  // has filled the grid (measured: at most 6 vehicles within 100 m of the ego at once).
  EXPECT_GT(d.snapshots, 10);
  EXPECT_GE(d.max_vehicles_in_snapshot, 4);
}

TEST(UrbanNoDelay, EverySectionUnderBounds) {
  const RunDigest& d = GetRun(B(), "urban_nodelay");
  const RunBounds& rb = B().Run("urban_nodelay");
  ASSERT_FALSE(d.sections.empty());
  for (const SectionDigest& s : d.sections) {
    EXPECT_TRUE(s.complete) << s.id;
    ASSERT_TRUE(rb.max_rms_m.count(s.id)) << "no bound for " << s.id << " (run tools/rebaseline)";
    EXPECT_LE(s.rms_m, rb.max_rms_m.at(s.id)) << s.id;
  }
  EXPECT_LE(d.overall_rms_m, rb.max_rms_m.at("overall"));
}

}  // namespace
}  // namespace teleopsim::regression
