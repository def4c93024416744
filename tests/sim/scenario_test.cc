// Scenario loading: the shipped files load; each class of bad input is rejected with a
// message naming the file and the field.
#include "src/sim/scenario.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "common/errors.h"

namespace teleopsim::sim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const std::string kSrc = TELEOPSIM_SOURCE_DIR;

// A minimal valid scenario whose paths point into the source tree.
std::string Base() {
  return "name: t\n"
         "sumo:\n  net: " +
         kSrc +
         "/sumo_net/paper_track/paper_track.net.xml\n"
         "ego:\n  vehicle: " +
         kSrc +
         "/vehicle/params/small_fwd_car.yaml\n"
         "  route: {edges: [t_start, t_AB], lane: 0}\n";
}

std::string Write(const std::string& text) {
  static int n = 0;
  const fs::path p = fs::temp_directory_path() / ("teleopsim_scenario_test_" + std::to_string(::getpid()) +
                                                  "_" + std::to_string(n++) + ".yaml");
  std::ofstream(p) << text;
  return p.string();
}

TEST(Scenario, ShippedPaperTrackLoads) {
  const Scenario sc = LoadScenario(kSrc + "/scenarios/paper_track.yaml");
  EXPECT_EQ(sc.name, "paper_track");
  ASSERT_EQ(sc.sections.size(), 6u);
  EXPECT_EQ(sc.sections[2].id, "C");
  EXPECT_EQ(sc.sections[2].maneuver.type, Maneuver::Type::kDoubleLaneChange);
  EXPECT_DOUBLE_EQ(sc.sections[3].mu_cons, 0.25);
  EXPECT_DOUBLE_EQ(sc.SpeedKmh(Mode::kDelayed), 12.0);
  EXPECT_DOUBLE_EQ(sc.SpeedKmh(Mode::kSrpt), 20.0);
  EXPECT_EQ(sc.link.downlink.kind, teleop::DelaySpec::Kind::kGev);
  EXPECT_DOUBLE_EQ(sc.link.uplink.constant_ms, 60.0);
  // acados' cost scaling by default (docs/nmpc.md); the Smith prediction composed as a rigid
  // motion (the paper's form is an option: docs/operators.md measures why it is not the
  // default); the plant's tyres as shipped (docs/vehicle.md).
  EXPECT_EQ(sc.srpt_cost_scaling, CostScaling::kAcados);
  EXPECT_EQ(sc.smith_form, SmithFormChoice::kSe2);
  EXPECT_EQ(sc.plant_cornering_stiffness_scale, 1.0);
  EXPECT_EQ(sc.srpt_kkt_solver, KktSolver::kRiccati);
  EXPECT_EQ(sc.srpt_solver, NmpcSolverKind::kIpopt);  // Ipopt stays the default
}

TEST(Scenario, ControllerModelIsTableIUnlessTheScenarioNamesAFile) {
  EXPECT_EQ(LoadScenario(Write(Base())).controller_model_file, "");  // World: Paper()
  const std::string file = kSrc + "/vehicle/params/paper_table1_single_track.yaml";
  const std::string with = Base() + "  controller_model: " + file + "\n";
  EXPECT_EQ(LoadScenario(Write(with)).controller_model_file, file);
  const std::string missing = Base() + "  controller_model: /nonexistent/model.yaml\n";
  EXPECT_THAT([&] { LoadScenario(Write(missing)); },
              ThrowsMessage<InputError>(HasSubstr("ego.controller_model: file not found")));
}

TEST(Scenario, ManeuverProfiles) {
  Maneuver dlc;
  dlc.type = Maneuver::Type::kDoubleLaneChange;
  dlc.offset_m = 3.5, dlc.ramp_m = 15, dlc.hold_m = 25;
  EXPECT_DOUBLE_EQ(dlc.Offset(0.0), 0.0);
  EXPECT_NEAR(dlc.Offset(7.5), 1.75, 1e-12);  // half-way up the cosine ramp
  EXPECT_DOUBLE_EQ(dlc.Offset(20.0), 3.5);
  EXPECT_NEAR(dlc.Offset(40.0 + 7.5), 1.75, 1e-12);
  EXPECT_DOUBLE_EQ(dlc.Offset(55.0), 0.0);
  Maneuver sl;
  sl.type = Maneuver::Type::kSlalom;
  sl.amplitude_m = 1.25, sl.wavelength_m = 22, sl.cycles = 4;
  EXPECT_DOUBLE_EQ(sl.Length(), 88.0);
  EXPECT_NEAR(sl.Offset(11.0), 2.5, 1e-12);  // half a wavelength: 1.25 (1 - cos pi) = 2.5
  EXPECT_NEAR(sl.Offset(22.0), 0.0, 1e-12);
}

TEST(Scenario, WindFromSouthWestBlowsNorthEast) {
  WindZone w;
  w.speed_kmh = 100, w.from_deg = 225;
  const Eigen::Vector2d v = w.Velocity();
  // 27.78 m/s towards the north-east: both components +27.78/sqrt(2) = +19.64 m/s.
  EXPECT_NEAR(v.x(), 100 / 3.6 / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(v.y(), 100 / 3.6 / std::sqrt(2.0), 1e-9);
}

void ExpectError(const std::string& yaml, const std::string& fragment) {
  const std::string path = Write(yaml);
  EXPECT_THAT([&] { LoadScenario(path); }, ThrowsMessage<InputError>(HasSubstr(fragment))) << yaml;
  EXPECT_THAT([&] { LoadScenario(path); }, ThrowsMessage<InputError>(HasSubstr(path)));
}

TEST(Scenario, RejectsBadInputNamingTheField) {
  ExpectError("name: t\nsumo: [1, 2\n", "line");                              // YAML syntax
  ExpectError(Base() + "speed_kmh: fast\n", "speed_kmh: expected a number");  // wrong type
  ExpectError(Base() + "speed_kmh: -3\n", "speed_kmh: must be in");           // out of range
  ExpectError(Base() + "sped_kmh: 20\n", "sped_kmh: unknown field");          // typo
  ExpectError("name: t\nego: {}\n", "sumo: missing required field");          // missing
  ExpectError(Base() + "friction:\n  - {mu: 2.5, start_m: 1, end_m: 5}\n",
              "friction[0].mu: must be in (0, 1.5]");
  ExpectError(Base() + "friction:\n  - {mu: 0, start_m: 1, end_m: 5}\n", "friction[0].mu");
  ExpectError(Base() + "sections:\n  - {id: A, start_m: 50, end_m: 40}\n",
              "sections[0].end_m: must be greater");
  ExpectError(
      Base() + "sections:\n  - {id: A, start_m: 10, end_m: 40}\n  - {id: B, start_m: 30, end_m: 60}\n",
      "sections[1].start_m: sections must be in order");
  ExpectError(
      Base() + "sections:\n  - {id: A, start_m: 10, end_m: 20, maneuver: {type: slalom, wavelength_m: 22}}\n",
      "sections[0].maneuver: the manoeuvre");
  ExpectError(Base() + "network:\n  downlink: {model: gev, sigma_ms: -1}\n",
              "network.downlink.sigma_ms: must be positive");
  ExpectError(Base() + "network:\n  downlink: {model: pareto}\n",
              "network.downlink.model: 'pareto' is not one of");
  ExpectError(Base() + "network:\n  uplink: {model: trace, file: /nonexistent.csv}\n",
              "network.uplink.file: file not found");
  ExpectError("name: t\nsumo:\n  net: /nonexistent/x.net.xml\n", "sumo.net: file not found");
  // A horizon that is not whole 20 ms NMPC intervals used to pass the loader and fail at run
  // time in the SRPT controller, without naming the file.
  ExpectError(Base() + "srpt: {horizon_s: 0.55}\n", "srpt.horizon_s: must be a whole multiple of the 0.02 s");
  ExpectError(Base() + "srpt: {cost_scaling: scaled}\n",
              "srpt.cost_scaling: 'scaled' is not one of: sum, acados");
  ExpectError(Base() + "srpt: {kkt_solver: ma27}\n", "srpt.kkt_solver: 'ma27' is not one of: riccati, mumps");
  ExpectError(Base() + "srpt: {solver: acados}\n", "srpt.solver: 'acados' is not one of: ipopt, rti");
  ExpectError(Base() + "sumo2: 1\n", "sumo2");
  ExpectError(Base() + "sumo_extra: {step_s: 0.0105}\n", "unknown field");
}

TEST(Scenario, LossAndJitterPerDirection) {
  const std::string f =
      Write(Base() +
            "network:\n"
            "  downlink: {model: gev, loss: {model: gilbert_elliott, rate: 0.02, burst_packets: 6},\n"
            "             jitter: {model: ar1, sigma_ms: 12, correlation: 0.9}}\n"
            "  uplink: {model: constant, ms: 60, loss: {model: bernoulli, rate: 0.01}}\n");
  const Scenario sc = LoadScenario(f);
  EXPECT_EQ(sc.link.downlink_loss.kind, teleop::LossSpec::Kind::kGilbertElliott);
  EXPECT_DOUBLE_EQ(sc.link.downlink_loss.rate, 0.02);
  EXPECT_DOUBLE_EQ(sc.link.downlink_loss.burst_packets, 6.0);
  EXPECT_DOUBLE_EQ(sc.link.downlink_loss.loss_bad, 1.0);
  EXPECT_EQ(sc.link.downlink_jitter.kind, teleop::JitterSpec::Kind::kAr1);
  EXPECT_DOUBLE_EQ(sc.link.downlink_jitter.correlation, 0.9);
  EXPECT_EQ(sc.link.uplink_loss.kind, teleop::LossSpec::Kind::kBernoulli);
  EXPECT_EQ(sc.link.uplink_jitter.kind, teleop::JitterSpec::Kind::kNone);
  ExpectError(Base() + "network:\n  downlink: {model: gev, loss: {model: bernoulli, rate: 1.5}}\n",
              "network.downlink.loss.rate: must be in");
  ExpectError(Base() + "network:\n  downlink: {model: gev, loss: {model: bernoulli, burst_packets: 3}}\n",
              "network.downlink.loss.burst_packets: unknown field");
  ExpectError(Base() +
                  "network:\n  uplink: {model: constant, ms: 60, loss: {model: gilbert_elliott, rate: 0.9, "
                  "burst_packets: 1}}\n",
              "network.uplink.loss.burst_packets: too short");
  ExpectError(
      Base() + "network:\n  downlink: {model: gev, jitter: {model: ar1, sigma_ms: 5, correlation: 1}}\n",
      "network.downlink.jitter.correlation: must be in");
}

TEST(Scenario, StepMustBeWholeTicks) {
  std::string y = Base();
  y.replace(y.find("ego:"), 0, "  step_s: 0.0105\n");
  ExpectError(y, "sumo.step_s: must be a multiple of 0.001 s");
}

// sumo.scripted_events (src/sumo/scripted_events.h): the shipped lead_brake scenario, and a
// base on the straight net whose demand defines `lead` and the flow `oncoming`.
TEST(Scenario, ShippedLeadBrakeHasItsScriptedBrake) {
  const Scenario sc = LoadScenario(kSrc + "/scenarios/lead_brake.yaml");
  ASSERT_EQ(sc.scripted_events.size(), 2u);
  const sumo::ScriptedEvent& b = sc.scripted_events[0];
  EXPECT_EQ(b.vehicle, "lead");
  EXPECT_EQ(b.action, sumo::ScriptedEvent::Action::kBrake);
  EXPECT_DOUBLE_EQ(b.at_s, 25.0);
  EXPECT_DOUBLE_EQ(b.decel_mps2, 6.0);  // CCRb's harder lead deceleration
  EXPECT_DOUBLE_EQ(b.to_speed_mps, 0.0);
  EXPECT_EQ(sc.scripted_events[1].action, sumo::ScriptedEvent::Action::kRelease);
  EXPECT_DOUBLE_EQ(sc.scripted_events[1].at_s, 30.0);
  EXPECT_DOUBLE_EQ(sc.SpeedKmh(Mode::kNoDelay), 40.0);  // V_ref above the lead's 30 km/h: it closes up
  EXPECT_FALSE(sc.stop_on_collision);
  // No scripted events unless the scenario lists them.
  EXPECT_TRUE(LoadScenario(kSrc + "/scenarios/yield.yaml").scripted_events.empty());
}

std::string StraightWith(const std::string& events) {
  return "name: t\n"
         "sumo:\n  net: " +
         kSrc + "/sumo_net/straight/straight.net.xml\n  demand: [" + kSrc +
         "/sumo_net/straight/straight.rou.xml]\n  scripted_events:\n" + events + "ego:\n  vehicle: " + kSrc +
         "/vehicle/params/small_fwd_car.yaml\n"
         "  route: {edges: [s_east], lane: 0}\n";
}

TEST(Scenario, ScriptedEventsParse) {
  const Scenario sc = LoadScenario(Write(
      StraightWith("    - {vehicle: lead, at_s: 3, action: brake, decel_mps2: 2}\n"  // to_speed_mps: 0
                   "    - {vehicle: oncoming.4, at_s: 3, action: brake, decel_mps2: 2.5, to_speed_mps: 4}\n"
                   "    - {vehicle: lead, at_s: 9.5, action: release}\n")));
  ASSERT_EQ(sc.scripted_events.size(), 3u);
  EXPECT_DOUBLE_EQ(sc.scripted_events[0].to_speed_mps, 0.0);
  EXPECT_EQ(sc.scripted_events[1].vehicle, "oncoming.4");  // flow vehicle FLOW.N
  EXPECT_DOUBLE_EQ(sc.scripted_events[1].to_speed_mps, 4.0);
  EXPECT_EQ(sc.scripted_events[2].action, sumo::ScriptedEvent::Action::kRelease);
}

TEST(Scenario, ScriptedEventsRejectBadInputNamingTheField) {
  const std::string f = "sumo.scripted_events[0].";
  // A vehicle no demand file defines fails at load (not a warning at t = at_s).
  ExpectError(StraightWith("    - {vehicle: leed, at_s: 3, action: brake, decel_mps2: 2}\n"),
              f + "vehicle: no <vehicle>, <trip> or <flow> in sumo.demand defines a vehicle 'leed'");
  ExpectError(StraightWith("    - {vehicle: oncoming, at_s: 3, action: brake, decel_mps2: 2}\n"),
              f + "vehicle");  // the flow id itself is no vehicle id
  ExpectError(StraightWith("    - {vehicle: oncoming.x, at_s: 3, action: brake, decel_mps2: 2}\n"),
              f + "vehicle");
  ExpectError(StraightWith("    - {vehicle: lead, at_s: -1, action: brake, decel_mps2: 2}\n"),
              f + "at_s: must be in");
  ExpectError(StraightWith("    - {vehicle: lead, at_s: 3, decel_mps2: 2}\n"),
              f + "action: missing required field");
  ExpectError(StraightWith("    - {vehicle: lead, at_s: 3, action: swerve}\n"),
              f + "action: 'swerve' is not one of: brake, release");
  ExpectError(StraightWith("    - {vehicle: lead, at_s: 3, action: brake}\n"),
              f + "decel_mps2: missing required field");
  ExpectError(StraightWith("    - {vehicle: lead, at_s: 3, action: brake, decel_mps2: 0}\n"),
              f + "decel_mps2: must be in (0, 12]");
  ExpectError(StraightWith("    - {vehicle: lead, at_s: 3, action: brake, decel_mps2: 20}\n"),
              f + "decel_mps2: must be in (0, 12]");
  ExpectError(
      StraightWith("    - {vehicle: lead, at_s: 3, action: brake, decel_mps2: 2, to_speed_mps: -1}\n"),
      f + "to_speed_mps: must be in");
  ExpectError(StraightWith("    - {vehicle: lead, at_s: 3, action: brake, decel: 2}\n"),
              f + "decel: unknown field");
  ExpectError(StraightWith("    - {vehicle: lead, at_s: 3, action: release}\n"),
              f + "action: release of 'lead' needs an earlier brake");
  ExpectError(StraightWith("    - {vehicle: lead, at_s: 3, action: brake, decel_mps2: 2}\n"
                           "    - {vehicle: lead, at_s: 5, action: release, decel_mps2: 2}\n"),
              "sumo.scripted_events[1].decel_mps2: unknown field");
  ExpectError(StraightWith("    - {vehicle: lead, at_s: 5, action: brake, decel_mps2: 2}\n"
                           "    - {vehicle: lead, at_s: 4, action: release}\n"),
              "sumo.scripted_events[1].at_s: events must be in at_s order");
  // Without demand files no vehicle is defined.
  ExpectError(Base().replace(Base().find("ego:"), 0,
                             "  scripted_events: [{vehicle: lead, at_s: 1, action: brake, decel_mps2: 2}]\n"),
              f + "vehicle");
}

// --- real SUMO scenarios: environment variables, sumo.config, sumo.additional ----------------

// SUMO's shipped scenarios under $SUMO_HOME (set to the SUMO the build found if unset).
std::string SumoHome() {
  ::setenv("SUMO_HOME", TELEOPSIM_SUMO_HOME, /*overwrite=*/0);
  return std::getenv("SUMO_HOME");
}

// Base() with its sumo block replaced by `sumo` (a YAML mapping body, indented by 2).
std::string WithSumo(const std::string& sumo) {
  std::string y = Base();
  const auto b = y.find("sumo:\n"), e = y.find("ego:");
  return y.replace(b, e - b, "sumo:\n" + sumo);
}

TEST(Scenario, EnvironmentVariablesInPaths) {
  ::setenv("TELEOPSIM_TEST_SRC", kSrc.c_str(), 1);
  const Scenario sc = LoadScenario(
      Write(WithSumo("  net: $TELEOPSIM_TEST_SRC/sumo_net/paper_track/paper_track.net.xml\n"
                     "  demand: [\"${TELEOPSIM_TEST_SRC}/sumo_net/paper_track/paper_track.rou.xml\"]\n")));
  EXPECT_EQ(sc.net_file, kSrc + "/sumo_net/paper_track/paper_track.net.xml");
  EXPECT_EQ(sc.demand_files, std::vector<std::string>{kSrc + "/sumo_net/paper_track/paper_track.rou.xml"});
  // Expanded first, then relative to the scenario file (in the temporary directory).
  ::setenv("TELEOPSIM_TEST_REL", "no_such_dir", 1);
  ExpectError(WithSumo("  net: $TELEOPSIM_TEST_REL/x.net.xml\n"),
              "sumo.net: file not found: " + (fs::temp_directory_path() / "no_such_dir/x.net.xml").string());
  ::unsetenv("TELEOPSIM_TEST_UNSET");
  ExpectError(WithSumo("  net: $TELEOPSIM_TEST_UNSET/x.net.xml\n"),
              "sumo.net: environment variable TELEOPSIM_TEST_UNSET is not set");
  ExpectError(
      WithSumo("  net: " + kSrc + "/sumo_net/paper_track/paper_track.net.xml\n" + "  demand: [" + kSrc +
               "/sumo_net/paper_track/paper_track.rou.xml, \"${TELEOPSIM_TEST_UNSET}/b.rou.xml\"]\n"),
      "sumo.demand[1]: environment variable TELEOPSIM_TEST_UNSET is not set");
  ExpectError(WithSumo("  net: ${TELEOPSIM_TEST_SRC/x.net.xml\n"), "sumo.net: '${' without a closing '}'");
  std::string ego = Base();
  ego.replace(ego.find(kSrc + "/vehicle"), kSrc.size(), "$TELEOPSIM_TEST_UNSET");
  ExpectError(ego, "ego.vehicle: environment variable TELEOPSIM_TEST_UNSET is not set");
  ExpectError(Base() + "network:\n  uplink: {model: trace, file: \"${TELEOPSIM_TEST_UNSET}.csv\"}\n",
              "network.uplink.file: environment variable TELEOPSIM_TEST_UNSET is not set");
  // A '$' that starts no variable name stays as it is.
  ExpectError(WithSumo("  net: /nonexistent/$1/a$.net.xml\n"), "file not found: /nonexistent/$1/a$.net.xml");
}

TEST(Scenario, SumoConfigOfA10kw) {
  const std::string game = SumoHome() + "/tools/game/";
  const fs::path types =
      fs::temp_directory_path() / ("teleopsim_scenario_types_" + std::to_string(::getpid()) + ".xml");
  std::ofstream(types) << "<additional><vType id=\"bus\" vClass=\"bus\"/></additional>\n";
  const Scenario sc =
      LoadScenario(Write(WithSumo("  config: $SUMO_HOME/tools/game/A10KW.sumocfg\n"
                                  "  additional: [" +
                                  types.string() + "]\n  options: [\"--time-to-teleport\", \"-1\"]\n")));
  EXPECT_EQ(sc.sumo_config_file, game + "A10KW.sumocfg");
  EXPECT_EQ(sc.net_file, game + "A10KW/osm.net.xml");
  ASSERT_EQ(sc.demand_files.size(), 7u);
  EXPECT_EQ(sc.demand_files[6], game + "A10KW/extra.rou.xml");
  // input_additional.add.xml (outputs only) is left out; sumo.additional comes after the cfg's.
  EXPECT_EQ(sc.additional_files, (std::vector<std::string>{game + "A10KW/osm.poly.xml", types.string()}));
  // time-to-teleport: sumo.options wins, the cfg's 0 is dropped.
  EXPECT_EQ(sc.sumo_config_options, (std::vector<std::string>{"--ignore-route-errors", "true",
                                                              "--device.rerouting.adaptation-steps", "180"}));
  EXPECT_EQ(sc.sumo_options, (std::vector<std::string>{"--time-to-teleport", "-1"}));
  std::string notes;
  for (const auto& n : sc.sumo_notes) notes += n + "\n";
  EXPECT_THAT(notes, HasSubstr("A10KW.sumocfg: options overridden by sumo.options: time-to-teleport"));
  EXPECT_THAT(notes, HasSubstr("input_additional.add.xml: not loaded"));
  EXPECT_THAT(notes, HasSubstr("<time> not carried over"));
  fs::remove(types);
}

TEST(Scenario, ShippedSumocfgGivesTheSameInputsAsNetAndDemand) {
  // sumo_net/paper_track/paper_track.sumocfg names the paper track's net and demand; its
  // <processing> collision.action is the bridge's own (warn), so nothing is carried over.
  const Scenario by_net = LoadScenario(kSrc + "/scenarios/paper_track.yaml");
  const Scenario by_cfg =
      LoadScenario(Write(WithSumo("  config: " + kSrc + "/sumo_net/paper_track/paper_track.sumocfg\n")));
  EXPECT_EQ(by_cfg.net_file, by_net.net_file);
  EXPECT_EQ(by_cfg.demand_files, by_net.demand_files);
  EXPECT_TRUE(by_cfg.additional_files.empty());
  EXPECT_TRUE(by_cfg.sumo_config_options.empty());
  ASSERT_EQ(by_cfg.sumo_notes.size(), 3u);
  EXPECT_THAT(by_cfg.sumo_notes[1],
              HasSubstr("<processing> not carried over: collision.action (teleopsim sets it)"));
}

TEST(Scenario, SumoConfigErrors) {
  SumoHome();
  ExpectError(WithSumo("  config: $SUMO_HOME/tools/game/A10KW.sumocfg\n  net: " + kSrc +
                       "/sumo_net/paper_track/paper_track.net.xml\n"),
              "sumo.net: give either sumo.net or sumo.config");
  ExpectError(WithSumo("  step_s: 0.02\n"), "sumo.net: missing required field (or give sumo.config");
  ExpectError(WithSumo("  config: /nonexistent/x.sumocfg\n"), "sumo.config: file not found");
  // The demand of another network: A10KW's passenger routes on the paper track.
  // The demand of another network: A10KW's passenger routes on the paper track. The error
  // names the demand file (not the scenario).
  const std::string other =
      Write(WithSumo("  net: " + kSrc + "/sumo_net/paper_track/paper_track.net.xml\n" +
                     "  demand: [$SUMO_HOME/tools/game/A10KW/osm.passenger.rou.xml]\n"));
  EXPECT_THAT(
      [&] { LoadScenario(other); },
      ThrowsMessage<InputError>(HasSubstr("/tools/game/A10KW/osm.passenger.rou.xml: line 36: vehicle 'veh0': "
                                          "edge '290296351' is not in the network")));
  for (const char* option : {"--log", "--message-log", "--error-log", "-l"})
    ExpectError(WithSumo("  net: " + kSrc + "/sumo_net/paper_track/paper_track.net.xml\n" +
                         "  options: [\"--no-warnings\", \"" + option + "\", x.log]\n"),
                std::string("sumo.options[1]: teleopsim sets SUMO's log files itself (") + option + ")");
}

}  // namespace
}  // namespace teleopsim::sim
