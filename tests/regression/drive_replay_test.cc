// A person at the station, recorded and replayed (issue 15; teleop/human_station.h,
// src/sim/input_record.h): a scripted person drives the paper track's straight start in each
// mode through RunMode, with the device unplugged over [3, 6) s and the session ended at 9 s;
// inputs.csv is written, read back by ReplayInput and replayed: the trajectory is identical
// sample for sample and the metrics equal, and inputs.csv comes out byte for byte. The faults
// are asserted as measured: unplugged, the steer modes hold the last command (speed kept),
// srpt's vehicle side stops on its pose timeout (1 s) and starts again on replug.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "common/errors.h"
#include "common/units.h"
#include "src/sim/input_record.h"
#include "src/sim/results.h"
#include "src/sim/scenario.h"
#include "src/sim/simulation.h"

namespace teleopsim::sim {
namespace {

namespace fs = std::filesystem;

// The person: full pedal, a slow weave of +-0.08 of the travel, the device out over
// [3.0, 6.0) s, the window closed at 9 s.
class ScriptedPerson final : public teleop::OperatorInputSource {
 public:
  teleop::OperatorInput Sample(SimTime now) override {
    const double t = ToSeconds(now);
    teleop::OperatorInput in;
    in.device = "scripted person";
    in.wall_s = t;
    in.steer = 0.08 * std::sin(0.8 * t);
    in.throttle = 1.0;
    in.connected = !(t >= 3.0 && t < 6.0);
    in.raw_axes = {static_cast<int>(std::lround(in.steer * 32767)), 32767, 0};
    if (t >= 9.0) {
      in.end = true;
      in.end_reason = "window closed";
    }
    return in;
  }
};

std::string ReadFile(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

double SpeedAt(const RunResult& r, double t_s) {
  for (const auto& q : r.trajectory)
    if (q.t_s >= t_s - 1e-9) return q.speed_mps;
  return -1;
}

class DriveReplay : public ::testing::TestWithParam<Mode> {};

TEST_P(DriveReplay, ReplayReproducesTheDriveAndItsFaults) {
  const Mode mode = GetParam();
  Scenario sc = LoadScenario(std::string(TELEOPSIM_SOURCE_DIR) + "/scenarios/paper_track.yaml");
  const World world = BuildWorld(sc);
  const fs::path dir = fs::temp_directory_path() / ("teleopsim_drive_replay_" + std::string(ModeName(mode)));
  fs::create_directories(dir);

  ScriptedPerson person;
  RunOptions opt;
  opt.quiet = true;
  opt.human_input = &person;
  opt.after_human_station = [&](const teleop::HumanStation& st) {
    WriteInputsCsv(st, sc.name, mode, sc.seed, sc.max_time_s, (dir / "inputs.csv").string());
  };
  const RunResult drive = RunMode(world, mode, opt);
  EXPECT_EQ(drive.outcome, Outcome::kInterrupted);
  EXPECT_NEAR(drive.sim_s, 9.0, 0.034);  // the first command instant at or after 9 s (30 Hz)
  int unplugged = 0, replugged = 0, interrupted = 0;
  for (const auto& e : drive.events) {
    unplugged += e.kind == "device_unplugged" && std::abs(e.t_s - 3.0) < 0.034;
    replugged += e.kind == "device_replugged" && std::abs(e.t_s - 6.0) < 0.034;
    interrupted += e.kind == "interrupted" && e.detail == "window closed";
  }
  EXPECT_EQ(unplugged, 1);
  EXPECT_EQ(replugged, 1);
  EXPECT_EQ(interrupted, 1);
  // Unplugged: the steer modes hold the mode's V_ref (20 km/h, delayed 12 km/h; within the
  // cruise PI's ripple). srpt's NMPC keeps tracking the last pose it received (sent at 2.97 s,
  // ~7 m ahead of the delayed car) and comes to a stop at it, and its vehicle side brakes to a
  // stop once no pose has arrived for its pose timeout (1 s); it drives again after the replug
  // (measured: 4.78 m/s at 4.0 s, standstill before 6.1 s, 2.53 m/s at 8.9 s, 2.9 s after the
  // replug).
  const double v_ref = KmhToMps(sc.SpeedKmh(mode));
  double v_min = 1e9;
  for (const auto& q : drive.trajectory)
    if (q.t_s >= 3.0 && q.t_s < 6.1) v_min = std::min(v_min, q.speed_mps);
  const double v_after = SpeedAt(drive, 8.9);
  std::printf("%s: unplugged min speed %.3f m/s, at 4.0 s %.3f, after replug (8.9 s) %.3f m/s\n",
              ModeName(mode), v_min, SpeedAt(drive, 4.0), v_after);
  if (mode == Mode::kSrpt) {
    EXPECT_LT(v_min, 0.05) << "srpt's vehicle side should stop on its pose timeout";
    EXPECT_GT(SpeedAt(drive, 3.3), 0.95 * v_ref) << "no stop just after the unplug";
    EXPECT_GT(v_after, 0.3 * v_ref) << "srpt should drive off again after the replug";
  } else {
    EXPECT_NEAR(v_min, v_ref, 0.05 * v_ref);
  }

  ReplayInput replay((dir / "inputs.csv").string());
  EXPECT_EQ(replay.header().mode, mode);
  RunOptions ro;
  ro.quiet = true;
  ro.human_input = &replay;
  ro.human_params = replay.header().params;
  ro.after_human_station = [&](const teleop::HumanStation& st) {
    WriteInputsCsv(st, sc.name, mode, sc.seed, sc.max_time_s, (dir / "inputs_replayed.csv").string());
  };
  const RunResult again = RunMode(world, mode, ro);
  EXPECT_EQ(again.outcome, drive.outcome);
  ASSERT_EQ(again.trajectory.size(), drive.trajectory.size());
  for (std::size_t i = 0; i < drive.trajectory.size(); ++i) {
    const auto &a = drive.trajectory[i], &b = again.trajectory[i];
    ASSERT_EQ(a.x_m, b.x_m) << "sample " << i;  // exactly: same inputs, same loop
    ASSERT_EQ(a.y_m, b.y_m) << "sample " << i;
    ASSERT_EQ(a.speed_mps, b.speed_mps) << "sample " << i;
    ASSERT_EQ(a.steer_rad, b.steer_rad) << "sample " << i;
  }
  EXPECT_EQ(again.overall.rms_lateral_m, drive.overall.rms_lateral_m);
  EXPECT_EQ(again.events.size(), drive.events.size());
  EXPECT_EQ(ReadFile(dir / "inputs_replayed.csv"), ReadFile(dir / "inputs.csv"));
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(AllModes, DriveReplay,
                         ::testing::Values(Mode::kNoDelay, Mode::kDelayed, Mode::kSmith, Mode::kSrpt),
                         [](const ::testing::TestParamInfo<Mode>& p) {
                           return std::string(ModeName(p.param));
                         });

TEST(DriveReplayErrors, ARecordOfAnotherCommandRateIsOneLineNamingTheColumn) {
  Scenario sc = LoadScenario(std::string(TELEOPSIM_SOURCE_DIR) + "/scenarios/paper_track.yaml");
  sc.end_m = 40;
  const World world = BuildWorld(sc);
  const fs::path dir = fs::temp_directory_path() / "teleopsim_drive_replay_rate";
  fs::create_directories(dir);
  ScriptedPerson person;
  RunOptions opt;
  opt.quiet = true;
  opt.human_input = &person;
  opt.after_human_station = [&](const teleop::HumanStation& st) {
    WriteInputsCsv(st, sc.name, Mode::kNoDelay, sc.seed, sc.max_time_s, (dir / "inputs.csv").string());
  };
  RunMode(world, Mode::kNoDelay, opt);
  Scenario other = sc;
  other.link.command_rate_hz = 20;  // instants 0, 50 ms, ...: the recorded 33.3 ms is missing
  const World world20 = BuildWorld(other);
  ReplayInput replay((dir / "inputs.csv").string());
  RunOptions ro;
  ro.quiet = true;
  ro.human_input = &replay;
  ro.human_params = replay.header().params;
  try {
    RunMode(world20, Mode::kNoDelay, ro);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("t_us"), std::string::npos) << what;
    EXPECT_NE(what.find("inputs.csv"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace teleopsim::sim
