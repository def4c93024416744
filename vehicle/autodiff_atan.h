#pragma once
// atan for Eigen::AutoDiffScalar, which Eigen 3.4 lacks (it has atan2, returning a
// heap-allocated dynamic derivative). The single-track model's slip angles need it when the
// NMPC or a benchmark differentiates the model; vehicle/single_track.h finds it by ADL
// (single_track_detail::Atan). Include this before instantiating the model on AutoDiffScalar.
//
//   atan(x).value = atan(x.value),  atan(x).derivatives = x.derivatives / (1 + x.value^2)
//
// Works nested (AutoDiffScalar of AutoDiffScalar) for the NMPC's second-order Hessian mode:
// the scalar type of the derivative vector is itself an AutoDiffScalar then.
#include <Eigen/Core>
#include <cmath>
#include <unsupported/Eigen/AutoDiff>

namespace Eigen {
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
