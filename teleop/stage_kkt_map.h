// StageKktMap and AugSystemLdlt: Ipopt's augmented (KKT) system given as plain 0-based
// triplets, mapped onto the stages of a multiple-shooting problem and solved by StageRiccati
// (teleop/stage_kkt.h), or solved whole by a sparse LDL' when it lacks that structure.
// No Ipopt here: teleop/stage_kkt_ipopt.cc reads Ipopt's matrices into these types
// (docs/nmpc.md, "Structured KKT solver").
//
// Inputs: the pattern (AugSystemPattern) once per structure; the values (AugSystemValues)
//   per factorisation; right-hand sides (r_x, r_s, r_c, r_d) per solve.
// Outputs: the solution (x, s, c, d) of
//   [ W + D_x   0     J_c'   J_d' ] [x]   [r_x]     D_x, D_s: diagonals, deltas included
//   [ 0         D_s   0      -I   ] [s] = [r_s]     J_c: equality rows, J_d: inequality rows
//   [ J_c       0     -dc I  0    ] [c]   [r_c]     (StageKktMap: dc = 0, no D_c)
//   [ J_d       -I    0      D_dd ] [d]   [r_d]     (StageKktMap: D_dd = -delta_d I)
// and, when it was factorised, whether its inertia is (n_x + n_d, n_c + n_d, 0).
//
// Stage map (StageKktMap::Analyse): with z_index of every NLP variable in the stage-major
// vector z = [x_0 w_0 ... x_{N-1} w_{N-1} x_N] (StageLayout), every W entry must lie in one
// stage block, every equality row in one row block b (entries on x_b, x_{b-1}, w_{b-1}:
// F_{b-1}, G_{b-1}, L_{b-1}; b = 0: C0 on x_0), every inequality row inside one stage.
// Reduction (StageKktMap::Factor): each inequality row d with its slack s is eliminated,
//   sigma = D_s,  gamma = 1 / (1/sigma + delta_d),  y_d = gamma (J_d x - r_d - r_s / sigma),
//   H_k += gamma J_d' J_d,  r_z += gamma (r_d + r_s / sigma) J_d',
// leaving the equality-only stage system StageRiccati solves; s = (r_s + y_d) / sigma.
#pragma once

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cstdint>
#include <vector>

#include "teleop/stage_kkt.h"

namespace teleopsim::teleop {

// Which NLP variable sits where in the stage-major vector z of StageRiccati<9, 4>:
// z_index[j] for every NLP variable j (nx = 9 states and nw = 4 stage variables per stage).
struct StageLayout {
  int N = 0;
  std::vector<int> z_index;
};

// Counters of the Ipopt KKT solver (all solves since construction).
struct KktSolverStats {
  std::int64_t riccati_factorizations = 0;
  std::int64_t riccati_not_positive_definite = 0;  // reported to Ipopt as wrong inertia
  std::int64_t general_factorizations = 0;         // regularised / restoration systems (sparse LDL')
  std::int64_t solves = 0;                         // right-hand sides
  bool structure_ok = false;                       // Ipopt's matrices matched StageLayout
};

// The sparsity of the augmented system: 0-based (row, column) triplets of W (one triangle;
// duplicates sum), J_c and J_d, over n_x variables, n_c equality and n_d inequality rows.
struct AugSystemPattern {
  int n_x = 0, n_c = 0, n_d = 0;
  std::vector<int> w_row, w_col, c_row, c_col, d_row, d_col;
};

// The values of one augmented system, in the pattern's triplet order.
struct AugSystemValues {
  double w_factor = 1.0;        // W enters as w_factor * W
  std::vector<double> w, c, d;  // W, J_c, J_d entries
  std::vector<double> dx, ds;   // diagonals D_x + delta_x, D_s + delta_s
};

class StageKktMap {
 public:
  using Riccati = StageRiccati<9, 4>;
  static constexpr int kX = 9, kZ = Riccati::kNz;  // states and stage variables (x_k, w_k)

  // Derives where every triplet goes in the stage blocks. False (and structured() false) if
  // the pattern does not have the stage structure of `layout`.
  bool Analyse(const StageLayout& layout, const AugSystemPattern& pattern);
  bool structured() const { return structured_; }

  // Eliminates the inequality rows (equations above), assembles the stage system and
  // factorises it (the pattern given to Analyse). False if a Riccati block is not positive definite (wrong
  // inertia) or a dynamics block is singular. Needs structured() and every ds > 0.
  bool Factor(const AugSystemPattern& pattern, const AugSystemValues& values, double delta_d);

  // With the last successful Factor (same pattern and values): r_* in, solution out (Ipopt's order).
  void Solve(const AugSystemPattern& pattern, const AugSystemValues& values, const double* rx,
             const double* rs, const double* rc, const double* rd, double* sx, double* ss, double* sc,
             double* sd);

 private:
  // Entry e of a triplet list goes to matrix `which` of block `blk` at column-major offset
  // `off` (and `off2` for the mirrored entry of a symmetric block, -1 if none).
  struct Dest {
    int which = 0, blk = 0, off = 0, off2 = -1;
  };
  enum Which { kH = 0, kHN, kC0, kG, kF, kL };

  int Stage(int z) const { return std::min(z / kZ, layout_.N); }
  int Local(int z) const { return z - Stage(z) * kZ; }
  bool IsState(int z) const { return Local(z) < kX; }
  double* Ptr(const Dest& d);

  StageLayout layout_;
  bool structured_ = false;
  Riccati::System sys_;
  Riccati riccati_;
  std::vector<Dest> w_dst_, c_dst_;
  std::vector<int> c_y_, d_stage_;    // y position of each equality row; stage of each d row
  std::vector<double> drow_, gamma_;  // dense J_d rows over their stage; gamma per row
  std::vector<double> r_, b_, z_, y_;
};

// The whole augmented matrix, lower triangle, order [x s c d], by sparse LDL' (Eigen
// SimplicialLDLT, AMD ordering, no pivoting: fine for the quasi-definite systems that need
// it, i.e. with delta_c > 0 or the restoration phase's D_c, D_d < 0). Inertia from the signs
// of D; a zero pivot is singular. The ordering is analysed on the first Factor after
// ForgetPattern.
class AugSystemLdlt {
 public:
  void ForgetPattern() { analysed_ = false; }
  // dc, dd: the diagonals D_c - delta_c, D_d - delta_d. False if singular (the previous
  // negative_eigenvalues() is kept).
  bool Factor(const AugSystemPattern& p, const AugSystemValues& v, const std::vector<double>& dc,
              const std::vector<double>& dd);
  int negative_eigenvalues() const { return neg_; }
  void Solve(const AugSystemPattern& p, const double* rx, const double* rs, const double* rc,
             const double* rd, double* sx, double* ss, double* sc, double* sd) const;

 private:
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt_;
  bool analysed_ = false;
  int neg_ = 0;
};

}  // namespace teleopsim::teleop
