// SUMO's input files before SUMO sees them (src/sumo/sumo_inputs.h): .sumocfg reading, root
// elements, the demand checks (vehicle types defined, edges in the network) and additional files
// that only define outputs. Small files written to a temporary directory for each rule, and the
// real scenarios SUMO ships in $SUMO_HOME/tools/game (A10KW, bs3d, DRT). The expected counts
// on the shipped files were taken independently with Python's xml.etree.ElementTree (noted at
// each test); they are exact counts of the same elements, so they are compared exactly.
#include "src/sumo/sumo_inputs.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "common/errors.h"

namespace teleopsim::sumo {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kGame = std::string(TELEOPSIM_SUMO_HOME) + "/tools/game/";

class SumoInputs : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ =
        (fs::temp_directory_path() / ("teleopsim_inputs_" + std::to_string(::getpid()) + "_" + info->name()))
            .string();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Write(const std::string& name, const std::string& text) const {
    const std::string path = dir_ + "/" + name;
    fs::create_directories(fs::path(path).parent_path());
    std::ofstream(path) << text;
    return path;
  }
  // A network with edges a, b, c (and a junction-internal one) for the scanner: SUMO never loads it.
  std::string Net() const {
    return Write(
        "n.net.xml",
        "<net>\n  <edge id=\":j_0\" function=\"internal\"/>\n  <edge id=\"a\" from=\"x\" to=\"j\"/>\n"
        "  <edge id=\"b\" from=\"j\" to=\"y\"/>\n  <edge id=\"c\" from=\"y\" to=\"z\"/>\n</net>\n");
  }

  std::string dir_;
};

// The InputError `f` throws ("" and a test failure if it throws none).
InputError ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError("", "", "");
}

// --- .sumocfg --------------------------------------------------------------------------------

TEST_F(SumoInputs, A10kwConfigInputsAndOptions) {
  const SumoConfigFile cfg = ReadSumoConfig(kGame + "A10KW.sumocfg");
  EXPECT_EQ(cfg.net_file, kGame + "A10KW/osm.net.xml");
  const std::vector<std::string> routes = {kGame + "A10KW/osm.passenger.rou.xml",
                                           kGame + "A10KW/osm.truck.rou.xml",
                                           kGame + "A10KW/osm.passenger_mw.rou.xml",
                                           kGame + "A10KW/osm.truck_mw.rou.xml",
                                           kGame + "A10KW/osm.passenger_mwb.rou.xml",
                                           kGame + "A10KW/osm.truck_mwb.rou.xml",
                                           kGame + "A10KW/extra.rou.xml"};
  EXPECT_EQ(cfg.route_files, routes);
  const std::vector<std::string> additional = {kGame + "input_additional.add.xml",
                                               kGame + "A10KW/osm.poly.xml"};
  EXPECT_EQ(cfg.additional_files, additional);
  // <processing> and <routing>, in file order.
  const std::vector<std::string> options = {"--ignore-route-errors",
                                            "true",
                                            "--time-to-teleport",
                                            "0",
                                            "--device.rerouting.adaptation-steps",
                                            "180"};
  EXPECT_EQ(cfg.options, options);
  ASSERT_EQ(cfg.notes.size(), 3u);
  EXPECT_THAT(cfg.notes[0], HasSubstr("A10KW.sumocfg: <time> not carried over: end, step-length"));
  EXPECT_THAT(
      cfg.notes[1],
      HasSubstr("<report> not carried over: verbose, xml-validation, duration-log.statistics, no-step-log"));
  EXPECT_THAT(cfg.notes[2], HasSubstr("<gui_only> not carried over: gui-settings-file"));
}

TEST_F(SumoInputs, A10kwPassesTheChecksWithoutItsOutputOnlyFile) {
  const SumoConfigFile cfg = ReadSumoConfig(kGame + "A10KW.sumocfg");
  std::vector<InputFile> demand, additional;
  for (const auto& f : cfg.route_files) demand.push_back({f, "A10KW.sumocfg: input.route-files"});
  for (const auto& f : cfg.additional_files)
    additional.push_back({f, "A10KW.sumocfg: input.additional-files"});
  const auto t0 = std::chrono::steady_clock::now();
  const SumoInputCheck check = CheckSumoInputs(cfg.net_file, demand, additional);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf("A10KW: net and 7 route files and 2 additional files checked in %.1f ms\n", ms);
  // input_additional.add.xml holds a timedEvent and two edgeData: outputs only, which SUMO
  // would write next to it (into $SUMO_HOME: measured with `sumo -c` on a copy of the folder).
  EXPECT_EQ(check.additional_files, std::vector<std::string>{kGame + "A10KW/osm.poly.xml"});
  ASSERT_EQ(check.notes.size(), 1u);
  EXPECT_THAT(check.notes[0], HasSubstr(kGame + "input_additional.add.xml: not loaded: it only defines SUMO "
                                                "outputs (timedEvent, edgeData)"));
  EXPECT_THAT(check.notes[0], HasSubstr(kGame + "tlsstate.xml, " + kGame + "netstate.xml"));
}

TEST_F(SumoInputs, Bs3dAsShippedPassesTheChecks) {
  // bs3d.rou.xml: flows on named routes, no type= (SUMO's DEFAULT_VEHTYPE, which the file
  // redefines as a vTypeDistribution).
  const SumoConfigFile cfg = ReadSumoConfig(kGame + "bs3d.sumocfg");
  ASSERT_EQ(cfg.route_files, std::vector<std::string>{kGame + "bs3d/bs3d.rou.xml"});
  EXPECT_NO_THROW(CheckSumoInputs(cfg.net_file, {{cfg.route_files[0], "r"}}, {}));
}

TEST_F(SumoInputs, ConfigNamingAMissingRouteFile) {
  // The shipped bs3d.sumocfg next to its network and additional file but without
  // bs3d/bs3d.rou.xml (a .sumocfg copied without all of its files).
  const std::string cfg = dir_ + "/bs3d.sumocfg";
  fs::copy_file(kGame + "bs3d.sumocfg", cfg);
  fs::create_directories(dir_ + "/bs3d");
  fs::create_symlink(kGame + "bs3d/bs.net.xml", dir_ + "/bs3d/bs.net.xml");
  fs::create_symlink(kGame + "input_additional.add.xml", dir_ + "/input_additional.add.xml");
  const InputError e = ErrorOf([&] { ReadSumoConfig(cfg); });
  EXPECT_EQ(e.file(), cfg);
  EXPECT_EQ(e.field(), "input.route-files");
  EXPECT_THAT(e.what(), HasSubstr("file not found: " + dir_ + "/bs3d/bs3d.rou.xml"));
}

TEST_F(SumoInputs, ConfigListsSeparatedByCommasOrSpacesRelativeToTheConfig) {
  Write("sub/a.rou.xml", "<routes/>");
  Write("sub/b.rou.xml", "<routes/>");
  Write("sub/n.net.xml", "<net/>");
  const std::string cfg = Write("sub/s.sumocfg",
                                "<configuration>\n<input>\n<net-file value=\"n.net.xml\"/>\n"
                                "<route-files value=\" a.rou.xml, b.rou.xml\"/>\n"
                                "<additional-files value=\"a.rou.xml b.rou.xml\"/>\n</input>\n"
                                "<processing><collision.action value=\"teleport\"/><lanechange.duration "
                                "value=\"2\"/></processing>\n"
                                "<random_number><seed value=\"42\"/></random_number>\n</configuration>\n");
  const SumoConfigFile c = ReadSumoConfig(cfg);
  EXPECT_EQ(c.net_file, dir_ + "/sub/n.net.xml");
  const std::vector<std::string> two = {dir_ + "/sub/a.rou.xml", dir_ + "/sub/b.rou.xml"};
  EXPECT_EQ(c.route_files, two);
  EXPECT_EQ(c.additional_files, two);
  // collision.action: the bridge sets it (warn); the seed: the scenario's.
  EXPECT_EQ(c.options, (std::vector<std::string>{"--lanechange.duration", "2"}));
  ASSERT_EQ(c.notes.size(), 2u);
  EXPECT_THAT(c.notes[0], HasSubstr("<processing> not carried over: collision.action (teleopsim sets it)"));
  EXPECT_THAT(c.notes[1], HasSubstr("<random_number> not carried over: seed (teleopsim sets the seed"));
}

TEST_F(SumoInputs, ConfigErrorsNameTheElement) {
  Write("n.net.xml", "<net/>");
  const auto err = [&](const std::string& body) {
    const std::string cfg = Write("s.sumocfg", "<configuration>" + body + "</configuration>");
    return ErrorOf([&] { ReadSumoConfig(cfg); });
  };
  InputError e = err("<input><net-file value=\"n.net.xml\"/><weight-files value=\"w.xml\"/></input>");
  EXPECT_EQ(e.field(), "input.weight-files");
  EXPECT_THAT(e.what(), HasSubstr("reads only net-file, route-files and additional-files"));
  e = err("<input><route-files value=\"\"/></input>");
  EXPECT_EQ(e.field(), "input.net-file");
  EXPECT_THAT(e.what(), HasSubstr("names no network"));
  e = err("<input><net-file/></input>");
  EXPECT_EQ(e.field(), "input.net-file");
  EXPECT_THAT(e.what(), HasSubstr("no value"));
  e = err("<input><net-file value=\"n.net.xml,n.net.xml\"/></input>");
  EXPECT_THAT(e.what(), HasSubstr("more than one network"));
  const std::string routes = Write("r.sumocfg", "<routes/>");
  e = ErrorOf([&] { ReadSumoConfig(routes); });
  EXPECT_THAT(e.what(), HasSubstr("not a SUMO configuration (root element <routes>"));
}

TEST(SumoOptionName, LongShortAndValues) {
  EXPECT_EQ(SumoOptionName("--time-to-teleport"), "time-to-teleport");
  EXPECT_EQ(SumoOptionName("--a=b"), "a");
  EXPECT_EQ(SumoOptionName("-W"), "W");
  EXPECT_EQ(SumoOptionName("-1"), "1");  // SUMO would read it as an option too
  EXPECT_EQ(SumoOptionName("true"), "");
  EXPECT_EQ(SumoOptionName("-"), "");
}

// --- demand checks ---------------------------------------------------------------------------

TEST_F(SumoInputs, DemandOfAnotherNetwork) {
  // A10KW's passenger routes against the DRT network: xml.etree counts 71 distinct edges in
  // the file's routes, none of them among DRT's 3641 edges; the first is in veh0's route on
  // line 36.
  const std::string demand = kGame + "A10KW/osm.passenger.rou.xml";
  const InputError e = ErrorOf([&] { CheckSumoInputs(kGame + "DRT/osm.net.xml", {{demand, "d"}}, {}); });
  EXPECT_EQ(e.file(), demand);
  EXPECT_EQ(e.field(), "line 36");
  EXPECT_THAT(e.what(), HasSubstr("vehicle 'veh0': edge '290296351' is not in the network " + kGame +
                                  "DRT/osm.net.xml; 71 of the 71 edges this file names are not in it"));
}

TEST_F(SumoInputs, UnknownEdgesOfTripsFlowsAndRoutes) {
  const std::string net = Net();
  const auto err = [&](const std::string& body) {
    const std::string d = Write("d.rou.xml", "<routes>\n" + body + "\n</routes>\n");
    return ErrorOf([&] { CheckSumoInputs(net, {{d, "sumo.demand[0]"}}, {}); });
  };
  InputError e = err("<trip id=\"t0\" depart=\"0\" from=\"a\" to=\"d\"/>");
  EXPECT_EQ(e.field(), "line 2");
  EXPECT_THAT(e.what(), HasSubstr("trip 't0': edge 'd' is not in the network"));
  EXPECT_THAT(e.what(), HasSubstr("1 of the 2 edges"));
  e = err("<flow id=\"f\" begin=\"0\" end=\"9\" period=\"3\" from=\"a\" to=\"c\" via=\"b x y\"/>");
  EXPECT_THAT(e.what(), HasSubstr("flow 'f': edge 'x'"));
  EXPECT_THAT(e.what(), HasSubstr("2 of the 5 edges"));
  // Internal edges are not the network's edges (routes name normal edges only).
  e = err("<route id=\"r1\" edges=\"a :j_0 b\"/>");
  EXPECT_THAT(e.what(), HasSubstr("route 'r1': edge ':j_0'"));
  e = err("<vehicle id=\"v\" depart=\"0\">\n  <route edges=\"a b q\"/>\n</vehicle>");
  EXPECT_EQ(e.field(), "line 3");
  EXPECT_THAT(e.what(), HasSubstr("vehicle 'v': edge 'q'"));
  const std::string ok =
      Write("ok.rou.xml",
            "<routes><route id=\"r\" edges=\"a b c\"/><vehicle id=\"v\" route=\"r\" depart=\"0\"/>"
            "<trip id=\"t\" depart=\"0\" from=\"a\" to=\"c\" via=\"b\"/></routes>");
  EXPECT_NO_THROW(CheckSumoInputs(net, {{ok, "d"}}, {}));
}

TEST_F(SumoInputs, NetworkThatDoesNotScanToItsEndSkipsTheEdgeCheck) {
  // SUMO reports where a cut network is malformed; an edge check on half a network would
  // blame the demand instead.
  const std::string net = Write("cut.net.xml", "<net>\n<edge id=\"a\"/>\n<edge id=\"b");
  const std::string d = Write("d.rou.xml", "<routes><route id=\"r\" edges=\"a z\"/></routes>");
  EXPECT_NO_THROW(CheckSumoInputs(net, {{d, "d"}}, {}));
}

TEST_F(SumoInputs, UndefinedVehicleType) {
  const std::string net = Net();
  const std::string d =
      Write("d.rou.xml",
            "<routes>\n<vType id=\"car\"/>\n<vehicle id=\"v0\" type=\"car\" depart=\"0\">"
            "<route edges=\"a\"/></vehicle>\n"
            "<flow id=\"f\" type=\"truck\" begin=\"0\" end=\"9\" period=\"3\" from=\"a\" to=\"b\"/>\n"
            "</routes>\n");
  const InputError e = ErrorOf([&] { CheckSumoInputs(net, {{d, "sumo.demand[0]"}}, {}); });
  EXPECT_EQ(e.file(), d);
  EXPECT_EQ(e.field(), "line 4");
  EXPECT_THAT(e.what(), HasSubstr("flow 'f' has type 'truck', which no <vType> or <vTypeDistribution>"));
  // Defined in an additional file, as a distribution: fine.
  const std::string types =
      Write("types.add.xml",
            "<additional><vTypeDistribution id=\"truck\"><vType id=\"t1\"/></vTypeDistribution>"
            "</additional>");
  EXPECT_NO_THROW(CheckSumoInputs(net, {{d, "d"}}, {{types, "a"}}));
  // SUMO's default types need no definition.
  const std::string defaults =
      Write("def.rou.xml",
            "<routes><trip id=\"b\" type=\"DEFAULT_BIKETYPE\" depart=\"0\" from=\"a\" "
            "to=\"b\"/><trip id=\"c\" type=\"DEFAULT_VEHTYPE\" depart=\"0\" from=\"a\" "
            "to=\"b\"/></routes>");
  EXPECT_NO_THROW(CheckSumoInputs(net, {{defaults, "d"}}, {}));
}

TEST_F(SumoInputs, RootElements) {
  const std::string net = Net();
  const std::string add = Write("old.add.xml", "<add><poly id=\"p\" shape=\"0,0 1,1\"/></add>");
  const std::string adds = Write("a.add.xml", "<additional><busStop id=\"s\" lane=\"a_0\"/></additional>");
  const std::string types = Write("types.xml", "<routes><vType id=\"x\"/></routes>");
  const SumoInputCheck c = CheckSumoInputs(net, {{adds, "d"}}, {{add, "a0"}, {types, "a1"}});
  EXPECT_EQ(c.additional_files, (std::vector<std::string>{add, types}));
  InputError e = ErrorOf([&] { CheckSumoInputs(net, {}, {{net, "sumo.additional[0]"}}); });
  EXPECT_EQ(e.field(), "sumo.additional[0]");
  EXPECT_THAT(e.what(), HasSubstr("not a SUMO additional file (root element <net>"));
  e = ErrorOf([&] { CheckSumoInputs(net, {{add, "x.sumocfg: input.route-files"}}, {}); });
  EXPECT_EQ(e.field(), "x.sumocfg: input.route-files");
  EXPECT_THAT(e.what(), HasSubstr("not a SUMO route/demand file (root element <add>"));
  e = ErrorOf([&] { CheckSumoInputs(adds, {}, {}); });
  EXPECT_THAT(e.what(), HasSubstr("not a SUMO network"));
}

TEST_F(SumoInputs, OutputsOfAdditionalFiles) {
  const std::string net = Net();
  const std::string only =
      Write("out.add.xml",
            "<additional><edgeData id=\"d\" file=\"ed.xml\"/><laneData id=\"l\" file=\"NUL\"/>"
            "</additional>");
  const std::string mixed =
      Write("det/det.add.xml",
            "<additional><inductionLoop id=\"i\" lane=\"a_0\" pos=\"5\" file=\"e1.xml\"/>"
            "<edgeData id=\"d\" file=\"/abs/ed.xml\"/></additional>");
  const SumoInputCheck c = CheckSumoInputs(net, {}, {{only, "a0"}, {mixed, "a1"}});
  EXPECT_EQ(c.additional_files, std::vector<std::string>{mixed});
  ASSERT_EQ(c.notes.size(), 2u);
  EXPECT_EQ(c.notes[0], only +
                            ": not loaded: it only defines SUMO outputs (edgeData, laneData), which SUMO "
                            "would write next to it: " +
                            dir_ + "/ed.xml");
  EXPECT_EQ(c.notes[1], mixed + ": SUMO writes " + dir_ + "/det/e1.xml, /abs/ed.xml while it runs");
}

TEST_F(SumoInputs, DrtConfigWithItsStopsAndRides) {
  // DRT.sumocfg: persons riding DRT lines between bus stops of the additional file drtstops.xml.
  const SumoConfigFile cfg = ReadSumoConfig(kGame + "DRT.sumocfg");
  EXPECT_EQ(cfg.options, (std::vector<std::string>{"--tls.all-off", "true"}));
  std::vector<InputFile> demand, additional;
  for (const auto& f : cfg.route_files) demand.push_back({f, "r"});
  for (const auto& f : cfg.additional_files) additional.push_back({f, "a"});
  const auto t0 = std::chrono::steady_clock::now();
  const SumoInputCheck c = CheckSumoInputs(cfg.net_file, demand, additional);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf("DRT: net (5.4 MB), 2 route and 2 additional files checked in %.1f ms\n", ms);
  EXPECT_EQ(c.additional_files, cfg.additional_files);
  EXPECT_TRUE(c.notes.empty());
}

}  // namespace
}  // namespace teleopsim::sumo
