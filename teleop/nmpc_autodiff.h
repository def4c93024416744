#pragma once
// Eigen's forward AutoDiffScalar as the NMPC's units use it (teleop/nmpc_ocp.cc: interval
// and ellipse Jacobians; teleop/nmpc_hessian.cc: the ellipse's Gauss-Newton term and the
// nested second-order reference), with the one elementary function Eigen 3.4 lacks.
#include <cmath>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

// Eigen 3.4's AutoDiffScalar has atan2 (returning a heap-allocated dynamic derivative) but no
// atan; the single-track slip angles need one (vehicle/single_track.h finds it by ADL).
namespace Eigen {
// Works nested (AutoDiffScalar of AutoDiffScalar) for the second-order Hessian reference.
template <typename DerType>
inline AutoDiffScalar<typename internal::remove_all<DerType>::type::PlainObject> atan(
    const AutoDiffScalar<DerType>& x) {
  using std::atan;
  using Plain = typename internal::remove_all<DerType>::type::PlainObject;
  using Scalar = typename Plain::Scalar;
  const Scalar v = x.value();
  const Scalar d = Scalar(1.0) / (Scalar(1.0) + v * v);
  return AutoDiffScalar<Plain>(atan(v), x.derivatives() * d);
}
}  // namespace Eigen
