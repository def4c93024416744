// inputs.csv read back (src/sim/input_record.h): a well-formed record round-trips its inputs
// exactly, and every malformed file is one InputError line naming the file and the field or line.
#include "src/sim/input_record.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/errors.h"

namespace teleopsim::sim {
namespace {

namespace fs = std::filesystem;

const char* kHeader =
    "# teleopsim inputs 1: scenario=paper_track mode=srpt seed=3 max_time_s=20 steer_dead_zone=0.05 "
    "steer_gain=1 "
    "steer_max_rad=0.43633231299858238 steer_rate_max_rad_s=0.17453292519943295 full_pedal_speed_mps=5.5 "
    "command_rate_hz=30 brake_decel_mps2=6\n"
    "t_us,t_s,wall_s,device,connected,end,end_reason,steer,throttle,brake,raw_axes,buttons,sent,steer_cmd_"
    "rad,"
    "speed_cmd_mps,accel_cmd_mps2,pose_x_m,pose_y_m,pose_yaw_rad,mu_cons\n";
const char* kRow0 = "0,0,0.000100,pad,1,0,,0.10000000000000001,1,0,3277 32767 0,5,0,,,,,,,\n";
const char* kRow1 = "33333,0.033333,0.034000,pad,0,1,window closed,-0.25,0.5,0.125,,0,0,,,,,,,\n";

std::string Write(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("teleopsim_input_record_" + name + ".csv");
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

TEST(InputRecord, ReadsTheHeaderAndTheRowsExactly) {
  ReplayInput r(Write("good", std::string(kHeader) + kRow0 + kRow1));
  EXPECT_EQ(r.header().scenario, "paper_track");
  EXPECT_EQ(r.header().mode, Mode::kSrpt);
  EXPECT_EQ(r.header().seed, 3u);
  EXPECT_EQ(r.header().max_time_s, 20.0);
  EXPECT_EQ(r.header().params.steer_max_rad, 0.43633231299858238);
  EXPECT_EQ(r.rows(), 2u);
  const teleop::OperatorInput a = r.Sample(0);
  EXPECT_EQ(a.steer, 0.10000000000000001);
  EXPECT_EQ(a.throttle, 1.0);
  EXPECT_TRUE(a.connected);
  EXPECT_EQ(a.raw_axes, (std::vector<int>{3277, 32767, 0}));
  EXPECT_EQ(a.buttons, 5u);
  const teleop::OperatorInput b = r.Sample(33333);
  EXPECT_EQ(b.steer, -0.25);
  EXPECT_FALSE(b.connected);
  EXPECT_TRUE(b.end);
  EXPECT_EQ(b.end_reason, "window closed");
  const teleop::OperatorInput c = r.Sample(66666);  // past the record: the session is over
  EXPECT_TRUE(c.end);
  EXPECT_EQ(c.end_reason, "end of the recorded inputs");
}

struct Bad {
  const char* name;
  std::string text;
  const char* where;  // what the message must name
};

TEST(InputRecord, MalformedFilesAreOneLineNamingTheFileAndField) {
  const std::string h(kHeader), second_line = h.substr(h.find('\n') + 1);
  const Bad cases[] = {
      {"magic", "t_us\n", "line 1"},
      {"no_scenario", "# teleopsim inputs 1: mode=srpt seed=1\n" + second_line + kRow0, "line 1: scenario"},
      {"mode", "# teleopsim inputs 1: scenario=x mode=fast seed=1\n" + second_line + kRow0, "line 1: mode"},
      {"no_seed", "# teleopsim inputs 1: scenario=x mode=srpt\n" + second_line + kRow0, "line 1: seed"},
      {"gain",
       std::string(
           "# teleopsim inputs 1: scenario=x mode=srpt seed=3 max_time_s=0 steer_dead_zone=0.05 steer_gain=7 "
           "steer_max_rad=0.4 steer_rate_max_rad_s=0.17 full_pedal_speed_mps=5.5 "
           "command_rate_hz=30 brake_decel_mps2=6\n") +
           second_line + kRow0,
       "steer_gain"},
      {"columns", h.substr(0, h.find('\n') + 1) + "t_us,t_s\n" + kRow0, "line 2"},
      {"count", h + "0,0,0.1,pad,1,0\n", "line 3"},
      {"number", h + "zero,0,0.000100,pad,1,0,,0.1,1,0,,0,0,,,,,,,\n", "line 3"},
      {"order", h + kRow1 + kRow0, "line 4: t_us"},
      {"flag", h + "0,0,0.000100,pad,2,0,,0.1,1,0,,0,0,,,,,,,\n", "line 3: connected"},
      {"range", h + "0,0,0.000100,pad,1,0,,1.5,1,0,,0,0,,,,,,,\n", "line 3"},
      {"empty", h, "line 3"},
  };
  for (const Bad& c : cases) {
    const std::string path = Write(c.name, c.text);
    try {
      ReplayInput r(path);
      ADD_FAILURE() << c.name << ": no error";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path), std::string::npos) << c.name << ": " << what;
      EXPECT_NE(what.find(c.where), std::string::npos) << c.name << ": " << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << c.name << ": " << what;
    }
  }
}

TEST(InputRecord, AMissingCommandInstantNamesTUs) {
  ReplayInput r(Write("gap", std::string(kHeader) + kRow0 + kRow1));
  r.Sample(0);
  try {
    r.Sample(50'000);  // a 20 Hz schedule's second instant
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t_us"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace teleopsim::sim
