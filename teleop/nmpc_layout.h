#pragma once
// NmpcLayout: where every variable and every constraint row of the NMPC's NLP sits
// (docs/nmpc.md, "Variables layout and sparsity"). Named indices only; no other unit
// computes an offset into the NLP vectors.
//
// Variables (C indexing), z_k = (x_k, u_k) the block of interval k:
//   w = [ x_0 u_0 | x_1 u_1 | ... | x_{N-1} u_{N-1} | x_N | s_F,0 s_R,0 ... s_F,N-1 s_R,N-1 ]
//   n = N (nx + nu) + nx + 2 N              (659 at N = 50)
// Constraint rows:
//   [ node 0: x_0 = x0 | node 1: defect of interval 0 | ... | node N | ellipse F, R of
//     node 0 | ... | ellipse F, R of node N-1 ],   m = (N + 1) nx + 2 N   (559 at N = 50)
// Scaling: NLP variable = physical value / kScale (tyre forces in kN), so that every
// variable is O(1) (the Ipopt note's advice, docs/nmpc.md).
// Stage-major order (StageMajorIndex, for the Riccati KKT solver, teleop/stage_kkt.h):
//   [ x_0 w_0 | x_1 w_1 | ... | x_{N-1} w_{N-1} | x_N ],  w_k = (u_k, s_F,k, s_R,k).
#include <array>
#include <vector>

#include "vehicle/single_track.h"

namespace teleopsim::teleop {

struct NmpcLayout {
  static constexpr int kNx = vehicle::kSt9Size;      // states per node (St9 order)
  static constexpr int kNu = vehicle::kStInputSize;  // inputs per interval
  static constexpr int kNz = kNx + kNu;              // one interval's block z_k = (x_k, u_k)
  enum Axle { kFront = 0, kRear, kAxles };           // friction-ellipse rows and slacks
  // The inputs' components within z_k (the states' are vehicle::kBeta .. vehicle::kSpeed).
  static constexpr int kZSteerRate = kNx + vehicle::kSteerRate;
  static constexpr int kZAccel = kNx + vehicle::kAccel;
  // Variables per stage in the Riccati solver's order: x_k, then w_k = (u_k, s_F,k, s_R,k).
  static constexpr int kStageStates = kNx;
  static constexpr int kStageInputs = kNu + kAxles;
  // NLP variable = physical / scale, per state.
  static constexpr std::array<double, kNx> kScale = {1, 1, 1, 1000, 1000, 1, 1, 1, 1};
  // Scale of component c of z_k (inputs are not scaled).
  static constexpr double ZScale(int c) { return c < kNx ? kScale[c] : 1.0; }

  int N = 0;  // intervals

  int Z(int k, int c) const { return k * kNz + c; }                     // component c of z_k (k = N: c < kNx)
  int X(int k, int j) const { return Z(k, j); }                         // state j of node k, k = 0..N
  int U(int k, int j) const { return Z(k, kNx + j); }                   // input j of interval k < N
  int S(int k, int a) const { return N * kNz + kNx + k * kAxles + a; }  // ellipse slack
  int n() const { return N * kNz + kNx + N * kAxles; }
  int RowNode(int k, int j) const { return k * kNx + j; }  // k = 0: x_0 = x0; else defect
  int RowEllipse(int k, int a) const { return (N + 1) * kNx + k * kAxles + a; }
  int m() const { return (N + 1) * kNx + N * kAxles; }

  // Position of every NLP variable in the stage-major vector (a permutation of 0..n-1).
  std::vector<int> StageMajorIndex() const {
    constexpr int kStage = kStageStates + kStageInputs;
    std::vector<int> z(n(), -1);
    for (int k = 0; k <= N; ++k)
      for (int j = 0; j < kNx; ++j) z[X(k, j)] = k * kStage + j;
    for (int k = 0; k < N; ++k) {
      for (int j = 0; j < kNu; ++j) z[U(k, j)] = k * kStage + kNx + j;
      for (int a = 0; a < kAxles; ++a) z[S(k, a)] = k * kStage + kNx + kNu + a;
    }
    return z;
  }
};

}  // namespace teleopsim::teleop
