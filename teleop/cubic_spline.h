#pragma once
// The NMPC's terminal-cost spline, paper eqs. (spline1)-(spline2): the cubic
//   y(x) = A x^3 + B x^2 + C x + D
// from the vehicle CG (origin of the vehicle frame) to the reference pose
// [x_ref, y_ref, psi_ref] in the vehicle frame, G1-continuous at both ends:
//   y(0) = 0,  y'(0) = tan(beta0)          (starts along the CG velocity, side-slip beta0)
//   y(x_ref) = y_ref,  y'(x_ref) = tan(psi_ref)
// Eq. (spline2) inverts a 4x4 matrix; its closed form (derived by elimination, checked
// against the matrix inverse in tests/teleop/cubic_spline_test.cc) is, with X = x_ref,
// t0 = tan(beta0), t1 = tan(psi_ref), e = y_ref - t0 X, f = t1 - t0:
//   D = 0,  C = t0,  A = (f X - 2 e) / X^3,  B = (3 e - f X) / X^2.
// Precondition: X != 0 (the NMPC rejects targets not ahead of the vehicle before calling).
// The coefficients depend only on the problem data, so the NMPC computes them once per solve.
#include <cmath>

namespace teleopsim::teleop {

struct CubicSpline {
  double A = 0, B = 0, C = 0, D = 0;

  static CubicSpline FromPoseTarget(double x_ref, double y_ref, double psi_ref, double beta0) {
    const double t0 = std::tan(beta0), t1 = std::tan(psi_ref);
    const double X = x_ref;
    const double e = y_ref - t0 * X, f = t1 - t0;
    CubicSpline s;
    s.D = 0.0;
    s.C = t0;
    s.A = (f * X - 2.0 * e) / (X * X * X);
    s.B = (3.0 * e - f * X) / (X * X);
    return s;
  }

  // Templated so the NMPC can evaluate it on automatic-differentiation scalars.
  template <class T>
  T Value(const T& x) const {
    return ((A * x + B) * x + C) * x + D;
  }
  template <class T>
  T Slope(const T& x) const {
    return (3.0 * A * x + 2.0 * B) * x + C;
  }
  template <class T>
  T SecondDerivative(const T& x) const {
    return 6.0 * A * x + 2.0 * B;
  }
};

}  // namespace teleopsim::teleop
