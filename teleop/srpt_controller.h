#pragma once
// SrptController: the vehicle side of successive reference-pose tracking (paper Section II-C,
// Fig. mpcScheme): runs the NMPC at 50 Hz on the undelayed local state and tracks the latest
// reference pose received over the uplink.
//
// Inputs:  OnPose(now, PoseCommand) whenever a pose arrives (world frame, with V_ref and
//          mu_cons); Update(now, CarState) every update_period_s (20 ms).
// Output:  the CarCommand returned by Update, held by the caller until the next Update:
//            steer_mode = kRate, steer_rate_radps = delta_dot_0 (first interval of the plan),
//            accel_ff_mps2 = a_0, speed_ref_mps = V_1 (the plan's speed at the next node:
//            the cruise PI closes the loop on it around the feed-forward a_0).
// State:   the last pose and its arrival time, the last applied plan and its start time, the
//          yaw rate of the previous update (for the yaw acceleration), failure counters.
//
// NMPC initial state x0 (pose reset x = y = psi = 0):
//   beta = atan2(vy, vx), yaw_rate, delta = steer, V = |v|;
//   Fy_F, Fy_R are not measured; they are estimated from the measured lateral acceleration
//   and the yaw acceleration (backward difference of the yaw rate over one update), i.e. the
//   force and moment balances of eq. (statesDot) rows 1-2 solved for the axle forces:
//     A = Fy_F cos(delta) + Fx_F sin(delta) = (m a_y l_R + I_z r_dot) / L,
//     Fy_R = (m a_y l_F - I_z r_dot) / L,  Fy_F = (A - Fx_F sin(delta)) / cos(delta),
//   with Fx_F from eq. (Fxf) at a = 0. This reflects what the real car's tyres do now
//   (including disturbances such as side wind, which the model attributes to the tyres),
//   rather than the previous prediction, which would drift from the plant open-loop.
// Low speed: below low_speed_mps (1 m/s) the NMPC is not called. The low-speed law holds the
//   car at rest while the pose's V_ref is ~0 (cruise hold) and otherwise starts it on the
//   cruise PI towards V_ref, steering at rate gain (delta_pp - delta) (clamped to the steer
//   rate limit) towards the pure-pursuit angle of the pose, delta_pp = atan(2 L y_t / d^2)
//   with (x_t, y_t) the pose in the vehicle frame and d its distance. The NMPC takes over,
//   cold-started, once V >= low_speed_mps.
// Fallback: a solve that fails (status not converged/acceptable) or exceeds time_budget_ms
//   is not applied; the previous usable plan, shifted by the time elapsed since it was
//   computed, supplies (delta_dot, a, V) instead. After max_consecutive_failures such updates,
//   when the plan is exhausted, or when no pose has arrived for pose_timeout_s (or none ever
//   arrived pose_timeout_s after the first update), the command is brake_to_stop = true.
//   Driving resumes with the next successful solve on a fresh pose.
#include <array>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/sim_time.h"
#include "teleop/messages.h"
#include "teleop/nmpc.h"
#include "teleop/srpt_defaults.h"
#include "vehicle/car.h"
#include "vehicle/single_track.h"

namespace teleopsim::teleop {

struct SrptConfig {
  double update_period_s = kNmpcPeriodS;  // NMPC rate 50 Hz (paper)
  double time_budget_ms = 20.0;           // a slower solve is not applied (0 = wall time ignored)
  int max_consecutive_failures = 10;      // 0.2 s on the fallback plan, then a safe stop
  double pose_timeout_s = 1.0;            // no pose for this long -> safe stop
  std::string record_path;                // NmpcProblem JSON lines for `bench nmpc` ("" = off)
  // Stopping and starting (docs/nmpc.md): below this speed the NMPC is not called (the
  // single-track slip angles are singular at V = 0); the low-speed law below drives instead.
  double low_speed_mps = 1.0;
  double low_speed_steer_gain = 2.0;  // [1/s] steer rate = gain (delta_pp - delta), rate-limited
  // Throws teleopsim::InputError("srpt", field, message).
  void Validate() const;
};

// Counters and the solve-time distribution of one run (summary.json "nmpc" block).
struct NmpcStats {
  int solves = 0;             // NMPC solves attempted (Ipopt called or data rejected)
  int failures = 0;           // solves whose status was not usable
  int over_budget = 0;        // usable solves rejected for exceeding time_budget_ms
  int fallbacks = 0;          // updates that applied the shifted previous plan
  int safe_stops = 0;         // transitions into brake_to_stop
  int low_speed_updates = 0;  // updates below low_speed_mps (low-speed law, no solve)
  long total_iterations = 0;
  std::array<int, 6> status_counts{};  // indexed by SolveStatus
  std::vector<double> solve_ms;        // wall time of every solve

  double MeanMs() const;
  double PercentileMs(double q) const;  // q in [0, 100], nearest rank; 0 with no solves
  double MaxMs() const;
  double MeanIterations() const;
};

class SrptController {
 public:
  SrptController(const vehicle::SingleTrackParams& params, const NmpcConfig& nmpc_config,
                 const SrptConfig& config);
  ~SrptController();

  void OnPose(SimTime now, const PoseCommand& pose);
  vehicle::CarCommand Update(SimTime now, const vehicle::CarState& s);
  const NmpcStats& Stats() const { return stats_; }
  double UpdatePeriodS() const { return config_.update_period_s; }
  // The last NMPC result (for plots and diagnostics); empty before the first solve.
  const NmpcResult& LastResult() const { return last_result_; }
  // "riccati" or "mumps": who solved Ipopt's KKT systems (Nmpc::uses_riccati_kkt).
  const char* KktSolverName() const {
    return ChoiceName(kKktSolverNames, nmpc_.uses_riccati_kkt() ? KktSolver::kRiccati : KktSolver::kMumps);
  }
  // Builds the NMPC problem for state s and the current pose (exposed for tests).
  NmpcProblem MakeProblem(const vehicle::CarState& s, double yaw_accel) const;

 private:
  vehicle::CarCommand SafeStop();
  vehicle::CarCommand FromPlan(SimTime now);

  vehicle::SingleTrackParams params_;
  SrptConfig config_;
  Nmpc nmpc_;
  double steer_max_rad_, steer_rate_max_radps_;  // the NMPC's bounds, for the low-speed law
  NmpcStats stats_;
  NmpcResult last_result_;
  std::optional<PoseCommand> pose_;
  SimTime pose_time_ = 0;
  bool pose_fresh_ = false;  // a pose arrived since the last safe stop
  std::optional<SimTime> first_update_;
  std::optional<double> prev_yaw_rate_;
  SimTime prev_update_ = 0;
  NmpcResult plan_;  // last usable plan
  SimTime plan_time_ = 0;
  bool have_plan_ = false;
  int consecutive_failures_ = 0;
  bool stopping_ = false;
  std::unique_ptr<std::ofstream> recorder_;
  bool reset_since_record_ = false;  // the next record is marked "reset" (its solve starts cold)
};

}  // namespace teleopsim::teleop
