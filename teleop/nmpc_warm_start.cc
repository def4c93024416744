#include "teleop/nmpc_warm_start.h"

#include <algorithm>
#include <cmath>

namespace teleopsim::teleop {

NmpcWarmStart NmpcWarmStart::Zeros(const NmpcLayout& layout) {
  NmpcWarmStart s;
  s.primal.assign(layout.n(), 0.0);
  s.z_L.assign(layout.n(), 0.0);
  s.z_U.assign(layout.n(), 0.0);
  s.lambda.assign(layout.m(), 0.0);
  return s;
}

bool NmpcWarmStart::Fits(const NmpcLayout& layout) const {
  const auto n = static_cast<std::size_t>(layout.n());
  return primal.size() == n && z_L.size() == n && z_U.size() == n &&
         lambda.size() == static_cast<std::size_t>(layout.m());
}

void NmpcWarmStart::Shift(const NmpcOcp& ocp) {
  using L = NmpcLayout;
  using vehicle::kPosX;
  using vehicle::kPosY;
  using vehicle::kYaw;
  const NmpcLayout& ly = ocp.layout();
  std::vector<double>& w = primal;
  const double px = w[ly.X(1, kPosX)], py = w[ly.X(1, kPosY)], psi = w[ly.X(1, kYaw)];
  const double c = std::cos(psi), s = std::sin(psi);
  // Block j of `count` blocks of `len` values, `stride` apart from `first`, <- block j + 1.
  const auto shift_block = [](std::vector<double>& v, int first, int len, int stride, int count) {
    for (int k = 0; k + 1 < count; ++k)
      std::copy(&v[first + (k + 1) * stride], &v[first + (k + 1) * stride] + len, &v[first + k * stride]);
  };
  for (std::vector<double>* v : {&primal, &z_L, &z_U}) {
    shift_block(*v, ly.X(0, 0), L::kNx, L::kNz, ly.N + 1);    // states: node k <- node k+1
    shift_block(*v, ly.U(0, 0), L::kNu, L::kNz, ly.N);        // inputs: u_k <- u_{k+1}, last kept
    shift_block(*v, ly.S(0, 0), L::kAxles, L::kAxles, ly.N);  // slacks
  }
  for (int k = 0; k < ly.N; ++k) {  // re-express nodes 0..N-1 in the new frame
    const double dx = w[ly.X(k, kPosX)] - px, dy = w[ly.X(k, kPosY)] - py;
    w[ly.X(k, kPosX)] = c * dx + s * dy;
    w[ly.X(k, kPosY)] = -s * dx + c * dy;
    w[ly.X(k, kYaw)] -= psi;
  }
  ocp.IntervalValue(&w[ly.Z(ly.N - 1, 0)], &w[ly.X(ly.N, 0)]);
  shift_block(lambda, ly.RowNode(0, 0), L::kNx, L::kNx, ly.N + 1);
  shift_block(lambda, ly.RowEllipse(0, 0), L::kAxles, L::kAxles, ly.N);
  for (int k = 0; k <= ly.N; ++k) {
    const double lam_x = lambda[ly.RowNode(k, kPosX)], lam_y = lambda[ly.RowNode(k, kPosY)];
    lambda[ly.RowNode(k, kPosX)] = c * lam_x + s * lam_y;
    lambda[ly.RowNode(k, kPosY)] = -s * lam_x + c * lam_y;
  }
}

}  // namespace teleopsim::teleop
