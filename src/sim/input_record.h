#pragma once
// inputs.csv: what a person did at the station, one row per command instant (`drive` writes
// it; `run --replay-inputs` reads it back and drives the same loop from it). docs/results.md,
// "inputs.csv".
//
//   # teleopsim inputs 1: scenario=paper_track mode=srpt seed=1 max_time_s=0 steer_dead_zone=0.05
//   steer_gain=1 ... #   (the scenario, the run's time limit and the HumanInputParams the station shaped
//   with, so a replay #   ends and shapes the same way)
//   t_us,t_s,wall_s,device,connected,end,end_reason,steer,throttle,brake,raw_axes,buttons,
//   sent,steer_cmd_rad,speed_cmd_mps,accel_cmd_mps2,pose_x_m,pose_y_m,pose_yaw_rad,mu_cons
//
// t_us is the command instant on the loop's integer clock; steer, throttle and brake are the
// device-independent input (teleop::OperatorInput) written to round trip exactly (%.17g):
// a replay's commands, trajectory and metrics are the drive's, byte for byte. wall_s,
// device, raw_axes (SDL's int16 axes, space separated) and buttons (bit mask) are the record
// of the device and are passed through by a replay; sent is 1 when a message went out.
#include <string>
#include <vector>

#include "common/choices.h"
#include "teleop/human_station.h"

namespace teleopsim::sim {

struct InputsHeader {
  std::string scenario;  // the scenario's name, blanks as '_' (a replay on another is refused)
  Mode mode = Mode::kNoDelay;
  std::uint64_t seed = 0;
  double max_time_s = 0;  // the drive's time limit (drive --duration-s; 0: the scenario's own)
  teleop::HumanInputParams params;
};

// Writes the station's record; throws InputError(path) when the file cannot be written.
// ScenarioToken: the scenario's name as the header holds it (blanks and '=' as '_').
std::string ScenarioToken(const std::string& name);
void WriteInputsCsv(const teleop::HumanStation& station, const std::string& scenario, Mode mode,
                    std::uint64_t seed, double max_time_s, const std::string& path);

// A recorded session as an input source: Sample(now) returns the row at t_us == now. A row
// missing at a command instant (another command rate, or a scenario whose run differs) throws
// InputError(path, "t_us"); after the last row the session is over (end, "end of the
// recorded inputs").
class ReplayInput final : public teleop::OperatorInputSource {
 public:
  explicit ReplayInput(const std::string& path);  // InputError(path, field) on a bad file
  const InputsHeader& header() const { return header_; }
  std::size_t rows() const { return rows_.size(); }
  teleop::OperatorInput Sample(SimTime now) override;

 private:
  std::string path_;
  InputsHeader header_;
  std::vector<std::pair<SimTime, teleop::OperatorInput>> rows_;
  std::size_t next_ = 0;
};

}  // namespace teleopsim::sim
