#pragma once
// MagicFormulaTyre: steady-state Magic Formula with combined slip (Pacejka, Tire and Vehicle
// Dynamics, 3rd ed. 2012, sec. 4.3.2 and 4.3.6), evaluated on the *transient* slips that the
// plant integrates (first-order relaxation, Pacejka sec. 7.2), so the forces lag the
// kinematic slip by sigma / V.
//
// Inputs:  Fz [N] vertical load (>= 0), mu [-] road friction at the contact patch,
//          kappa [-] transient longitudinal slip (Fx has its sign),
//          slip_lat [-] transient lateral slip tan(alpha), alpha positive for positive Fy
//          (the paper's convention, alpha_F = delta - beta - r lf / V).
// Outputs: Fx, Fy [N] in the wheel frame (x along the wheel heading, y to its left).
// Equations (pure slip, s = kappa or tan alpha):
//   D = mu Fz,  B = C_s / (C D),  F0 = D sin(C atan(B s - E (B s - atan(B s))))
//   C_alpha(Fz) = pky1 Fz0 sin(2 atan(Fz / (pky2 Fz0)))   (degressive: load transfer
//                                                          lowers the axle's stiffness)
//   C_kappa(Fz) = c_k Fz
// Road friction scales only the peak: the small-slip stiffness C_s is a property of the
// carcass (brush model) and stays the same on ice, as in Chrono's ChPac02Tire (note).
// Combined slip (cosine weighting with C = 1, Pacejka eq. 4.E50-4.E57 simplified):
//   Fx = Fx0 / sqrt(1 + (B_xa tan a)^2),   Fy = Fy0 / sqrt(1 + (B_yk kappa)^2)
// and finally |F| <= D (friction ellipse guard, a circle here: mu_x = mu_y).
#include <algorithm>
#include <cmath>

#include "vehicle/params.h"

namespace teleopsim::vehicle {

struct TyreForce {
  double fx = 0, fy = 0;
};

class MagicFormulaTyre {
 public:
  explicit MagicFormulaTyre(const VehicleParams& p)
      : fz0_(p.tyre_nominal_load_n),
        pky1_(p.tyre_cornering_stiffness_pky1),
        pky2_(p.tyre_cornering_stiffness_pky2),
        ck_(p.tyre_slip_stiffness_per_load),
        cy_(p.tyre_shape_lateral),
        cx_(p.tyre_shape_longitudinal),
        ey_(p.tyre_curvature_lateral),
        ex_(p.tyre_curvature_longitudinal),
        bxa_(p.tyre_combined_bx_alpha),
        byk_(p.tyre_combined_by_kappa) {}

  // Lowest friction the tyre accepts; below it B = C_s/(C D) would blow up.
  static constexpr double kMinMu = 0.02;

  // Cornering stiffness [N/rad] at load fz (d Fy / d alpha at alpha = 0).
  double CorneringStiffness(double fz) const {
    return pky1_ * fz0_ * std::sin(2.0 * std::atan(std::max(fz, 0.0) / (pky2_ * fz0_)));
  }
  // Longitudinal slip stiffness [N] at load fz (d Fx / d kappa at kappa = 0).
  double SlipStiffness(double fz) const { return ck_ * std::max(fz, 0.0); }

  TyreForce Forces(double fz, double mu, double kappa, double slip_lat) const {
    TyreForce f;
    if (fz <= 0.0) return f;
    const double d = std::max(mu, kMinMu) * fz;
    const double c_alpha = CorneringStiffness(fz);
    const double c_kappa = SlipStiffness(fz);
    const double fx0 = Pure(d, cx_, ex_, c_kappa / (cx_ * d), kappa);
    const double fy0 = Pure(d, cy_, ey_, c_alpha / (cy_ * d), slip_lat);
    const double bxa = bxa_ * slip_lat, byk = byk_ * kappa;
    f.fx = fx0 / std::sqrt(1.0 + bxa * bxa);
    f.fy = fy0 / std::sqrt(1.0 + byk * byk);
    return f;
  }

  // Scales (fx, fy) onto the friction circle of radius d if outside it.
  static void LimitToCircle(double d, double* fx, double* fy) {
    const double f2 = *fx * *fx + *fy * *fy;
    if (f2 > d * d && f2 > 0.0) {
      const double s = d / std::sqrt(f2);
      *fx *= s;
      *fy *= s;
    }
  }

 private:
  static double Pure(double d, double c, double e, double b, double s) {
    const double bs = b * s;
    return d * std::sin(c * std::atan(bs - e * (bs - std::atan(bs))));
  }

  double fz0_, pky1_, pky2_, ck_, cy_, cx_, ey_, ex_, bxa_, byk_;
};

}  // namespace teleopsim::vehicle
