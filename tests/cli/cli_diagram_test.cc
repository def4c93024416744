// `teleopsim run --print-diagram`: the mode factory's wiring as the binary prints it, on the
// shipped paper track. Each expectation is a choice the factory makes (src/sim/modes.h):
// nodelay is Stanley behind zero-delay link directions, srpt the pose selector behind the
// scenario's 4G link with an NMPC update every 20 ms; and nothing is run.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kSource = TELEOPSIM_SOURCE_DIR;
const std::string kBinary = std::string(TELEOPSIM_BINARY_DIR) + "/teleopsim";

TEST(CliDiagram, PrintsEachModesBlocksLinksAndScheduleAndRunsNothing) {
  const fs::path dir = fs::temp_directory_path() / ("teleopsim_cli_diagram_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string cmd = "timeout 60 " + kBinary + " run --scenario " + kSource +
                          "/scenarios/paper_track.yaml --mode nodelay,srpt --print-diagram --quiet --out " +
                          (dir / "out").string() + " >" + (dir / "stdout").string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  std::ifstream in(dir / "stdout");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string out = ss.str();
  const std::size_t srpt_at = out.find("srpt at 20 km/h");
  ASSERT_NE(srpt_at, std::string::npos) << out;
  const std::string nodelay = out.substr(0, srpt_at), srpt = out.substr(srpt_at);
  EXPECT_THAT(nodelay, HasSubstr("nodelay at 20 km/h"));
  EXPECT_THAT(nodelay, HasSubstr("StanleyStation"));
  EXPECT_THAT(nodelay, HasSubstr("StateFrame -> StateFrame: zero delay (ideal)"));
  EXPECT_THAT(nodelay, HasSubstr("SteerVehicleSide"));
  EXPECT_THAT(nodelay, HasSubstr("vehicle update   none"));
  EXPECT_THAT(srpt, HasSubstr("PoseSelectorStation"));
  EXPECT_THAT(srpt, HasSubstr("StateFrame -> StateFrame: GEV(xi 0.29, mu 200 ms, sigma 9 ms)"));
  EXPECT_THAT(srpt, HasSubstr("UplinkMessage -> UplinkMessage: constant 60 ms"));
  EXPECT_THAT(srpt, HasSubstr("SrptVehicleSide"));
  EXPECT_THAT(srpt, HasSubstr("vehicle update   every 20 ms (50 Hz)"));
  EXPECT_THAT(srpt, Not(HasSubstr("zero delay")));
  // Nothing ran: no results were written.
  EXPECT_FALSE(fs::exists(dir / "out" / "summary.json"));
  fs::remove_all(dir);
}

}  // namespace
