#pragma once
// Path-tracking metrics (paper eq. 34): RMS of the lateral deviation of the CG from the
// reference, integrated over the distance D along the reference, per section and overall.
//   dY_RMS = sqrt( 1/(D_{i+1} - D_i) * integral_{D_i}^{D_{i+1}} dY(D)^2 dD )
// Between two samples dY is linear in D, so the integral of each piece is exact:
//   integral = dD * (y0^2 + y0 y1 + y1^2) / 3.
// Pieces where D does not advance contribute nothing (the integral is over D, not time).
// A section the run did not finish is integrated over the part covered and flagged.
#include <limits>
#include <string>
#include <vector>

namespace teleopsim::sim {

// Marks a trajectory field with no value (no leader, no signal): NaN, written as "" in CSV.
inline constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

struct TrajectorySample {
  double t_s = 0, s_m = 0, x_m = 0, y_m = 0, yaw_rad = 0, speed_mps = 0, lateral_m = 0;
  double steer_rad = 0, steer_rate_radps = 0, ay_mps2 = 0;
  // Longitudinal (safety) record, all from the true street at the sample's time:
  double ax_mps2 = 0;                   // longitudinal acceleration of the plant [m/s^2]
  double cmd_speed_mps = 0;             // speed reference the car is applying (operator's command)
  double gap_m = kNoValue;              // bumper-to-bumper gap to the leader in the path corridor [m]
  double leader_speed_mps = kNoValue;   // the leader's speed along the path [m/s]
  double ttc_s = kNoValue;              // gap / closing speed while closing on the leader [s]
  double headway_s = kNoValue;          // gap / own speed while moving [s]
  char signal_state = '-';              // state of the next signal on the route ('-': none in range)
  double signal_distance_m = kNoValue;  // front bumper to its stop line [m]
  int section = -1;                     // index into the scenario's sections, -1 outside all
};

struct SectionRange {
  std::string id, name, kind;
  double start_m = 0, end_m = 0;  // along the reference
};

struct RangeMetrics {
  double rms_lateral_m = 0;
  double max_abs_lateral_m = 0;
  double covered_m = 0;   // distance along the reference actually driven inside the range
  bool complete = false;  // covered >= 99 % of the range
};

RangeMetrics ComputeRangeMetrics(const std::vector<TrajectorySample>& samples, double from_m, double to_m);

}  // namespace teleopsim::sim
