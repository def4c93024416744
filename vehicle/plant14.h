#pragma once
// Plant14: the 14-dof vehicle body/suspension/wheel dynamics (no controllers), integrated
// with classical RK4 at a fixed step. Car (car.h) wraps it with the actuators and cruise.
//
// Degrees of freedom (14): sprung body x, y, z, roll, pitch, yaw (6); four unsprung wheel
// heights (4); four wheel spins (4). Plus 8 tyre transient-slip states (first-order
// relaxation of kappa and tan(alpha) per wheel) -> 32 first-order states, see P14State.
//
// Frames: world W (x east, y north, z up); heading frame H = W rotated by yaw (horizontal,
// x forward, y left). Planar velocities vx, vy and the tyre forces are in H. Roll phi is a
// rotation about H's x (positive: left side up), pitch theta about H's y (positive: nose
// down), small angles. Corner i sits at (x_i, y_i) = (lf, +tf/2) FL, (lf, -tf/2) FR,
// (-lr, +tr/2) RL, (-lr, -tr/2) RR from the CG.
//
// Inputs per step (PlantInput, held over the step): front steer delta(t) = delta0 +
// delta_rate * t; drive torque per wheel; brake torque per wheel; mu per contact patch and
// the wind vector (sampled once per step by the caller, like Chrono's Synchronize phase).
//
// Equations (m total mass, ms sprung, mu_i unsprung, h CG height, F_i tyre force in H):
//   m (vx' - vy r) = sum Fx_i + Fa_x            m (vy' + vx r) = sum Fy_i + Fa_y
//   Iz r'          = sum (x_i Fy_i - y_i Fx_i) + x_cp Fa_side
//   ms z''         = sum Fs_i - ms g
//   Ixx phi''      = sum y_i Fs_i + h sum Fy_i          (tyre forces act at the ground,
//   Iyy theta''    = -sum x_i Fs_i - h sum Fx_i + ms g x_s   h below the CG)
//   mu_i zu_i''    = Fz_i - Fs_i - mu_i g
//   J w_i'         = T_drive_i - R_e Fxw_i           (brake + rolling torque: see Step)
//   sigma_k k_i'   = (R_e w_i - vxw_i) - |vxw_i| k_i          (transient slip, Pacejka 7.2)
//   sigma_a s_i'   = -vyw_i - |vxw_i| s_i                     (s = tan alpha')
// with suspension extension e_i = z + y_i phi - x_i theta - zu_i,
//   Fs_i = Fs0_i - k_i (e_i - e0_i) - c_i e_i' - (anti-roll: k_arb/t^2 (d_i - d_other) )
//   Fz_i = max(0, k_t (R0 - zu_i) - c_t zu_i'),
// and the tyre force (wheel frame) = MagicFormula(Fz_i, mu_i, k_i, s_i) - low-speed damping
// c_low w(V) (vsx, vyw), limited to the friction circle mu_i Fz_i. x_s is the sprung-mass CG
// offset that makes the static loads split exactly by lf/lr with unequal unsprung masses.
// Load transfer is the result of these equations (spring/ARB/tyre forces), not a formula.
//
// Brake and rolling-resistance torques are Coulomb-like (they change sign with w). They are
// applied after the RK4 update as a projection that can stop a wheel but never reverse it:
//   w <- w - sign(w) min(|w|, (T_brake + f_r Fz R_e) dt / J),
// which holds a braked car exactly at rest (no creep, no chatter, no stiff smoothing).
#include <array>

#include "vehicle/params.h"
#include "vehicle/tyre.h"

namespace teleopsim::vehicle {

inline constexpr int kNumWheels = 4;
enum Wheel { kFL = 0, kFR, kRL, kRR };

enum P14State {
  kPx = 0,
  kPy,
  kPsi,  // world position of the CG [m], yaw [rad]
  kVx,
  kVy,
  kR,  // heading-frame velocity [m/s], yaw rate [rad/s]
  kZ,
  kVz,  // CG height [m], its rate
  kPhi,
  kPhiDot,  // roll [rad], rate
  kTheta,
  kThetaDot,                         // pitch [rad], rate
  kZu0,                              // 4 wheel-centre heights [m], kZu0 + wheel
  kVzu0 = kZu0 + kNumWheels,         // 4 wheel vertical velocities [m/s]
  kOmega0 = kVzu0 + kNumWheels,      // 4 wheel spin rates [rad/s]
  kKappa0 = kOmega0 + kNumWheels,    // 4 transient longitudinal slips [-]
  kSlipLat0 = kKappa0 + kNumWheels,  // 4 transient lateral slips tan(alpha') [-]
  kP14Size = kSlipLat0 + kNumWheels
};

using P14Vector = std::array<double, kP14Size>;

struct PlantInput {
  double steer = 0.0;                             // front road-wheel angle at the start of the step [rad]
  double steer_rate = 0.0;                        // held over the step [rad/s]
  std::array<double, kNumWheels> drive_torque{};  // [N m], positive forward
  std::array<double, kNumWheels> brake_torque{};  // [N m], magnitude >= 0
  std::array<double, kNumWheels> mu{1.0, 1.0, 1.0, 1.0};
  double wind_x = 0.0, wind_y = 0.0;  // air velocity, world frame [m/s]
};

// Forces and accelerations at one state (diagnostics, CarState.ax/ay).
struct PlantOutputs {
  double ax = 0, ay = 0;                            // heading-frame CG acceleration incl. centripetal [m/s^2]
  std::array<double, kNumWheels> fz{}, fx{}, fy{};  // tyre forces, wheel frame [N]
  double aero_fx = 0, aero_fy = 0;                  // heading frame [N]
};

class Plant14 {
 public:
  explicit Plant14(const VehicleParams& p);

  // Static equilibrium at rest (suspension and tyres preloaded), CG at (x, y), heading yaw,
  // moving at speed along the heading with the wheels rolling (slips zero).
  P14Vector Equilibrium(double x, double y, double yaw, double speed) const;

  // xdot = f(x, u) at time tau into the step (steer = u.steer + u.steer_rate * tau).
  void Derivative(const P14Vector& x, const PlantInput& u, double tau, P14Vector* xdot,
                  PlantOutputs* out = nullptr) const;

  // One RK4 step of length dt plus the brake/rolling-resistance projection.
  void Step(double dt, const PlantInput& u, P14Vector* x) const;

  // Corner position relative to the CG in H [m].
  double corner_x(int i) const { return cx_[i]; }
  double corner_y(int i) const { return cy_[i]; }
  // Kinematic longitudinal slip ratio of wheel i, (R_e w - vxw) / max(|vxw|, v_floor), with
  // front steer delta [-].
  double WheelSlip(const P14Vector& x, int i, double delta, double v_floor) const;
  // Vertical tyre force at x [N].
  double TyreLoad(const P14Vector& x, int i) const;
  double KineticEnergy(const P14Vector& x) const;
  // Elastic (springs, anti-roll bars, tyres) + gravity potential energy, zero at the static
  // equilibrium [J].
  double PotentialEnergy(const P14Vector& x) const;
  // Elastic energy stored in the tyre deflections behind the transient slips, linear-range
  // estimate sum 0.5 sigma C s^2 (force F = C s over deflection sigma s) [J].
  double TyreDeflectionEnergy(const P14Vector& x) const;
  // Effective translational mass incl. the wheels' spin inertia: m + 4 J / R_e^2 [kg].
  double EffectiveMass() const;
  const VehicleParams& params() const { return p_; }
  const MagicFormulaTyre& tyre() const { return tyre_; }

  static constexpr double kG = 9.81;  // [m/s^2], as in the paper's single-track model

 private:
  double SideForceCoeff(double angle_deg) const;

  VehicleParams p_;
  MagicFormulaTyre tyre_;
  double ms_;  // sprung mass
  double xs_;  // sprung CG offset ahead of the reference (whole-car CG) [m]
  std::array<double, kNumWheels> cx_{}, cy_{}, mu_mass_{}, k_{}, c_{}, fs0_{}, e0_{};
  std::array<double, 2> k_arb_{};         // anti-roll bar rate at the wheel [N/m], front, rear
  std::array<double, kNumWheels> zu0_{};  // static wheel-centre heights
};

}  // namespace teleopsim::vehicle
