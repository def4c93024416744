// SmoothInTube against geometry worked by hand (a straight, an arc, a kink, a corner the tube
// makes too tight, a lane change, OSM-like short kinked segments) and against two real
// junction turns of an OSM-imported SUMO network. Bounds are asserted where the method
// promises them (tube: always; curvature: where the tube leaves room), with the measured
// values noted next to each tolerance.
#include "teleop/reference_smoothing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "tests/teleop/osm_like.h"

namespace teleopsim::teleop {
namespace {

using Points = std::vector<Eigen::Vector2d>;

// The car's bound: minimum turning radius L / tan(25 deg) = 3.019 / 0.4663 = 6.47 m, margin 1.08.
constexpr double kCarBound = 1.0 / (6.5 * 1.08);  // 0.1425 1/m

TubeSmoothing Params(double tube_m, double max_curvature) {
  TubeSmoothing p;
  p.tube_m = tube_m;
  p.max_curvature = max_curvature;
  return p;
}

// Heading of the first and last input segments.
double StartHeading(const Points& c) { return std::atan2(c[1].y() - c[0].y(), c[1].x() - c[0].x()); }
double EndHeading(const Points& c) {
  const auto& a = c[c.size() - 2];
  const auto& b = c.back();
  return std::atan2(b.y() - a.y(), b.x() - a.x());
}

// End points are the input's to rounding; end headings the input's end segments' (the curve
// leaves along x_1 + 2 x_0 - 3 x_first, which the passes never turn).
void ExpectEndsKept(const ReferencePath& ref, const Points& c) {
  const auto& s = ref.Samples();
  ASSERT_GE(s.size(), 2u);
  EXPECT_NEAR(s.front().x, c.front().x(), 1e-9);
  EXPECT_NEAR(s.front().y, c.front().y(), 1e-9);
  EXPECT_NEAR(s.back().x, c.back().x(), 1e-9);
  EXPECT_NEAR(s.back().y, c.back().y(), 1e-9);
  EXPECT_NEAR(s.front().heading, StartHeading(c), 1e-9);
  EXPECT_NEAR(std::remainder(s.back().heading - EndHeading(c), 2 * M_PI), 0.0, 1e-9);
}

TEST(SmoothInTube, StraightLineStaysExactlyStraight) {
  // Every knot lies on y = 0 and every y update is a multiple of y: y stays exactly 0.
  const Points c{{0, 0}, {100, 0}};
  const ReferencePath ref = SmoothInTube(c, Params(0.5, kCarBound));
  const ReferenceQuality q = MeasureReference(ref, c);
  EXPECT_LE(q.max_offset_m, 1e-12);
  EXPECT_LE(q.max_curvature, 1e-12);
  EXPECT_NEAR(q.length_m, 100.0, 1e-9);
  for (const auto& s : ref.Samples()) EXPECT_LE(s.s - ref.Samples()[0].s, 100.0 + 1e-9);
  ExpectEndsKept(ref, c);
}

TEST(SmoothInTube, ArcKeepsItsCurvature) {
  // Quarter circle R = 25 m as a 100-gon (0.39 m chords), curvature 0.04 1/m, far under the
  // bound: the smoothing must leave it alone. Tolerance 1.5 % from 5 m after the start to 5 m
  // before the end (measured 0.0399-0.0405); the ends bend a little differently because the
  // kept end headings are those of the end chords, 0.008 rad off the circle's tangents, and
  // the 2.5 m kink smoothing spreads that over ~10 m (measured 0.0367-0.0394 in the first 5 m).
  Points c;
  for (int i = 0; i <= 100; ++i) {
    const double a = -M_PI / 2 + M_PI / 2 * i / 100;
    c.emplace_back(25 * std::cos(a), 25 * std::sin(a));
  }
  const ReferencePath ref = SmoothInTube(c, Params(0.5, kCarBound));
  const ReferenceQuality q = MeasureReference(ref, c);
  for (const auto& s : ref.Samples()) {
    if (s.s < 5.0 || s.s > ref.Length() - 5.0) continue;
    EXPECT_NEAR(s.curvature, 0.04, 0.0006) << "at s = " << s.s;
  }
  EXPECT_NEAR(q.length_m, M_PI / 2 * 25, 0.05);  // 39.27 m; measured 39.27
  EXPECT_LE(q.max_offset_m, 0.02);               // measured 0.011 m
  EXPECT_LE(q.max_curvature_jump, 0.002);        // measured 0.0005 1/m
  ExpectEndsKept(ref, c);
}

TEST(SmoothInTube, RightAngleKinkMeetsTheBoundInAWideTube) {
  // Two straights meeting at 90 deg. An arc of radius 7 m tangent to both cuts the corner by
  // 7 (sqrt 2 - 1) / sqrt 2 = 2.05 m from either leg; with clothoid transitions (continuous
  // curvature) somewhat more: a 4 m tube leaves room. Measured: max curvature 0.1420, offset
  // 1.60 m.
  const Points c{{0, 0}, {50, 0}, {50, 50}};
  const ReferencePath ref = SmoothInTube(c, Params(4.0, 1.0 / 7.0));
  const ReferenceQuality q = MeasureReference(ref, c);
  EXPECT_LE(q.max_curvature, 1.0 / 7.0);
  EXPECT_LE(q.max_offset_m, 4.0);
  EXPECT_GT(q.max_offset_m, 1.4);  // it did have to cut the corner
  // Continuous curvature: between 0.25 m samples it changes by at most 0.01 1/m (measured
  // 0.0077), where the plain polyline jumps from 0 to 1/(0.25 m) at the vertex.
  EXPECT_LE(q.max_curvature_jump, 0.01);
  ExpectEndsKept(ref, c);
}

TEST(SmoothInTube, CornerTooTightForTheTubeStaysInsideAndReportsIt) {
  // The same 90 deg kink with a 0.5 m tube. No curve inside it can turn with less curvature
  // than the arc tangent to the outer tube edges through the inner tube corner, radius
  // 2 sqrt 2 r / (sqrt 2 - 1) = 6.83 r = 3.41 m (curvature 0.293): the bound 1/7 cannot be
  // met and is not; the tube holds. The curvature comes within 30 % of that arc's (measured
  // 0.348: the continuous-curvature transitions cost the rest).
  const Points c{{0, 0}, {50, 0}, {50, 50}};
  const ReferencePath ref = SmoothInTube(c, Params(0.5, 1.0 / 7.0));
  const ReferenceQuality q = MeasureReference(ref, c);
  EXPECT_LE(q.max_offset_m, 0.5);
  EXPECT_GT(q.max_curvature, 1.0 / 7.0);
  EXPECT_GE(q.max_curvature, 0.29);
  EXPECT_LE(q.max_curvature, 1.3 * 0.293);
  EXPECT_NEAR(q.s_at_max_curvature, 49.8, 1.0);  // at the corner
  ExpectEndsKept(ref, c);
}

TEST(SmoothInTube, LaneChangeComesOutSmooth) {
  // A centre line that shifts 3.2 m to the next lane over 30 m as a straight ramp: two kinks of
  // atan(3.2 / 30) = 6.1 deg. Smoothed into an S whose curvature stays small and changes
  // gradually (measured: max 0.0142 1/m, jump 0.0006 1/m per 0.25 m, offset 0.084 m), where
  // today's 4 m moving average jumps by 0.012 1/m at the edges of its window.
  const Points c{{0, 0}, {50, 0}, {80, 3.2}, {150, 3.2}};
  const ReferencePath ref = SmoothInTube(c, Params(0.5, kCarBound));
  const ReferenceQuality q = MeasureReference(ref, c);
  const ReferenceQuality today = MeasureReference(ReferencePath::FromPolyline(c, 0.25, 4.0), c);
  EXPECT_LE(q.max_offset_m, 0.15);
  EXPECT_LE(q.max_curvature, 0.02);
  EXPECT_LE(q.max_curvature_jump, 0.002);
  EXPECT_LT(q.max_curvature_jump, 0.2 * today.max_curvature_jump);
  // Halfway through the shift the curve is near the ramp's midpoint (65, 1.6).
  const PathProjection mid = ref.Project({65.0, 1.6});
  EXPECT_LT(std::abs(mid.lateral), 0.05);
  ExpectEndsKept(ref, c);
}

using teleopsim::teleop::testing::OsmLike;

TEST(SmoothInTube, ShortKinkedSegmentsLoseTheirCurvatureJumps) {
  // 60 segments (206 m) of OSM-like kinks. Today's reference (4 m moving average) has
  // piecewise-constant curvature with jumps at its window edges (measured 0.019 1/m per
  // sample); the smoothed one has continuous curvature (measured jump 0.0028, 15 % of that),
  // within the tube (measured 0.20 m) and under the bound (measured 0.060 1/m).
  const Points c = OsmLike(60, 7);
  const ReferencePath ref = SmoothInTube(c, Params(0.5, kCarBound));
  const ReferenceQuality q = MeasureReference(ref, c);
  const ReferenceQuality today = MeasureReference(ReferencePath::FromPolyline(c, 0.25, 4.0), c);
  EXPECT_LT(q.max_curvature_jump, 0.25 * today.max_curvature_jump);
  EXPECT_LE(q.max_offset_m, 0.5);
  EXPECT_LE(q.max_curvature, kCarBound);
  ExpectEndsKept(ref, c);
}

TEST(SmoothInTube, Deterministic) {
  // Same input, same output, to the bit.
  const Points c = OsmLike(40, 11);
  const ReferencePath a = SmoothInTube(c, Params(0.5, kCarBound));
  const ReferencePath b = SmoothInTube(c, Params(0.5, kCarBound));
  ASSERT_EQ(a.Samples().size(), b.Samples().size());
  for (std::size_t i = 0; i < a.Samples().size(); ++i) {
    const PathSample& p = a.Samples()[i];
    const PathSample& r = b.Samples()[i];
    ASSERT_TRUE(p.s == r.s && p.x == r.x && p.y == r.y && p.heading == r.heading &&
                p.curvature == r.curvature)
        << "sample " << i;
  }
}

TEST(SmoothInTube, DegenerateInputs) {
  // Fewer than two distinct points: empty; duplicates dropped; a line under 1 m as it is.
  EXPECT_TRUE(SmoothInTube({{3, 4}, {3, 4}}).Empty());
  const ReferencePath shortline = SmoothInTube({{0, 0}, {0.5, 0}});
  EXPECT_NEAR(shortline.Length(), 0.5, 1e-12);
  const Points dup{{0, 0}, {10, 0}, {10, 0}, {20, 0}};
  const ReferenceQuality q = MeasureReference(SmoothInTube(dup), dup);
  EXPECT_LE(q.max_offset_m, 1e-12);
  EXPECT_NEAR(q.length_m, 20.0, 1e-9);
}

// Real junction turns from the OSM-imported net shipped with SUMO,
// $SUMO_HOME/tools/game/DRT/osm.net.xml (Berlin-Adlershof), lane shapes copied from the file
// (grep 'lane id="..."'): incoming lane, junction internal lane, outgoing lane, as
// sumo::ReadRouteCentreLine concatenates them (the internal lane's shape starts and ends on
// the lanes' end points).

// Right turn Anna-Seghers-Strasse -> Radickestrasse: lane 23925124#2_1, internal lane
// :1625633828_1_0 (6.37 m, radius ~4.5 m), lane 149611526_1 (107.9 m). 97 deg in all.
const Points kRightTurnA = {
    {2284.61, 1120.47}, {2296.50, 1105.93},                                          // 23925124#2_1
    {2297.41, 1104.40}, {2297.57, 1103.01}, {2296.97, 1101.73}, {2295.61, 1100.59},  // :1625633828_1_0
    {2273.89, 1087.10}, {2205.59, 1043.94}, {2204.30, 1043.13},                      // 149611526_1
};
// Right turn 23925122_1 -> :259404815_0_0 (9.55 m, radius ~6.7 m) -> 23925123_1, 98 deg.
const Points kRightTurnB = {
    {2171.92, 1121.03}, {2130.16, 1168.91},                                          // 23925122_1
    {2128.71, 1171.16}, {2128.41, 1173.24}, {2129.28, 1175.15}, {2131.30, 1176.90},  // :259404815_0_0
    {2198.93, 1220.11},                                                              // 23925123_1
};

TEST(SmoothInTube, RealJunctionTurnTooTightForTheCarIsEasedWithinTheTube) {
  // Turn A's internal lane is a 4.5 m radius drawn as 4 chords turning 24-32 deg each, with
  // kinks of 8 deg where it joins the lanes: the plain polyline's curvature peaks at
  // 1.10 1/m, today's 4 m moving average at 0.38 1/m with jumps of 0.059 1/m per sample. In a
  // 0.5 m tube the turn cannot reach the car's bound (0.1425); it is eased to a radius of
  // 5.0 m (measured 0.199 1/m) with continuous curvature (jumps 0.020 1/m), never leaving the
  // tube.
  const ReferencePath ref = SmoothInTube(kRightTurnA, Params(0.5, kCarBound));
  const ReferenceQuality q = MeasureReference(ref, kRightTurnA);
  const ReferenceQuality today =
      MeasureReference(ReferencePath::FromPolyline(kRightTurnA, 0.25, 4.0), kRightTurnA);
  EXPECT_LE(q.max_offset_m, 0.5);
  EXPECT_LT(q.max_curvature, 0.21);
  EXPECT_LT(q.max_curvature, 0.6 * today.max_curvature);
  EXPECT_LT(q.max_curvature_jump, 0.5 * today.max_curvature_jump);
  EXPECT_NEAR(q.s_at_max_curvature, 22.0, 3.0);  // in the junction (internal lane at 18.8-25.2 m)
  ExpectEndsKept(ref, kRightTurnA);
  // A 1 m tube (a 4 m lane) leaves room for the bound (measured 0.1396 1/m, offset 0.995 m).
  const ReferencePath wide = SmoothInTube(kRightTurnA, Params(1.0, kCarBound));
  const ReferenceQuality w = MeasureReference(wide, kRightTurnA);
  EXPECT_LE(w.max_curvature, kCarBound);
  EXPECT_LE(w.max_offset_m, 1.0);
}

TEST(SmoothInTube, RealJunctionTurnWithinReachMeetsTheBound) {
  // Turn B (6.7 m radius) needs 0.7 m of tube for the bound (measured 0.1396 1/m, offset
  // 0.695 m); in 0.5 m it comes to 0.149 1/m.
  const ReferencePath ref = SmoothInTube(kRightTurnB, Params(0.7, kCarBound));
  const ReferenceQuality q = MeasureReference(ref, kRightTurnB);
  EXPECT_LE(q.max_curvature, kCarBound);
  EXPECT_LE(q.max_offset_m, 0.7);
  EXPECT_LE(q.max_curvature_jump, 0.01);  // measured 0.0077
  ExpectEndsKept(ref, kRightTurnB);
  const ReferenceQuality narrow =
      MeasureReference(SmoothInTube(kRightTurnB, Params(0.5, kCarBound)), kRightTurnB);
  EXPECT_LE(narrow.max_offset_m, 0.5);
  EXPECT_LT(narrow.max_curvature, 0.16);
}

TEST(MeasureReference, ReportsWhatThePathIs) {
  // A 20 m radius arc measured against a centre line 1 m outside it: offset 1 m everywhere,
  // curvature 0.05, no jumps.
  Points outer, inner;
  for (int i = 0; i <= 400; ++i) {
    const double a = M_PI / 2 * i / 400;
    outer.emplace_back(21 * std::cos(a), 21 * std::sin(a));
    inner.emplace_back(20 * std::cos(a), 20 * std::sin(a));
  }
  const ReferenceQuality q = MeasureReference(ReferencePath::FromPolyline(inner, 0.25), outer);
  EXPECT_NEAR(q.max_offset_m, 1.0, 2e-3);  // chords of 0.08 m: sagitta 4e-5 m; resampling 1e-3
  EXPECT_NEAR(q.max_curvature, 0.05, 2e-3);
  EXPECT_NEAR(q.length_m, M_PI / 2 * 20, 1e-2);
  EXPECT_LT(q.max_heading_jump_rad, 0.02);  // 0.25 m / 20 m = 0.0125 rad per sample
}

}  // namespace
}  // namespace teleopsim::teleop
