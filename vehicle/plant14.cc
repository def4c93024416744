// Plant14: equations in plant14.h; the integration/stability argument in docs/vehicle.md.
#include "vehicle/plant14.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/units.h"

namespace teleopsim::vehicle {
namespace {

// Transient slips are bounded: beyond |kappa| = 1.5 (locked/spinning) or |tan a| = 1.5
// (56 deg) the Magic Formula is flat and further growth would only store a wind-up that
// must unwind before the force changes sign.
constexpr double kKappaMax = 1.5;
constexpr double kSlipLatMax = 1.5;

// Rate of a state bounded to |s| <= lim: stop integrating outward at the bound.
inline double BoundedRate(double s, double rate, double lim) {
  if ((s >= lim && rate > 0.0) || (s <= -lim && rate < 0.0)) return 0.0;
  return rate;
}

}  // namespace

Plant14::Plant14(const VehicleParams& p) : p_(p), tyre_(p) {
  const double tf = p.track_front_m, tr = p.track_rear_m;
  cx_ = {p.lf_m, p.lf_m, -p.lr_m, -p.lr_m};
  cy_ = {0.5 * tf, -0.5 * tf, 0.5 * tr, -0.5 * tr};
  mu_mass_ = {p.unsprung_mass_front_kg, p.unsprung_mass_front_kg, p.unsprung_mass_rear_kg,
              p.unsprung_mass_rear_kg};
  k_ = {p.spring_rate_front_n_per_m, p.spring_rate_front_n_per_m, p.spring_rate_rear_n_per_m,
        p.spring_rate_rear_n_per_m};
  c_ = {p.damper_front_ns_per_m, p.damper_front_ns_per_m, p.damper_rear_ns_per_m, p.damper_rear_ns_per_m};
  // Anti-roll bar: roll stiffness K = k_arb t^2 (force k_arb (d_L - d_R) at each wheel).
  k_arb_ = {p.arb_front_nm_per_rad / (tf * tf), p.arb_rear_nm_per_rad / (tr * tr)};

  const double m = p.mass_kg, L = p.lf_m + p.lr_m;
  double mu_sum = 0.0, mu_moment = 0.0;
  for (int i = 0; i < kNumWheels; ++i) {
    mu_sum += mu_mass_[i];
    mu_moment += mu_mass_[i] * cx_[i];
  }
  ms_ = m - mu_sum;
  // Whole-car CG at the reference point: ms xs + sum mu_i x_i = 0.
  xs_ = -mu_moment / ms_;
  // Static tyre loads split by lf/lr (the CG definition); spring preloads carry the rest.
  for (int i = 0; i < kNumWheels; ++i) {
    const double axle_share = (i < 2 ? p.lr_m : p.lf_m) / L;
    const double fz0 = 0.5 * m * kG * axle_share;
    fs0_[i] = fz0 - mu_mass_[i] * kG;
    zu0_[i] = p.tyre_unloaded_radius_m - fz0 / p.tyre_vertical_stiffness_n_per_m;
    e0_[i] = p.cg_height_m - zu0_[i];
  }
}

double Plant14::EffectiveMass() const {
  const double r = p_.tyre_rolling_radius_m;
  return p_.mass_kg + kNumWheels * p_.wheel_inertia_kgm2 / (r * r);
}

P14Vector Plant14::Equilibrium(double x, double y, double yaw, double speed) const {
  P14Vector s{};
  s[kPx] = x;
  s[kPy] = y;
  s[kPsi] = yaw;
  s[kVx] = speed;
  s[kZ] = p_.cg_height_m;
  for (int i = 0; i < kNumWheels; ++i) {
    s[kZu0 + i] = zu0_[i];
    s[kOmega0 + i] = speed / p_.tyre_rolling_radius_m;
  }
  return s;
}

double Plant14::WheelSlip(const P14Vector& x, int i, double delta, double v_floor) const {
  const double vxi = x[kVx] - x[kR] * cy_[i] - p_.cg_height_m * x[kThetaDot];
  const double vyi = x[kVy] + x[kR] * cx_[i] + p_.cg_height_m * x[kPhiDot];
  const double vxw = i < 2 ? std::cos(delta) * vxi + std::sin(delta) * vyi : vxi;
  return (p_.tyre_rolling_radius_m * x[kOmega0 + i] - vxw) / std::max(std::abs(vxw), v_floor);
}

double Plant14::TyreLoad(const P14Vector& x, int i) const {
  const double defl = p_.tyre_unloaded_radius_m - x[kZu0 + i];
  if (defl <= 0.0) return 0.0;
  return std::max(
      0.0, p_.tyre_vertical_stiffness_n_per_m * defl - p_.tyre_vertical_damping_ns_per_m * x[kVzu0 + i]);
}

double Plant14::SideForceCoeff(double angle_deg) const {
  const auto& a = p_.side_force_table_deg;
  const auto& c = p_.side_force_table_coeff;
  if (angle_deg <= a.front()) return c.front();
  for (std::size_t k = 1; k < a.size(); ++k) {
    if (angle_deg <= a[k]) {
      const double t = (angle_deg - a[k - 1]) / (a[k] - a[k - 1]);
      return c[k - 1] + t * (c[k] - c[k - 1]);
    }
  }
  return c.back();
}

void Plant14::Derivative(const P14Vector& x, const PlantInput& u, double tau, P14Vector* xdot,
                         PlantOutputs* out) const {
  P14Vector& xd = *xdot;
  const double vx = x[kVx], vy = x[kVy], r = x[kR];
  const double cpsi = std::cos(x[kPsi]), spsi = std::sin(x[kPsi]);
  xd[kPx] = cpsi * vx - spsi * vy;
  xd[kPy] = spsi * vx + cpsi * vy;
  xd[kPsi] = r;

  const double delta = u.steer + u.steer_rate * tau;
  const double cd = std::cos(delta), sd = std::sin(delta);
  const double h = p_.cg_height_m;
  const double p = x[kPhiDot], q = x[kThetaDot];
  const double re = p_.tyre_rolling_radius_m;
  const double inv_j = 1.0 / p_.wheel_inertia_kgm2;

  // Suspension: extension e_i and its rate; spring/damper force on the body Fs_i (up +).
  std::array<double, kNumWheels> e{}, fs{};
  for (int i = 0; i < kNumWheels; ++i) {
    e[i] = x[kZ] + cy_[i] * x[kPhi] - cx_[i] * x[kTheta] - x[kZu0 + i] - e0_[i];
    const double ed = x[kVz] + cy_[i] * p - cx_[i] * q - x[kVzu0 + i];
    fs[i] = fs0_[i] - k_[i] * e[i] - c_[i] * ed;
  }
  for (int a = 0; a < 2; ++a) {
    const int left = 2 * a, right = 2 * a + 1;
    const double f = k_arb_[a] * (e[left] - e[right]);
    fs[left] -= f;
    fs[right] += f;
  }

  double sum_fx = 0.0, sum_fy = 0.0, mz = 0.0, sum_fs = 0.0, mx_s = 0.0, my_s = 0.0;
  for (int i = 0; i < kNumWheels; ++i) {
    const double fz = TyreLoad(x, i);
    // Contact-patch velocity in H (rigid body: yaw, and roll/pitch about the CG h above).
    const double vxi = vx - r * cy_[i] - h * q;
    const double vyi = vy + r * cx_[i] + h * p;
    const bool front = i < 2;
    const double vxw = front ? cd * vxi + sd * vyi : vxi;
    const double vyw = front ? -sd * vxi + cd * vyi : vyi;
    const double omega = x[kOmega0 + i];
    const double kappa = x[kKappa0 + i];
    const double slat = x[kSlipLat0 + i];
    const double mu = u.mu[i];

    TyreForce f = tyre_.Forces(fz, mu, kappa, slat);
    const double speed = std::abs(vxw);
    const double vsx = vxw - re * omega;  // longitudinal slip velocity
    if (speed < p_.tyre_low_speed_mps && fz > 0.0) {
      // Low-speed damping (Pacejka sec. 8.6): the relaxation terms |V| s / sigma vanish at
      // rest, leaving the tyre deflection an undamped spring; this damping replaces them and
      // fades out smoothly (raised cosine) by tyre_low_speed_mps. Scaled with the load so a
      // wheel in the air has none.
      const double w = 0.5 * (1.0 + std::cos(std::numbers::pi * speed / p_.tyre_low_speed_mps)) * fz /
                       p_.tyre_nominal_load_n;
      f.fx -= w * p_.tyre_low_speed_damping_long_ns_per_m * vsx;
      f.fy -= w * p_.tyre_low_speed_damping_lat_ns_per_m * vyw;
    }
    MagicFormulaTyre::LimitToCircle(std::max(mu, MagicFormulaTyre::kMinMu) * fz, &f.fx, &f.fy);

    xd[kOmega0 + i] = (u.drive_torque[i] - re * f.fx) * inv_j;
    xd[kKappa0 + i] =
        BoundedRate(kappa, (-vsx - speed * kappa) / p_.tyre_relaxation_longitudinal_m, kKappaMax);
    xd[kSlipLat0 + i] = BoundedRate(slat, (-vyw - speed * slat) / p_.tyre_relaxation_lateral_m, kSlipLatMax);

    const double fxh = front ? cd * f.fx - sd * f.fy : f.fx;
    const double fyh = front ? sd * f.fx + cd * f.fy : f.fy;
    sum_fx += fxh;
    sum_fy += fyh;
    mz += cx_[i] * fyh - cy_[i] * fxh;

    xd[kZu0 + i] = x[kVzu0 + i];
    xd[kVzu0 + i] = (fz - fs[i]) / mu_mass_[i] - kG;
    sum_fs += fs[i];
    mx_s += cy_[i] * fs[i];
    my_s -= cx_[i] * fs[i];
    if (out) {
      out->fz[i] = fz;
      out->fx[i] = f.fx;
      out->fy[i] = f.fy;
    }
  }

  // Aerodynamics on the velocity relative to the air, in H.
  const double wxh = cpsi * u.wind_x + spsi * u.wind_y;
  const double wyh = -spsi * u.wind_x + cpsi * u.wind_y;
  const double vax = vx - wxh, vay = vy - wyh;
  const double va2 = vax * vax + vay * vay;
  const double va = std::sqrt(va2);
  double fax = -p_.aero_drag_n_per_mps2 * va * vax;
  double fay = -p_.aero_drag_n_per_mps2 * va * vay;
  if (va2 > 1e-12) {
    const double angle_deg = RadToDeg(std::atan2(std::abs(vay), vax));
    const double side = 0.5 * p_.air_density_kgpm3 * p_.side_area_m2 * SideForceCoeff(angle_deg) * va2;
    const double side_y = vay > 0.0 ? -side : side;  // pushes the car with the wind
    fay += side_y;
    mz += p_.cp_ahead_of_cg_m * side_y;
  }

  const double m = p_.mass_kg;
  const double ax = (sum_fx + fax) / m, ay = (sum_fy + fay) / m;
  xd[kVx] = ax + vy * r;
  xd[kVy] = ay - vx * r;
  xd[kR] = mz / p_.yaw_inertia_kgm2;
  xd[kZ] = x[kVz];
  xd[kVz] = sum_fs / ms_ - kG;
  xd[kPhi] = p;
  xd[kPhiDot] = (mx_s + h * sum_fy) / p_.roll_inertia_kgm2;
  xd[kTheta] = q;
  xd[kThetaDot] = (my_s - h * sum_fx + ms_ * kG * xs_) / p_.pitch_inertia_kgm2;
  if (out) {
    out->ax = ax;
    out->ay = ay;
    out->aero_fx = fax;
    out->aero_fy = fay;
  }
}

void Plant14::Step(double dt, const PlantInput& u, P14Vector* xp) const {
  P14Vector& x = *xp;
  P14Vector k1, k2, k3, k4, tmp;
  Derivative(x, u, 0.0, &k1);
  for (int j = 0; j < kP14Size; ++j) tmp[j] = x[j] + 0.5 * dt * k1[j];
  Derivative(tmp, u, 0.5 * dt, &k2);
  for (int j = 0; j < kP14Size; ++j) tmp[j] = x[j] + 0.5 * dt * k2[j];
  Derivative(tmp, u, 0.5 * dt, &k3);
  for (int j = 0; j < kP14Size; ++j) tmp[j] = x[j] + dt * k3[j];
  Derivative(tmp, u, dt, &k4);
  for (int j = 0; j < kP14Size; ++j) {
    x[j] += dt / 6.0 * (k1[j] + 2.0 * (k2[j] + k3[j]) + k4[j]);
  }
  // Coulomb-like torques (brake, rolling resistance) as a projection: they remove up to
  // T dt / J of spin per step and stop the wheel rather than reverse it.
  const double re = p_.tyre_rolling_radius_m;
  for (int i = 0; i < kNumWheels; ++i) {
    const double t_fric = std::max(0.0, u.brake_torque[i]) + p_.rolling_resistance * TyreLoad(x, i) * re;
    const double dw = t_fric * dt / p_.wheel_inertia_kgm2;
    double& w = x[kOmega0 + i];
    w = std::abs(w) <= dw ? 0.0 : w - std::copysign(dw, w);
  }
}

double Plant14::TyreDeflectionEnergy(const P14Vector& x) const {
  double e = 0.0;
  for (int i = 0; i < kNumWheels; ++i) {
    const double fz = TyreLoad(x, i);
    const double k = x[kKappa0 + i], s = x[kSlipLat0 + i];
    e += 0.5 * p_.tyre_relaxation_longitudinal_m * tyre_.SlipStiffness(fz) * k * k +
         0.5 * p_.tyre_relaxation_lateral_m * tyre_.CorneringStiffness(fz) * s * s;
  }
  return e;
}

double Plant14::KineticEnergy(const P14Vector& x) const {
  double ke = 0.5 * p_.mass_kg * (x[kVx] * x[kVx] + x[kVy] * x[kVy]) +
              0.5 * p_.yaw_inertia_kgm2 * x[kR] * x[kR] + 0.5 * ms_ * x[kVz] * x[kVz] +
              0.5 * p_.roll_inertia_kgm2 * x[kPhiDot] * x[kPhiDot] +
              0.5 * p_.pitch_inertia_kgm2 * x[kThetaDot] * x[kThetaDot];
  for (int i = 0; i < kNumWheels; ++i) {
    ke += 0.5 * mu_mass_[i] * x[kVzu0 + i] * x[kVzu0 + i] +
          0.5 * p_.wheel_inertia_kgm2 * x[kOmega0 + i] * x[kOmega0 + i];
  }
  return ke;
}

double Plant14::PotentialEnergy(const P14Vector& x) const {
  double pe = ms_ * kG * ((x[kZ] - p_.cg_height_m) - xs_ * x[kTheta]);
  std::array<double, kNumWheels> e{};
  const double kt = p_.tyre_vertical_stiffness_n_per_m;
  for (int i = 0; i < kNumWheels; ++i) {
    e[i] = x[kZ] + cy_[i] * x[kPhi] - cx_[i] * x[kTheta] - x[kZu0 + i] - e0_[i];
    pe += -fs0_[i] * e[i] + 0.5 * k_[i] * e[i] * e[i];
    const double defl = std::max(0.0, p_.tyre_unloaded_radius_m - x[kZu0 + i]);
    const double defl0 = p_.tyre_unloaded_radius_m - zu0_[i];
    pe += 0.5 * kt * (defl * defl - defl0 * defl0);
    pe += mu_mass_[i] * kG * (x[kZu0 + i] - zu0_[i]);
  }
  for (int a = 0; a < 2; ++a) {
    const double d = e[2 * a] - e[2 * a + 1];
    pe += 0.5 * k_arb_[a] * d * d;
  }
  return pe;
}

}  // namespace teleopsim::vehicle
