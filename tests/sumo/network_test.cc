#include "src/sumo/network.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/errors.h"

namespace teleopsim::sumo {
namespace {

using ::testing::HasSubstr;

const std::string kPaperNet = std::string(TELEOPSIM_SOURCE_DIR) + "/sumo_net/paper_track/paper_track.net.xml";
const std::string kUrbanNet = std::string(TELEOPSIM_SOURCE_DIR) + "/sumo_net/urban/urban.net.xml";
const std::vector<std::string> kPaperRoute = {"t_start", "t_AB", "t_C", "t_DE", "t_F"};
const std::vector<std::string> kUrbanRoute = {"left1A1", "A1B1", "B1C1", "C1C0", "C0B0",    "B0B1",
                                              "B1B2",    "B2C2", "C2D2", "D2E2", "E2right2"};

// Position on the centre line at arc length s.
Eigen::Vector2d At(const RouteCentreLine& l, double s) {
  const PlanarPose p = PoseAt(l, s);
  return {p.x, p.y};
}

// Signed radius of the circle through three points (+ = turning left, counter-clockwise).
double SignedRadius(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const double cross = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
  return (b - a).norm() * (c - b).norm() * (c - a).norm() / (2.0 * cross);
}

class PaperTrack : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    line_ = new RouteCentreLine(LoadRouteCentreLine(kPaperNet, kPaperRoute, 0, "x.yaml"));
  }
  static void TearDownTestSuite() { delete line_; }
  static RouteCentreLine* line_;
};
RouteCentreLine* PaperTrack::line_ = nullptr;

TEST_F(PaperTrack, CentreLineIsContinuousAndHasTheDocumentedLength) {
  const RouteCentreLine& l = *line_;
  // 5 edges + 4 junction internal lanes (straight through J1..J4).
  ASSERT_EQ(l.pieces.size(), 9u);
  for (std::size_t k = 0; k + 1 < l.pieces.size(); ++k) EXPECT_DOUBLE_EQ(l.pieces[k].s1, l.pieces[k + 1].s0);
  // No gap anywhere: SUMO's via lanes start exactly where the incoming lane ends, so even the
  // longest vertex-to-vertex step is a straight segment of one lane; the gap test is on the
  // piece boundaries, where a missing via lane would show as a jump > 0.5 m.
  for (std::size_t k = 0; k + 1 < l.pieces.size(); ++k) {
    const Eigen::Vector2d a = At(l, l.pieces[k].s1 - 1e-9), b = At(l, l.pieces[k + 1].s0 + 1e-9);
    EXPECT_LT((a - b).norm(), 0.5) << l.pieces[k].lane_id;
  }
  for (std::size_t i = 0; i + 1 < l.points.size(); ++i) {
    // Heading changes between consecutive segments stay small (<= 3 deg arc steps): no
    // zig-zag from a wrongly ordered or reversed piece.
    if (i == 0) continue;
    const Eigen::Vector2d u = l.points[i] - l.points[i - 1], v = l.points[i + 1] - l.points[i];
    const double turn = std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v));
    EXPECT_LT(std::abs(turn), 4.0 * M_PI / 180.0) << "at s = " << l.s[i];
  }
  // docs/networks.md: 728.92 m, measured by sumo_net/paper_track/sections.py on the committed
  // net; SUMO stores shapes with 2 decimals, so 0.05 m covers rounding (the brief's 1 % is 7 m).
  EXPECT_NEAR(l.Length(), 728.92, 0.05);
  EXPECT_NEAR(l.points.front().x(), 0.0, 0.01);
  EXPECT_NEAR(l.points.front().y(), -5.25, 0.01);
  EXPECT_NEAR(l.points.back().x(), 593.0, 0.01);
  EXPECT_NEAR(l.points.back().y(), -17.25, 0.01);
  // Edge start positions from the table in docs/networks.md.
  EXPECT_EQ(l.pieces[2].lane_id, "t_AB_0");
  EXPECT_NEAR(l.pieces[2].s0, 71.20, 0.02);
  EXPECT_EQ(l.pieces[4].lane_id, "t_C_0");
  EXPECT_NEAR(l.pieces[4].s0, 233.74, 0.02);
  EXPECT_EQ(l.pieces[8].lane_id, "t_F_0");
  EXPECT_NEAR(l.pieces[8].s0, 560.12, 0.02);
  EXPECT_TRUE(l.pieces[1].internal);
  EXPECT_EQ(l.pieces[1].lane_id.substr(0, 4), ":J1_");
}

TEST_F(PaperTrack, PoseAtFollowsTheLane) {
  // t_start lane 0 runs east at y = -5.25 from x = 0: s = 5 is (5, -5.25), yaw 0.
  const PlanarPose a = PoseAt(*line_, 5.0);
  EXPECT_NEAR(a.x, 5.0, 1e-9);
  EXPECT_NEAR(a.y, -5.25, 1e-9);
  EXPECT_NEAR(a.yaw, 0.0, 1e-9);
  // Arc A (left, R = 25, centre (85, 19.75)) at mid-arc, s = 85 + 39.27 / 2: heading 45 deg,
  // position centre + R (sin 45, -cos 45) = (102.68, 2.07), on the polygon within its 1 cm sag.
  const PlanarPose m = PoseAt(*line_, 85.0 + 0.25 * M_PI * 25.0);
  EXPECT_NEAR(m.x, 85.0 + 25.0 * std::sin(M_PI / 4), 0.02);
  EXPECT_NEAR(m.y, 19.75 - 25.0 * std::cos(M_PI / 4), 0.02);
  EXPECT_NEAR(m.yaw, M_PI / 4, 1.6 * M_PI / 180);  // segment direction: within half a 3-deg step
  // Clamped at the ends.
  EXPECT_NEAR(PoseAt(*line_, 1e6).x, 593.0, 1e-9);
  EXPECT_NEAR(PoseAt(*line_, -3.0).x, 0.0, 1e-9);
}

TEST_F(PaperTrack, SectionGeometryMatchesTheTable) {
  const RouteCentreLine& l = *line_;
  // Arcs of docs/networks.md: (start, end, signed lane-0 radius). Three points inside the arc,
  // 2 m from its ends. The shape is a polygon with 3-degree steps, whose vertices lie on the
  // circle and whose chords sag by at most R (1 - cos 1.5 deg) = 1 cm at R = 30 m: 0.1 m on
  // the radius.
  struct Arc {
    const char* id;
    double s0, s1, radius;
  };
  const Arc arcs[] = {{"A", 85.00, 124.27, 25.0},
                      {"B", 164.27, 192.54, -18.0},
                      {"D", 392.54, 439.66, -30.0},
                      {"E", 479.66, 518.92, 25.0}};
  for (const Arc& a : arcs) {
    const double r = SignedRadius(At(l, a.s0 + 2), At(l, 0.5 * (a.s0 + a.s1)), At(l, a.s1 - 2));
    EXPECT_NEAR(r, a.radius, 0.1) << a.id;
    // 90-degree turn: the arc length is pi/2 R.
    EXPECT_NEAR(a.s1 - a.s0, M_PI / 2 * std::abs(a.radius), 0.02) << a.id;
  }
  // C and F are straight: the mid point of the feature lies on the chord (within 1 cm).
  for (auto [s0, s1] : {std::pair{242.54, 327.54}, std::pair{568.92, 686.92}}) {
    const Eigen::Vector2d a = At(l, s0), b = At(l, s1), m = At(l, 0.5 * (s0 + s1));
    const Eigen::Vector2d u = (b - a).normalized();
    EXPECT_LT(std::abs(u.x() * (m - a).y() - u.y() * (m - a).x()), 0.01);
    EXPECT_NEAR((b - a).norm(), s1 - s0, 0.01);  // and the arc length is the chord
  }
}

TEST(NetworkTest, UrbanRouteWithFourRightTurns) {
  const RouteCentreLine l = LoadRouteCentreLine(kUrbanNet, kUrbanRoute, 0, "urban.yaml");
  // docs/networks.md: 1140.53 m; 11 edges + 10 junction internal lanes.
  EXPECT_NEAR(l.Length(), 1140.53, 0.05);
  EXPECT_EQ(l.pieces.size(), 21u);
  // Net heading change: four right turns (-4 x 90 deg) from east back to east, i.e. the sum
  // of segment turns is -2 pi.
  double total_turn = 0;
  for (std::size_t i = 1; i + 1 < l.points.size(); ++i) {
    const Eigen::Vector2d u = l.points[i] - l.points[i - 1], v = l.points[i + 1] - l.points[i];
    total_turn += std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v));
  }
  EXPECT_NEAR(total_turn, -2 * M_PI, 1e-6);
}

TEST(NetworkTest, GeometryListsLanesAndJunctions) {
  const NetworkGeometry g = LoadNetworkGeometry(kPaperNet);
  int internal = 0, normal = 0;
  for (const LaneInfo& lane : g.lanes) {
    (lane.internal ? internal : normal)++;
    EXPECT_GE(lane.shape.size(), 2u) << lane.id;
  }
  // 5 track edges x 2 directions x 2 lanes + 4 junctions x 4 side edges x 1 lane = 36.
  EXPECT_EQ(normal, 36);
  EXPECT_GT(internal, 0);
  const auto it =
      std::find_if(g.lanes.begin(), g.lanes.end(), [](const LaneInfo& l) { return l.id == "t_C_1"; });
  ASSERT_NE(it, g.lanes.end());
  EXPECT_DOUBLE_EQ(it->width_m, 3.5);
  EXPECT_EQ(it->edge_id, "t_C");
  EXPECT_EQ(it->index, 1);
  // J1..J4 (with outlines) plus the 2 track ends and 8 side-road ends.
  EXPECT_EQ(g.junctions.size(), 14u);
  for (const auto& j : g.junctions) {
    if (j.id == "J2") {
      EXPECT_GE(j.polygon.size(), 4u);
    }
  }
}

template <typename F>
InputError Catch(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError thrown";
  return InputError("", "", "");
}

TEST(NetworkTest, BadRoutesNameTheField) {
  InputError e = Catch([] { LoadRouteCentreLine(kPaperNet, {"t_start", "nope", "t_C"}, 0, "s.yaml"); });
  EXPECT_EQ(e.file(), "s.yaml");
  EXPECT_EQ(e.field(), "route.edges[1]");
  EXPECT_THAT(e.what(), HasSubstr("'nope' is not in the network"));

  e = Catch([] { LoadRouteCentreLine(kPaperNet, {"t_start", "t_C"}, 0, "s.yaml"); });
  EXPECT_EQ(e.field(), "route.edges[1]");
  EXPECT_THAT(e.what(), HasSubstr("no connection from 't_start' to 't_C'"));

  e = Catch([] { LoadRouteCentreLine(kPaperNet, kPaperRoute, 2, "s.yaml"); });
  EXPECT_EQ(e.field(), "route.lane");
  EXPECT_THAT(e.what(), HasSubstr("lane index 2 does not exist on edge 't_start' (2 lanes)"));

  e = Catch([] { LoadRouteCentreLine(kPaperNet, {}, 0, "s.yaml"); });
  EXPECT_EQ(e.field(), "route.edges");

  // Urban: a left turn B1C1 -> C1C2 leaves from lane 1 only.
  e = Catch([] { LoadRouteCentreLine(kUrbanNet, {"A1B1", "B1C1", "C1C2"}, 0, "u.yaml"); });
  EXPECT_EQ(e.field(), "route.edges[2]");
  EXPECT_THAT(e.what(), HasSubstr("connected only from lane(s) 1"));
}

TEST(NetworkTest, BadNetFilesNameTheFile) {
  const std::string missing = std::string(TELEOPSIM_SOURCE_DIR) + "/sumo_net/does_not_exist.net.xml";
  InputError e = Catch([&] { LoadNetworkGeometry(missing); });
  EXPECT_EQ(e.file(), missing);
  EXPECT_THAT(e.what(), HasSubstr("does not exist"));

  const std::string routes = std::string(TELEOPSIM_SOURCE_DIR) + "/sumo_net/paper_track/paper_track.rou.xml";
  e = Catch([&] { LoadNetworkGeometry(routes); });
  EXPECT_EQ(e.file(), routes);
  EXPECT_THAT(e.what(), HasSubstr("not a SUMO network (root element <routes>"));
}

}  // namespace
}  // namespace teleopsim::sumo
