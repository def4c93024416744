#include "src/sumo/signal_preemption.h"

#include <gtest/gtest.h>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "src/sumo/session.h"

namespace teleopsim::sumo {
namespace {

using Phase = SignalPreemption::Phase;

// The urban test route crosses ten junctions, all signalised (as all 25 of the grid are):
// A1, B1, C1, C0, B0, B1 again, B2, C2, D2, E2.
constexpr std::size_t kUrbanApproaches = 10;

// Traffic lights without SUMO: links and states as given, every call logged.
class FakeLights : public TrafficLightApi {
 public:
  std::vector<std::string> ids;
  std::map<std::string, std::vector<std::vector<libsumo::TraCILink>>> links;
  std::map<std::string, std::string> state;
  std::vector<std::string> log;  // "set J rGyy", "program J 0"; reads are not logged
  bool fail_set_program = false;

  std::vector<std::string> TlsIDs() override { return ids; }
  std::vector<std::vector<libsumo::TraCILink>> TlsLinks(const std::string& tls) override {
    return links.at(tls);
  }
  std::string TlsProgram(const std::string&) override { return "0"; }
  std::string TlsState(const std::string& tls) override { return state.at(tls); }
  void TlsSetState(const std::string& tls, const std::string& s) override {
    log.push_back("set " + tls + " " + s);
    state[tls] = s;
  }
  void TlsSetProgram(const std::string& tls, const std::string& program) override {
    if (fail_set_program) throw std::runtime_error("connection lost");
    log.push_back("program " + tls + " " + program);
  }
};

libsumo::TraCILink Link(const std::string& from, const std::string& to) { return {from, "", to}; }

// Route a -> b -> c. J joins a and b, L joins b and c, K is on b but leads off the route:
//
//   a [0, 100]  :J [100, 110]  b [110, 250]  :L [250, 262]  c [262, 400]     (s on the centre line)
//
// J's links: 0 a -> b, 1 a -> x (both from the ego's edge), 2 y -> b, 3 z -> a.
FakeLights ThreeSignals() {
  FakeLights f;
  f.ids = {"L", "K", "J"};  // not in route order: the block sorts by stop line
  f.links["J"] = {{Link("a_0", "b_0")}, {Link("a_1", "x_0")}, {Link("y_0", "b_0")}, {Link("z_0", "a_0")}};
  f.links["K"] = {{Link("b_0", "q_0")}, {Link("q_0", "b_0")}};
  f.links["L"] = {{Link("w_0", "c_0")}, {Link("b_0", "c_0")}};
  f.state = {{"J", "rGgy"}, {"K", "GG"}, {"L", "Gr"}};
  return f;
}

RouteCentreLine ThreeSignalLine() {
  RouteCentreLine l;
  l.edges = {"a", "b", "c"};
  l.pieces = {{"a_0", 0, false, 0, 100},
              {":J_0_0", 0, true, 100, 110},
              {"b_0", 1, false, 110, 250},
              {":L_0_0", 1, true, 250, 262},
              {"c_0", 2, false, 262, 400}};
  return l;
}

SignalPreemption::Config TestConfig() {
  SignalPreemption::Config c;  // 60 m, yellow 3 s, all red 1 s
  c.ego_length_m = 4.0;
  return c;
}

TEST(SignalPreemptionTest, FindsTheJunctionsOnTheRouteInRouteOrder) {
  FakeLights f = ThreeSignals();
  const SignalPreemption p(TestConfig(), f, {"a", "b", "c"}, ThreeSignalLine());
  ASSERT_EQ(p.Approaches().size(), 2u);  // K leads off the route
  const auto& j = p.Approaches()[0];
  EXPECT_EQ(j.tls, "J");
  EXPECT_EQ(j.route_index, 0);
  EXPECT_DOUBLE_EQ(j.stop_s, 100.0);
  EXPECT_DOUBLE_EQ(j.clear_s, 114.0);  // end of :J (110) + ego length 4
  EXPECT_EQ(j.ego_link, (std::vector<bool>{true, true, false, false}));
  const auto& l = p.Approaches()[1];
  EXPECT_EQ(l.tls, "L");
  EXPECT_EQ(l.route_index, 1);
  EXPECT_DOUBLE_EQ(l.stop_s, 250.0);
  EXPECT_DOUBLE_EQ(l.clear_s, 266.0);
  EXPECT_EQ(l.ego_link, (std::vector<bool>{false, true}));
  EXPECT_TRUE(f.log.empty());
}

TEST(SignalPreemptionTest, YellowThenAllRedThenGreenThenTheProgramAgain) {
  FakeLights f = ThreeSignals();
  SignalPreemption p(TestConfig(), f, {"a", "b", "c"}, ThreeSignalLine());
  p.Update(0.0, 39.9);  // J's stop line 60.1 m ahead: not yet
  EXPECT_TRUE(f.log.empty());
  // Entry state of J "rGgy": the ego's links keep only their green (r G), the others go
  // yellow where they were green or yellow (g -> y, y -> y).
  p.Update(1.0, 40.0);
  p.Update(3.98, 50.0);  // 2.98 s of yellow
  p.Update(4.0, 60.0);   // 3 s: all red but the ego's green links
  p.Update(4.98, 70.0);
  p.Update(5.0, 80.0);   // 3 s + 1 s: the ego's approach green
  p.Update(6.0, 113.9);  // the ego's rear is still in the junction
  EXPECT_EQ(p.Approaches()[0].phase, Phase::kGreen);
  p.Update(6.02, 114.0);  // left: program back
  EXPECT_EQ(f.log, (std::vector<std::string>{"set J rGyy", "set J rGrr", "set J GGrr", "program J 0"}));
  EXPECT_EQ(p.Approaches()[0].phase, Phase::kDone);
  EXPECT_DOUBLE_EQ(p.Approaches()[0].t0, 1.0);
  EXPECT_EQ(p.Approaches()[0].entry_state, "rGgy");
  EXPECT_EQ(p.Approaches()[1].phase, Phase::kIdle);  // L's stop line is 250 - 60 = 190
  EXPECT_EQ(p.Preemptions(), 1);
  f.log.clear();
  p.Update(7.0, 190.0);  // L "Gr": the other approach's green goes yellow, the ego's red stays
  EXPECT_EQ(f.log, (std::vector<std::string>{"set L yr"}));
  EXPECT_EQ(p.Preemptions(), 2);
}

TEST(SignalPreemptionTest, PassingAJunctionBeforeItsTurnRestoresNothing) {
  // The ego starts past J's clearance: J is done without a call, L is pre-empted at once.
  FakeLights f = ThreeSignals();
  SignalPreemption p(TestConfig(), f, {"a", "b", "c"}, ThreeSignalLine());
  p.Update(0.0, 200.0);
  EXPECT_EQ(p.Approaches()[0].phase, Phase::kDone);
  EXPECT_EQ(f.log, (std::vector<std::string>{"set L yr"}));
  EXPECT_EQ(p.Preemptions(), 1);
}

TEST(SignalPreemptionTest, DisabledFindsNothingAndNeverCallsSumo) {
  FakeLights f = ThreeSignals();
  f.ids.push_back("missing");  // TlsLinks would throw on it: proves TlsIDs is not read
  SignalPreemption::Config c = TestConfig();
  c.enabled = false;
  SignalPreemption p(c, f, {"a", "b", "c"}, ThreeSignalLine());
  EXPECT_TRUE(p.Approaches().empty());
  for (double s : {0.0, 50.0, 100.0, 200.0}) p.Update(s, s);
  p.Release(true);
  EXPECT_TRUE(f.log.empty());
  EXPECT_EQ(p.Preemptions(), 0);
}

TEST(SignalPreemptionTest, ReleaseRestoresOnlyThePreemptedJunctions) {
  FakeLights f = ThreeSignals();
  SignalPreemption p(TestConfig(), f, {"a", "b", "c"}, ThreeSignalLine());
  p.Update(0.0, 50.0);  // J yellow, L idle
  f.log.clear();
  p.Release(true);
  EXPECT_EQ(f.log, (std::vector<std::string>{"program J 0"}));
  for (const auto& a : p.Approaches()) EXPECT_EQ(a.phase, Phase::kDone) << a.tls;
  p.Update(1.0, 200.0);  // done for good: L is not pre-empted any more
  EXPECT_EQ(f.log.size(), 1u);
  EXPECT_EQ(p.Preemptions(), 1);
}

TEST(SignalPreemptionTest, ReleaseWithAFailingSimulationSkipsTheRestore) {
  FakeLights f = ThreeSignals();
  SignalPreemption p(TestConfig(), f, {"a", "b", "c"}, ThreeSignalLine());
  p.Update(0.0, 200.0);  // L yellow
  f.fail_set_program = true;
  EXPECT_NO_THROW(p.Release(true));
  EXPECT_EQ(p.Approaches()[1].phase, Phase::kDone);
  f.fail_set_program = false;
  f.log.clear();
  SignalPreemption q(TestConfig(), f, {"a", "b", "c"}, ThreeSignalLine());
  q.Update(0.0, 200.0);
  q.Release(false);  // the bridge after a failed SUMO step: no call at all
  EXPECT_EQ(f.log, (std::vector<std::string>{"set L yr"}));
}

// On the shipped urban grid (sumo_net/urban/), against SUMO's own traffic lights: the
// bridge test's route (tests/sumo/bridge_test.cc), SUMO not stepped (the block reads and
// sets signal states; time is an input).
TEST(SignalPreemptionTest, UrbanRouteTurnsA1GreenForTheEgo) {
  const std::string dir = std::string(TELEOPSIM_SOURCE_DIR) + "/sumo_net/urban/";
  const std::vector<std::string> edges = {"left1A1", "A1B1", "B1C1", "C1C0", "C0B0",    "B0B1",
                                          "B1B2",    "B2C2", "C2D2", "D2E2", "E2right2"};
  SumoSession session(dir + "urban.net.xml", {}, {"--no-warnings", "true"});
  Backend& api = session.Api();
  const RouteCentreLine line = ReadRouteCentreLine(api, edges, 0, "urban.yaml");
  SignalPreemption::Config off;
  off.enabled = false;
  EXPECT_TRUE(SignalPreemption(off, api, edges, line).Approaches().empty());

  SignalPreemption p(SignalPreemption::Config{}, api, edges, line);
  ASSERT_EQ(p.Approaches().size(), kUrbanApproaches);
  const auto& a1 = p.Approaches()[0];
  EXPECT_EQ(a1.tls, "A1");
  EXPECT_EQ(a1.route_index, 0);
  EXPECT_NEAR(a1.stop_s, 41.6, 0.05);  // the end of left1A1_0 (bridge test: 126 m before B1's)
  EXPECT_EQ(p.Approaches()[1].tls, "B1");
  EXPECT_NEAR(p.Approaches()[1].stop_s, 161.6, 0.05);
  std::vector<std::string> order;
  for (const auto& a : p.Approaches()) order.push_back(a.tls + "@" + std::to_string(a.route_index));
  EXPECT_EQ(order, (std::vector<std::string>{"A1@0", "B1@1", "C1@2", "C0@3", "B0@4", "B1@5", "B2@6", "C2@7",
                                             "D2@8", "E2@9"}));
  const auto links = api.TlsLinks("A1");
  int ego_links = 0;
  for (std::size_t k = 0; k < links.size(); ++k) {
    const bool ego = !links[k].empty() && links[k][0].fromLane.rfind("left1A1_", 0) == 0;
    EXPECT_EQ(a1.ego_link[k], ego) << "link " << k;
    ego_links += ego;
  }
  EXPECT_GE(ego_links, 3);  // right, straight x 2 lanes, left

  // Front bumper at s = 0: 41.6 m before the stop line, within 60 m: A1 only.
  const std::string program = api.TlsProgram("A1");
  p.Update(0.0, 0.0);
  EXPECT_EQ(p.Preemptions(), 1);
  const std::string yellow = api.TlsState("A1");
  ASSERT_EQ(yellow.size(), links.size());
  for (std::size_t k = 0; k < links.size(); ++k) {
    const char e = a1.entry_state[k];
    if (a1.ego_link[k]) {
      EXPECT_EQ(yellow[k], e == 'G' || e == 'g' ? 'G' : 'r') << "link " << k;
    } else {
      EXPECT_EQ(yellow[k], e == 'r' ? 'r' : 'y') << "link " << k;  // the fixed programs use G g y r
    }
  }
  p.Update(4.0, 10.0);  // past yellow (3 s) and all red (1 s) in one step: all red first
  EXPECT_EQ(p.Approaches()[0].phase, Phase::kAllRed);
  p.Update(4.02, 10.5);
  const std::string green = api.TlsState("A1");
  for (std::size_t k = 0; k < links.size(); ++k)
    EXPECT_EQ(green[k], a1.ego_link[k] ? 'G' : 'r') << "link " << k;
  p.Update(5.0, a1.clear_s);
  EXPECT_EQ(p.Approaches()[0].phase, Phase::kDone);
  EXPECT_EQ(api.TlsProgram("A1"), program);
  EXPECT_EQ(p.Preemptions(), 1);
}

}  // namespace
}  // namespace teleopsim::sumo
