#pragma once
// StanleyOperator: the paper's model of the human operator at the control station in the
// nodelay, delayed and smith modes (paper Section III, eq. stanley; Hoffmann et al. 2007,
// "Autonomous automobile trajectory tracking for off-road driving", the Stanley controller).
//
// Inputs:  a CG pose (x, y, yaw) [m, m, rad] and speed V [m/s] — the true state (nodelay),
//          the last received frame (delayed) or the Smith prediction (smith).
// Output:  the road-wheel steer angle command delta [rad], |delta| <= steer_max_rad.
// State:   the arc length s of the last projection, so the next projection searches only
//          [s - window, s + window] (a path that passes near itself is not mis-projected).
// Equations, with the front-axle centre p_f = p_CG + lf (cos yaw, sin yaw) projected onto the
// reference (s_f, lateral e_f positive to the left, path heading theta_p):
//   psi_e = wrap(theta_p - yaw)                 heading of the path relative to the car
//   e     = -e_f                                cross-track error, + when the car is right
//   delta = sat(psi_e + atan(k e / max(V, V_floor)), +-delta_max)
// Both terms steer back: a car left of the path (e_f > 0) gets delta < 0 (turn right); a car
// yawed left of the path (yaw > theta_p) gets delta < 0. The paper writes psi for psi_e.
// V_floor keeps the gain finite at standstill (Hoffmann et al. add a softening constant to
// V for the same reason).
#include <limits>

#include "common/units.h"
#include "teleop/messages.h"
#include "teleop/path.h"
#include "vehicle/paper_table1.h"

namespace teleopsim::teleop {

struct StanleyParams {
  double k = 0.7;                             // gain of atan(k e / V) [1/s] (paper: 0.7)
  double steer_max_rad = DegToRad(25.0);      // delta_max = 25 deg (paper eq. constraints)
  double lf_m = vehicle::paper_table1::kLfM;  // CG -> front axle [m] (paper Table I)
  // At 1 m/s an error of 1 m already asks for atan(0.7) = 35 deg, beyond delta_max, so the
  // floor changes nothing above it; below, it keeps the command finite and continuous.
  double speed_floor_mps = 1.0;
  double search_window_m = 30.0;  // projection window around the last s (ReferencePath::Project)

  // Programmer-level check of values that come from code or validated scenarios (aborts).
  void Check() const;
};

class StanleyOperator {
 public:
  // `path` must outlive the operator.
  StanleyOperator(const ReferencePath* path, StanleyParams params = {});

  // offset_m: steer along the line this far left of the path (the operator's lateral nudge
  // past a standing car, teleop/traffic_operator.h): e = offset - e_f.
  double Steer(double x, double y, double yaw, double speed, double offset_m = 0.0);
  double Steer(const StateFrame& frame, double offset_m = 0.0) {
    return Steer(frame.x, frame.y, frame.yaw, frame.speed, offset_m);
  }

  // Diagnostics of the last Steer call.
  const PathProjection& last_projection() const { return last_; }
  double last_heading_error() const { return last_psi_e_; }
  double last_cross_track_error() const { return last_e_; }
  // Forget the s hint (next call projects over the whole path).
  void Reset() { s_hint_ = std::numeric_limits<double>::quiet_NaN(); }
  const StanleyParams& params() const { return params_; }

 private:
  const ReferencePath* path_;
  StanleyParams params_;
  double s_hint_ = std::numeric_limits<double>::quiet_NaN();
  PathProjection last_;
  double last_psi_e_ = 0, last_e_ = 0;
};

}  // namespace teleopsim::teleop
