#pragma once
// LookAheadPoseSelector: the "human" of the srpt mode at the control station (paper Section
// III: "a simple look-ahead pose selector, which receives delayed pose and vehicle speed ...
// selects and transmits the look ahead pose corresponding to [tau2 + tau1 + dt_Horizon]
// seconds ahead of the delayed pose"; Section II-C for the scheme).
//
// Inputs:  the latest downlink frame (delayed CG pose and speed, capture time t_c), the
//          station time `now`, the reference speed V_ref and the conservative friction
//          mu_cons the operator assigns for the current section.
// Output:  a PoseCommand {send_time = now, x, y, yaw, speed_ref_mps = V_ref, mu_cons}: the
//          pose on the reference path the NMPC should reach at the end of its horizon.
// State:   the arc length of the last projection (s hint, so the projection stays local).
// Equations:
//   tau2 = now - t_c  (known from the frame's stamp, >= 0),  tau1 known constant
//   s_d  = arc length of the projection of the delayed CG position onto the path
//   L    = max(V (tau2 + tau1 + T_horizon), L_min)
//          V = the received speed (paper: "delayed pose and speed"), or V_ref if configured
//   s*   = min(s_d + L, path length);  (x, y) = path(s*),  yaw = path heading at s*
// L_min (3 m, about the wheelbase 3.02 m) keeps the target ahead of the car at standstill
// and low speed, where V (tau2 + tau1 + T) would put it under the car and the terminal
// spline of the NMPC would degenerate. The heading is the path's unwrapped heading (it may
// lie outside (-pi, pi]; the NMPC works with differences).
#include <limits>

#include "common/sim_time.h"
#include "teleop/messages.h"
#include "teleop/path.h"

namespace teleopsim::teleop {

struct PoseSelectorConfig {
  enum class SpeedSource { kReceived, kReference };
  SimTime tau1 = 60'000;         // known uplink delay [us] (paper: 60 ms)
  double horizon_s = 1.0;        // dt_Horizon, the NMPC prediction horizon (paper: 1 s)
  double min_lookahead_m = 3.0;  // L_min [m]
  SpeedSource speed_source = SpeedSource::kReceived;
  double search_window_m = 30.0;  // projection window around the last s [m]
  void Check() const;             // programmer check (aborts)
};

class LookAheadPoseSelector {
 public:
  // `path` must outlive the selector.
  LookAheadPoseSelector(const ReferencePath* path, PoseSelectorConfig config = {});

  PoseCommand Select(const StateFrame& delayed, SimTime now, double v_ref_mps, double mu_cons) {
    return SelectFrom(Locate(delayed), delayed, now, v_ref_mps, mu_cons);
  }
  // The two halves of Select, for a caller that needs s_d first (the srpt station looks up
  // mu_cons of the section there): Locate projects the delayed CG (and keeps the s hint),
  // SelectFrom places the target from that projection.
  PathProjection Locate(const StateFrame& delayed);
  PoseCommand SelectFrom(const PathProjection& delayed_projection, const StateFrame& delayed, SimTime now,
                         double v_ref_mps, double mu_cons);

  // Diagnostics of the last Select.
  double last_projection_s() const { return s_hint_; }
  double last_lookahead_m() const { return last_lookahead_; }
  double last_target_s() const { return last_target_s_; }
  bool at_path_end() const { return at_end_; }  // s* was clamped to the path length
  void Reset() { s_hint_ = std::numeric_limits<double>::quiet_NaN(); }

 private:
  const ReferencePath* path_;
  PoseSelectorConfig config_;
  double s_hint_ = std::numeric_limits<double>::quiet_NaN();
  double last_lookahead_ = 0, last_target_s_ = 0;
  bool at_end_ = false;
};

}  // namespace teleopsim::teleop
