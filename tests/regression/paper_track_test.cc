// Closed-loop regression on the paper track (scenarios/paper_track.yaml, seed 1, the paper's
// delays: uplink 60 ms constant, downlink GEV(0.29, 200 ms, 9 ms)). The paper's findings
// (Prakash et al., Section IV, Fig. 10) and the acceptance items of issues 3, 4 and 5 as
// tests, against the measured bounds in tests/regression/bounds.yaml (margin: measured x 1.25
// + 0.01 m, stated there). Where this simulation disagrees with the paper the test asserts
// what is measured and says so (docs/regression.md, "Findings against the paper").
//
// Each run is computed once per build and shared by the TESTs through the run cache
// (tests/regression/regression_support.h).
#include <gtest/gtest.h>

#include "tests/regression/regression_support.h"

namespace teleopsim::regression {
namespace {

const Bounds& B() {
  static const Bounds b = LoadBounds();
  return b;
}

const std::vector<std::string> kSections = {"A", "B", "C", "D", "E", "F"};

// Every section and the overall figure under the bound of bounds.yaml, every section
// completed. A section without a bound fails: a new section must be baselined.
void ExpectUnderBounds(const std::string& key) {
  const RunBounds& rb = B().Run(key);
  const RunDigest& d = GetRun(B(), key);
  ASSERT_TRUE(rb.check_rms) << key;
  for (const SectionDigest& s : d.sections) {
    EXPECT_TRUE(s.complete) << key << " section " << s.id << " not completed";
    const auto it = rb.max_rms_m.find(s.id);
    ASSERT_NE(it, rb.max_rms_m.end())
        << key << ": bounds.yaml has no bound for section " << s.id << " (run tools/rebaseline)";
    EXPECT_LE(s.rms_m, it->second) << key << " section " << s.id << ": RMS " << s.rms_m
                                   << " m above the bound " << it->second << " m (baseline "
                                   << rb.measured_rms_m.at(s.id) << " m)";
  }
  EXPECT_LE(d.overall_rms_m, rb.max_rms_m.at("overall")) << key << " overall";
}

// An srpt run that finished cleanly: no collision, under its bounds, an NMPC solve every
// 20 ms (at least 98 % of sim_s / 0.02 s: none before the first pose arrives, ~0.3 s),
// at most max_failures failed solves and no safe stop.
void ExpectSrptFinishedCleanly(const std::string& key, int max_failures = 0) {
  const RunDigest& d = GetRun(B(), key);
  EXPECT_EQ(d.outcome, "finished") << key;
  EXPECT_EQ(d.collisions, 0) << key;
  EXPECT_GE(d.nmpc_solves, 0.98 * d.sim_s / 0.02) << key;
  EXPECT_LE(d.nmpc_failures, max_failures) << key;
  EXPECT_EQ(d.nmpc_safe_stops, 0) << key;
  ExpectUnderBounds(key);
}

// Issue 16: srpt with the real-time-iteration solver (srpt.solver: rti, one Gauss-Newton SQP
// step per 20 ms update, docs/nmpc.md "Real-time iteration solver") drives the paper track
// like Ipopt: finished cleanly (no failed update) and, per section, the RMS lateral deviation
// within 1 mm of Ipopt's run. Measured (seed 1, acados' cost convention): equal to the
// digest's 0.1 mm resolution in A, B, D, F and overall, -0.1 mm in C and E (0.0501 against
// 0.0502, 0.0502 against 0.0503 m; with the printed sum +0.1 mm in F); 1 mm leaves room for
// rounding and is half of the 2 mm target.
TEST(PaperTrackSrpt, RealTimeIterationTracksLikeIpoptPerSection) {
  ExpectSrptFinishedCleanly("paper_srpt_rti");
  const RunDigest& ipopt = GetRun(B(), "paper_srpt");
  const RunDigest& rti = GetRun(B(), "paper_srpt_rti");
  ASSERT_EQ(rti.sections.size(), ipopt.sections.size());
  for (std::size_t i = 0; i < rti.sections.size(); ++i)
    EXPECT_NEAR(rti.sections[i].rms_m, ipopt.sections[i].rms_m, 0.001) << "section " << rti.sections[i].id;
  EXPECT_NEAR(rti.overall_rms_m, ipopt.overall_rms_m, 0.001);
}

TEST(PaperTrackNoDelay, CompletesEverySectionWithoutCollisionUnderBounds) {
  const RunDigest& d = GetRun(B(), "paper_nodelay");
  EXPECT_EQ(d.outcome, "finished");
  EXPECT_TRUE(d.completed);
  EXPECT_EQ(d.collisions, 0);  // the parked car in C and the oncoming/crossing traffic
  ASSERT_EQ(d.sections.size(), kSections.size());
  ExpectUnderBounds("paper_nodelay");
}

TEST(PaperTrackDelayed, CompletesAtTwelveKmhUnderBounds) {
  const RunDigest& d = GetRun(B(), "paper_delayed");
  EXPECT_DOUBLE_EQ(d.speed_kmh, 12.0);  // the paper drives the uncompensated mode at 12 km/h
  EXPECT_EQ(d.outcome, "finished");
  EXPECT_EQ(d.collisions, 0);
  ExpectUnderBounds("paper_delayed");
}

// Issue 4: the time-delay induced instability at 20 km/h. Stated metric: the run ends with
// outcome left_road (|lateral deviation| >= end.left_road_m = 4 m) before the finish, and its
// maximum deviation is more than 5x the largest of smith at the same speed and of delayed at
// 12 km/h (measured: 4.02 m against 0.65 m and 0.20 m). Measured, seed 1: A and B are
// driven with a growing error (B RMS 0.16 m against 0.10 m at 12 km/h and 0.06 m for smith);
// the double lane change in C then excites an oscillation that diverges and leaves the road
// at s = 270.6 m.
TEST(PaperTrackDelayed, IsUnstableAtTwentyKmh) {
  const RunDigest& d20 = GetRun(B(), "paper_delayed_20");
  const RunDigest& d12 = GetRun(B(), "paper_delayed");
  const RunDigest& smith = GetRun(B(), "paper_smith");
  EXPECT_DOUBLE_EQ(d20.speed_kmh, 20.0);
  EXPECT_EQ(d20.outcome, "left_road");
  EXPECT_FALSE(d20.completed);
  EXPECT_FALSE(d20.Section("F").complete);
  EXPECT_GE(d20.overall_max_abs_m, 4.0 - 1e-6);  // the scenario's left_road_m
  EXPECT_GT(d20.overall_max_abs_m, 5.0 * std::max(smith.overall_max_abs_m, d12.overall_max_abs_m));
  // The oscillation already grows before C: B tracked worse than at 12 km/h.
  EXPECT_GT(d20.Section("B").rms_m, 1.3 * d12.Section("B").rms_m);
}

TEST(PaperTrackSmith, CompletesEverySectionUnderBounds) {
  const RunDigest& d = GetRun(B(), "paper_smith");
  EXPECT_DOUBLE_EQ(d.speed_kmh, 20.0);
  EXPECT_EQ(d.outcome, "finished");
  EXPECT_EQ(d.collisions, 0);
  ExpectUnderBounds("paper_smith");
}

// Issue 4: smith clearly below delayed at the same speed (20 km/h). delayed leaves the road
// in C, so the comparison is made where both drove: every section delayed completed, and
// overall (delayed's over the part it drove, which favours delayed). "Clearly": overall at
// most half (measured 0.117 m against 0.375 m), and below in every shared section.
TEST(PaperTrackSmith, ClearlyBelowDelayedAtTheSameSpeed) {
  const RunDigest& smith = GetRun(B(), "paper_smith");
  const RunDigest& d20 = GetRun(B(), "paper_delayed_20");
  ASSERT_TRUE(smith.completed);
  EXPECT_FALSE(d20.completed);
  EXPECT_LT(smith.overall_rms_m, 0.5 * d20.overall_rms_m);
  int shared = 0;
  for (const SectionDigest& s : d20.sections) {
    if (!s.complete) continue;
    ++shared;
    EXPECT_LT(smith.Section(s.id).rms_m, s.rms_m) << "section " << s.id;
  }
  EXPECT_GE(shared, 2);  // A and B at least
}

TEST(PaperTrackSrpt, CompletesEverySectionUnderBoundsWithoutSolverFailures) {
  ExpectSrptFinishedCleanly("paper_srpt");
}

// Paper Fig. 10: SRPT below Smith in C (double lane change), D (low adhesion) and E (cross
// wind). "Beats": at most 90 % of smith's RMS, so a tie within rounding does not pass.
// Measured seed 1 (acados' cost convention, the default): C 0.050 vs 0.277, D 0.016 vs 0.044,
// E 0.050 vs 0.174.
TEST(PaperTrackSrpt, BeatsSmithInDoubleLaneChangeLowAdhesionAndCrossWind) {
  const RunDigest& srpt = GetRun(B(), "paper_srpt");
  const RunDigest& smith = GetRun(B(), "paper_smith");
  for (const std::string id : {"C", "D", "E"})
    EXPECT_LT(srpt.Section(id).rms_m, 0.9 * smith.Section(id).rms_m) << "section " << id;
}

// Paper: A and B (plain cornering) close between SRPT and Smith. With the cost as printed
// (paper_srpt_sum) they are: within 0.02 m (measured A 0.040 vs 0.052, B 0.056 vs 0.064),
// against the 0.2 m gap in C. With acados' convention (the default, the paper's solver) srpt
// is below smith there too (measured A 0.020 vs 0.052, B 0.030 vs 0.064): asserted as at most
// smith's RMS in A and B.
TEST(PaperTrackSrpt, CloseToSmithInPlainCornering) {
  const RunDigest& sum = GetRun(B(), "paper_srpt_sum");
  const RunDigest& srpt = GetRun(B(), "paper_srpt");
  const RunDigest& smith = GetRun(B(), "paper_smith");
  for (const std::string id : {"A", "B"}) {
    EXPECT_NEAR(sum.Section(id).rms_m, smith.Section(id).rms_m, 0.02) << "section " << id;
    EXPECT_LE(srpt.Section(id).rms_m, smith.Section(id).rms_m) << "section " << id;
  }
}

// FINDING AGAINST THE PAPER (docs/regression.md): the paper reports SRPT below Smith in the
// slalom F too. Here it is not: measured seed 1, srpt F 0.056 m against smith 0.049 m (and
// nodelay 0.041 m; 0.092 m with the cost as printed). This test does not assert the paper's claim, which is
// false here; it holds srpt's F under its bound and records both numbers (ctest --output-on-failure or the
// XML report show them) so that the comparison is visible on every run.
TEST(PaperTrackSrpt, SlalomAgainstSmithRecorded) {
  const RunDigest& srpt = GetRun(B(), "paper_srpt");
  const RunDigest& smith = GetRun(B(), "paper_smith");
  const double srpt_f = srpt.Section("F").rms_m, smith_f = smith.Section("F").rms_m;
  RecordProperty("srpt_F_rms_mm", static_cast<int>(std::lround(srpt_f * 1000)));
  RecordProperty("smith_F_rms_mm", static_cast<int>(std::lround(smith_f * 1000)));
  std::printf("slalom F: srpt %.4f m, smith %.4f m (paper: srpt below smith)\n", srpt_f, smith_f);
  EXPECT_LE(srpt_f, B().Run("paper_srpt").max_rms_m.at("F"));
}

// Issue 5: SRPT "slows down in C and F where the steer-rate limit binds". FINDING: measured
// seed 1 at 20 km/h, it does not: the minimum speed in C and F is >= 99.7 % of V_ref; the
// NMPC meets the pose by steering within the 10 deg/s limit and keeps V_ref (the only dip,
// 1 %, is in the cross wind E). The test holds the minimum speed ratio per section to its
// baseline in bounds.yaml (min_speed_ratio) within 0.02, so a change in this behaviour
// (e.g. an NMPC that starts trading speed for tracking) is seen and re-baselined on purpose.
TEST(PaperTrackSrpt, SpeedInDoubleLaneChangeAndSlalomMatchesBaseline) {
  const RunDigest& srpt = GetRun(B(), "paper_srpt");
  const RunBounds& rb = B().Run("paper_srpt");
  const double v_ref = KmhToMps(srpt.speed_kmh);
  for (const std::string id : {"C", "F"}) {
    const double ratio = srpt.Section(id).min_speed_mps / v_ref;
    std::printf("srpt section %s: min speed %.3f m/s = %.4f V_ref\n", id.c_str(),
                srpt.Section(id).min_speed_mps, ratio);
    EXPECT_NEAR(ratio, rb.min_speed_ratio.at(id), 0.02) << "section " << id;
  }
}

// srpt with acados' cost convention (`srpt.cost_scaling: acados`, docs/nmpc.md: the stage
// costs times h, as the paper's solver minimises eq. cost0 by default). It completes under
// its bounds with no solver failure, and the terminal pose weighing 50x more shows: it is
// below the printed sum (paper_srpt_sum) in every section A-F and overall (measured overall
// 0.035 against 0.060 m), below smith in A-E (C 0.050 vs 0.277, D 0.016 vs 0.044, E 0.050 vs 0.174).
// FINDING: still not below smith in F (0.056 vs 0.049 m), recorded, not asserted either way
// beyond its bound; and still no slow-down in C and F (min speed ratio held to baseline).
TEST(PaperTrackSrptAcadosCost, CompletesUnderBoundsAndTracksBetterThanTheSum) {
  const RunDigest& ac = GetRun(B(), "paper_srpt");
  const RunDigest& sum = GetRun(B(), "paper_srpt_sum");
  const RunDigest& smith = GetRun(B(), "paper_smith");
  ExpectSrptFinishedCleanly("paper_srpt_sum");
  for (const std::string& id : kSections) EXPECT_LT(ac.Section(id).rms_m, sum.Section(id).rms_m) << id;
  EXPECT_LT(ac.overall_rms_m, 0.8 * sum.overall_rms_m);
  for (const std::string id : {"A", "B", "C", "D", "E"})
    EXPECT_LT(ac.Section(id).rms_m, 0.9 * smith.Section(id).rms_m) << "section " << id;
  std::printf("slalom F: srpt (acados cost) %.4f m, smith %.4f m\n", ac.Section("F").rms_m,
              smith.Section("F").rms_m);
  const RunBounds& rb = B().Run("paper_srpt");
  for (const std::string id : {"C", "F"})
    EXPECT_NEAR(ac.Section(id).min_speed_mps / KmhToMps(ac.speed_kmh), rb.min_speed_ratio.at(id), 0.02) << id;
}

// Issue 5 / paper Section III: "wherever the steer-rate requirement exceeds actuator
// limitation, NMPC moderates the vehicle speed ... clearly observed in C and F". At 20 km/h
// neither cost convention slows down here (above). At 30 km/h the double lane change needs
// ~19 deg/s and the slalom ~16 deg/s of steer rate (L y''' V grows with V), and srpt with
// acados' cost convention does what the paper describes: the steer rate saturates at
// 10 deg/s in C and F and the NMPC slows to 0.890 V_ref in C and 0.697 V_ref in F, while in
// A and D (rate limit not binding) it keeps >= 0.998 V_ref. It completes every section
// (overall 0.066 m) where smith at 30 km/h leaves the road in C. (The printed-sum cost at
// 30 km/h: no slow-down, min 0.995 V_ref, overall 0.131 m; docs/nmpc.md.) Thresholds: "slows"
// is below 0.95 V_ref, well outside the cruise ripple (< 1 % in A-E at 20 km/h); "keeps" is
// above 0.99 V_ref.
TEST(PaperTrackSrptAcadosCost, SlowsDownWhereTheSteerRateLimitBindsAtThirtyKmh) {
  const RunDigest& ac = GetRun(B(), "paper_srpt_acados_30");
  const RunDigest& smith = GetRun(B(), "paper_smith_30");
  // Measured 4 failed solves of 4351, each covered by the shifted-plan fallback; never the
  // 10 in a row that would make a safe stop.
  std::printf("srpt (acados cost) 30 km/h: %d solves, %d failures\n", ac.nmpc_solves, ac.nmpc_failures);
  ExpectSrptFinishedCleanly("paper_srpt_acados_30", /*max_failures=*/10);
  const double v_ref = KmhToMps(ac.speed_kmh);
  for (const std::string id : {"C", "F"}) {
    const double ratio = ac.Section(id).min_speed_mps / v_ref;
    std::printf("srpt (acados cost) 30 km/h section %s: min speed %.4f V_ref\n", id.c_str(), ratio);
    EXPECT_LT(ratio, 0.95) << "section " << id;
  }
  for (const std::string id : {"A", "D"})
    EXPECT_GT(ac.Section(id).min_speed_mps / v_ref, 0.99) << "section " << id;
  EXPECT_EQ(smith.outcome, "left_road");
}

// Why srpt loses the slalom at the paper's 1 s horizon (docs/nmpc.md): the target pose is
// ~5.6 m ahead, a fifth of the 30 m wavelength, and only the end point is asked to lie on the
// spline, so the car cuts the slalom like a preview controller. With a 0.5 s horizon
// (N = 25, target ~2.8 m ahead) and acados' cost convention, srpt is below 0.9 x smith in
// every section including F (measured F 0.018 against 0.049 m; overall 0.016 against 0.117)
// and its F error is less than half the 1 s horizon's (0.056 m). The paper's claim for F holds
// here only at this shorter horizon; the shipped scenarios keep the paper's 1 s.
TEST(PaperTrackSrptShortHorizon, BeatsSmithInEverySectionIncludingTheSlalom) {
  const RunDigest& h05 = GetRun(B(), "paper_srpt_acados_h05");
  const RunDigest& h10 = GetRun(B(), "paper_srpt");
  const RunDigest& smith = GetRun(B(), "paper_smith");
  ExpectSrptFinishedCleanly("paper_srpt_acados_h05");
  for (const std::string& id : kSections)
    EXPECT_LT(h05.Section(id).rms_m, 0.9 * smith.Section(id).rms_m) << "section " << id;
  EXPECT_LT(h05.Section("F").rms_m, 0.5 * h10.Section("F").rms_m);
}

// Paper: nodelay below both. Against smith it holds in every section and overall (measured
// overall 0.092 vs 0.117).
TEST(PaperTrackNoDelay, BelowSmithInEverySectionAndOverall) {
  const RunDigest& nd = GetRun(B(), "paper_nodelay");
  const RunDigest& smith = GetRun(B(), "paper_smith");
  for (const std::string& id : kSections) EXPECT_LT(nd.Section(id).rms_m, smith.Section(id).rms_m) << id;
  EXPECT_LT(nd.overall_rms_m, smith.overall_rms_m);
}

// FINDING AGAINST THE PAPER: nodelay is NOT below srpt overall. The undelayed Stanley
// operator (k = 0.7, 30 Hz, steer-rate limited) overshoots the double lane change (C: 0.213 m
// against srpt 0.050 m) and the crosswind corner (E: 0.136 vs 0.050), while srpt plans over a
// 1 s horizon. Measured overall: srpt 0.035 m (0.060 with the printed sum), nodelay 0.092 m.
// nodelay is below srpt only in F (0.041 vs 0.056 m). The test asserts what is measured: srpt overall below
// nodelay, and nodelay below srpt in F.
TEST(PaperTrackNoDelay, AgainstSrptRecorded) {
  const RunDigest& nd = GetRun(B(), "paper_nodelay");
  const RunDigest& srpt = GetRun(B(), "paper_srpt");
  std::printf("overall: nodelay %.4f m, srpt %.4f m (paper: nodelay below both)\n", nd.overall_rms_m,
              srpt.overall_rms_m);
  EXPECT_LT(srpt.overall_rms_m, nd.overall_rms_m);
  EXPECT_LT(nd.Section("F").rms_m, srpt.Section("F").rms_m);
}

}  // namespace
}  // namespace teleopsim::regression
