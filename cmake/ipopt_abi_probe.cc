// Configure-time proof of teleop/ipopt_abi.h against the libipopt this build links.
// cmake/IpoptAbiProbe.cmake compiles this file with the project's own teleop/ipopt_abi.h,
// runs it in a child process and enables the Riccati KKT path (TELEOPSIM_IPOPT_ABI=1) only if
// it exits 0. docs/nmpc.md ("How the shim is proved at configure time") describes it.
//
// teleop/ipopt_abi.h declares Ipopt internals that Debian ships no headers for. A mismatch
// there does not fail to compile or link: libipopt would call the wrong virtual function or
// write past an object. So this program uses every part of those declarations the way
// teleop/nmpc.cc does and checks the outcome:
//  - AugSystemSolver's virtual-function order: libipopt calls Solve, ProvidesInertia and
//    NumberOfNegEVals through it. DenseKkt below (Eigen eigendecomposition of the whole
//    augmented matrix: exact solves, exact inertia) must make Ipopt take the same iterations
//    as MUMPS: same count, same line-search trials, regularisation in the same iterations,
//    and the same solution.
//  - AlgorithmStrategyObject's data members: libipopt's inline Initialize() writes them. The
//    journalist read back through the declared member must be the application's, and guard
//    words placed directly after the declared base (DenseKkt's first member) must be intact.
//  - sizeof(AlgorithmBuilder) and every other object's size: operator new is replaced by
//    one that puts a guard zone after each block; it is checked when the block is freed.
// Problems (Hock and Schittkowski, "Test Examples for Nonlinear Programming Codes", 1981):
//  - HS071: bounds, one inequality and one equality constraint. Solved with OptimizeNLP and
//    the algorithm builder, then warm re-solved with ReOptimizeNLP after a bound change, as
//    nmpc.cc does from the second NMPC step on.
//  - HS036: -x1 x2 x3 has an indefinite Hessian, so Ipopt regularises (delta_x > 0) on the
//    inertia DenseKkt reports.
//
// Output: one line per solve, then a last line that the CMake module shows:
//   passed: custom KKT: <n> iterations, MUMPS: <n>, max |dx| <e>
//   failed: <reason>
// Exit code 0 only when passed (1 when failed; a crash is a failed probe too).
#include "teleop/ipopt_abi.h"

#if !TELEOPSIM_IPOPT_CUSTOM_KKT
#error "the probe is compiled with TELEOPSIM_IPOPT_ABI=1"
#endif

#include <coin/IpoptConfig.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <coin/IpIpoptApplication.hpp>
#include <coin/IpSolveStatistics.hpp>
#include <coin/IpTNLP.hpp>
#include <coin/IpTNLPAdapter.hpp>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>
#include <vector>

// ------------------------------------------------------------------------------------------
// operator new with a guard zone after every block
// ------------------------------------------------------------------------------------------
namespace heap_guard {

constexpr std::size_t kHead = 16;  // keeps malloc's 16-byte alignment; holds the block size
constexpr std::size_t kTail = 64;  // more than any member a wrong declaration could miss
constexpr unsigned char kFill = 0xA5;
long overwritten = 0;  // blocks whose guard zone was found changed
std::size_t first_overwritten_size = 0;

void* Alloc(std::size_t n) {
  auto* p = static_cast<unsigned char*>(std::malloc(kHead + n + kTail));
  if (p == nullptr) throw std::bad_alloc();
  std::memcpy(p, &n, sizeof n);
  std::memset(p + kHead + n, kFill, kTail);
  return p + kHead;
}

void Free(void* q) noexcept {
  if (q == nullptr) return;
  unsigned char* p = static_cast<unsigned char*>(q) - kHead;
  std::size_t n;
  std::memcpy(&n, p, sizeof n);
  for (std::size_t i = 0; i < kTail; ++i)
    if (p[kHead + n + i] != kFill) {
      if (overwritten++ == 0) first_overwritten_size = n;
      break;
    }
  std::free(p);
}

}  // namespace heap_guard

void* operator new(std::size_t n) { return heap_guard::Alloc(n); }
void* operator new[](std::size_t n) { return heap_guard::Alloc(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept try {
  return heap_guard::Alloc(n);
} catch (...) {
  return nullptr;
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept try {
  return heap_guard::Alloc(n);
} catch (...) {
  return nullptr;
}
void operator delete(void* p) noexcept { heap_guard::Free(p); }
void operator delete[](void* p) noexcept { heap_guard::Free(p); }
void operator delete(void* p, std::size_t) noexcept { heap_guard::Free(p); }
void operator delete[](void* p, std::size_t) noexcept { heap_guard::Free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { heap_guard::Free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { heap_guard::Free(p); }

namespace {

using Ipopt::Index;
using Ipopt::Number;

// ------------------------------------------------------------------------------------------
// DenseKkt: the augmented system through teleop/ipopt_abi.h's AugSystemSolver
// ------------------------------------------------------------------------------------------

// What libipopt did with the solver (read after each solve).
struct KktCalls {
  int initialize = 0, solve = 0, provides_inertia = 0, neg_evals = 0, increase_quality = 0;
  const Ipopt::Journalist* journalist = nullptr;  // as read through the declared member
  bool guard_intact = true;
};

constexpr std::uint64_t kGuardWord = 0x5EC7'10A1'AB1E'0BADULL;
// An eigenvalue below this fraction of the largest one counts as zero (singular system).
constexpr double kSingularRatio = 1e-14;

// Solves the matrix of ipopt_abi.h's AugSystemSolver comment, order [x s c d], densely.
class DenseKkt final : public Ipopt::AugSystemSolver {
 public:
  explicit DenseKkt(KktCalls* calls) : calls_(calls) {}

  bool InitializeImpl(const Ipopt::OptionsList&, const std::string&) override {
    ++calls_->initialize;
    calls_->journalist = JournalistOrNull();
    CheckGuard();
    return true;
  }

  Ipopt::ESymSolverStatus Solve(const Ipopt::SymMatrix* W, Number W_factor, const Ipopt::Vector* D_x,
                                Number delta_x, const Ipopt::Vector* D_s, Number delta_s,
                                const Ipopt::Matrix* J_c, const Ipopt::Vector* D_c, Number delta_c,
                                const Ipopt::Matrix* J_d, const Ipopt::Vector* D_d, Number delta_d,
                                const Ipopt::Vector& rhs_x, const Ipopt::Vector& rhs_s,
                                const Ipopt::Vector& rhs_c, const Ipopt::Vector& rhs_d, Ipopt::Vector& sol_x,
                                Ipopt::Vector& sol_s, Ipopt::Vector& sol_c, Ipopt::Vector& sol_d,
                                bool check_NegEVals, Index numberOfNegEVals) override {
    ++calls_->solve;
    CheckGuard();
    const int nx = rhs_x.Dim(), ns = rhs_s.Dim(), nc = rhs_c.Dim(), nd = rhs_d.Dim();
    if (ns != nd) return Ipopt::SYMSOLVER_FATAL_ERROR;
    const int os = nx, oc = nx + ns, od = nx + ns + nc, dim = od + nd;
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(dim, dim);
    if (W != nullptr) AddTriplets(*W, W_factor, 0, 0, true, &K);
    if (J_c != nullptr) AddTriplets(*J_c, 1.0, oc, 0, false, &K);
    if (J_d != nullptr) AddTriplets(*J_d, 1.0, od, 0, false, &K);
    AddDiagonal(D_x, delta_x, 0, nx, &K);
    AddDiagonal(D_s, delta_s, os, ns, &K);
    AddDiagonal(D_c, -delta_c, oc, nc, &K);
    AddDiagonal(D_d, -delta_d, od, nd, &K);
    for (int r = 0; r < nd; ++r) K(od + r, os + r) = K(os + r, od + r) = -1.0;

    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(K);
    if (eig.info() != Eigen::Success) return Ipopt::SYMSOLVER_FATAL_ERROR;
    const Eigen::VectorXd& ev = eig.eigenvalues();
    const double zero = kSingularRatio * std::max(1.0, ev.cwiseAbs().maxCoeff());
    neg_evals_ = 0;
    for (int i = 0; i < dim; ++i) {
      if (std::abs(ev[i]) <= zero) return Ipopt::SYMSOLVER_SINGULAR;
      neg_evals_ += ev[i] < 0;
    }
    if (check_NegEVals && neg_evals_ != numberOfNegEVals) return Ipopt::SYMSOLVER_WRONG_INERTIA;

    Eigen::VectorXd rhs(dim);
    Get(rhs_x, 0, nx, &rhs);
    Get(rhs_s, os, ns, &rhs);
    Get(rhs_c, oc, nc, &rhs);
    Get(rhs_d, od, nd, &rhs);
    const Eigen::MatrixXd& V = eig.eigenvectors();
    const Eigen::VectorXd sol = V * (V.transpose() * rhs).cwiseQuotient(ev);
    Ipopt::TripletHelper::PutValuesInVector(nx, sol.data(), sol_x);
    Ipopt::TripletHelper::PutValuesInVector(ns, sol.data() + os, sol_s);
    Ipopt::TripletHelper::PutValuesInVector(nc, sol.data() + oc, sol_c);
    Ipopt::TripletHelper::PutValuesInVector(nd, sol.data() + od, sol_d);
    return Ipopt::SYMSOLVER_SUCCESS;
  }

  Index NumberOfNegEVals() const override {
    ++calls_->neg_evals;
    return neg_evals_;
  }
  bool ProvidesInertia() const override {
    ++calls_->provides_inertia;
    return true;
  }
  bool IncreaseQuality() override {
    ++calls_->increase_quality;
    return false;  // a direct dense solve: nothing to tighten
  }

 private:
  void CheckGuard() const {
    for (std::uint64_t w : guard_)
      if (w != kGuardWord) calls_->guard_intact = false;
  }

  // Adds factor * M at (row0, col0) from the 1-based triplets; symmetric ones are stored as
  // one triangle, so their off-diagonal entries go to both sides.
  static void AddTriplets(const Ipopt::Matrix& M, double factor, int row0, int col0, bool symmetric,
                          Eigen::MatrixXd* K) {
    const Index nnz = Ipopt::TripletHelper::GetNumberEntries(M);
    std::vector<Index> rows(nnz), cols(nnz);
    std::vector<Number> vals(nnz);
    Ipopt::TripletHelper::FillRowCol(nnz, M, rows.data(), cols.data());
    Ipopt::TripletHelper::FillValues(nnz, M, vals.data());
    for (Index e = 0; e < nnz; ++e) {
      const int i = row0 + rows[e] - 1, j = col0 + cols[e] - 1;
      (*K)(i, j) += factor * vals[e];
      if (symmetric && i != j) (*K)(j, i) += factor * vals[e];
      if (!symmetric) (*K)(j, i) += factor * vals[e];  // the transposed block above
    }
  }

  static void AddDiagonal(const Ipopt::Vector* D, double delta, int at, int n, Eigen::MatrixXd* K) {
    Eigen::VectorXd d = Eigen::VectorXd::Zero(n);
    if (D != nullptr) Ipopt::TripletHelper::FillValuesFromVector(n, *D, d.data());
    for (int i = 0; i < n; ++i) (*K)(at + i, at + i) += d[i] + delta;
  }

  static void Get(const Ipopt::Vector& v, int at, int n, Eigen::VectorXd* out) {
    Ipopt::TripletHelper::FillValuesFromVector(n, v, out->data() + at);
  }

  // First member: it sits right after the declared AugSystemSolver, where a libipopt whose
  // AlgorithmStrategyObject is larger than declared would write.
  std::uint64_t guard_[4] = {kGuardWord, kGuardWord, kGuardWord, kGuardWord};
  KktCalls* calls_;
  Index neg_evals_ = 0;
};

// ------------------------------------------------------------------------------------------
// Test problems
// ------------------------------------------------------------------------------------------

// One iteration as Ipopt's intermediate callback reports it.
struct Iterate {
  double obj, inf_pr, inf_du, regularization;
  int ls_trials;
};

// A TNLP with dense derivatives that records its iterations and its solution, and warm
// starts from that solution when asked.
class Problem : public Ipopt::TNLP {
 public:
  std::vector<Iterate> trace;
  std::vector<double> x, z_L, z_U, lambda;  // last solution
  bool warm = false;

 protected:
  Problem(int n, int m) : n_(n), m_(m) {}
  virtual void Bounds(double* xl, double* xu, double* gl, double* gu) const = 0;
  virtual void Start(double* x0) const = 0;
  virtual double F(const double* x) const = 0;
  virtual void GradF(const double* x, double* g) const = 0;
  virtual void G(const double* x, double* g) const = 0;
  virtual void JacG(const double* x, double* J) const = 0;                                // m x n
  virtual void Hess(const double* x, double sf, const double* lam, double* H) const = 0;  // n x n

 private:
  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = n_;
    m = m_;
    nnz_jac_g = n_ * m_;
    nnz_h_lag = n_ * (n_ + 1) / 2;
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index, Number* xl, Number* xu, Index, Number* gl, Number* gu) override {
    Bounds(xl, xu, gl, gu);
    return true;
  }
  bool get_starting_point(Index, bool init_x, Number* x0, bool init_z, Number* zl, Number* zu, Index,
                          bool init_lambda, Number* lam) override {
    if (init_x) {
      if (warm)
        std::copy(x.begin(), x.end(), x0);
      else
        Start(x0);
    }
    if (init_z) {
      if (!warm) return false;
      std::copy(z_L.begin(), z_L.end(), zl);
      std::copy(z_U.begin(), z_U.end(), zu);
    }
    if (init_lambda) {
      if (!warm) return false;
      std::copy(lambda.begin(), lambda.end(), lam);
    }
    return true;
  }
  bool eval_f(Index, const Number* xv, bool, Number& f) override {
    f = F(xv);
    return true;
  }
  bool eval_grad_f(Index, const Number* xv, bool, Number* g) override {
    GradF(xv, g);
    return true;
  }
  bool eval_g(Index, const Number* xv, bool, Index, Number* g) override {
    G(xv, g);
    return true;
  }
  bool eval_jac_g(Index, const Number* xv, bool, Index, Index, Index* iRow, Index* jCol,
                  Number* values) override {
    if (values == nullptr) {
      for (int i = 0, e = 0; i < m_; ++i)
        for (int j = 0; j < n_; ++j, ++e) {
          iRow[e] = i;
          jCol[e] = j;
        }
    } else {
      JacG(xv, values);
    }
    return true;
  }
  bool eval_h(Index, const Number* xv, bool, Number sf, Index, const Number* lam, bool, Index, Index* iRow,
              Index* jCol, Number* values) override {
    if (values == nullptr) {
      for (int i = 0, e = 0; i < n_; ++i)
        for (int j = 0; j <= i; ++j, ++e) {
          iRow[e] = i;
          jCol[e] = j;
        }
    } else {
      std::vector<double> H(n_ * n_);
      Hess(xv, sf, lam, H.data());
      for (int i = 0, e = 0; i < n_; ++i)
        for (int j = 0; j <= i; ++j, ++e) values[e] = H[i * n_ + j];
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* xv, const Number* zl, const Number* zu,
                         Index m, const Number*, const Number* lam, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    x.assign(xv, xv + n);
    z_L.assign(zl, zl + n);
    z_U.assign(zu, zu + n);
    lambda.assign(lam, lam + m);
  }
  bool intermediate_callback(Ipopt::AlgorithmMode, Index, Number obj, Number inf_pr, Number inf_du, Number,
                             Number, Number regularization, Number, Number, Index ls_trials,
                             const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    trace.push_back({obj, inf_pr, inf_du, regularization, ls_trials});
    return true;
  }

  int n_, m_;
};

// HS071: min x1 x4 (x1 + x2 + x3) + x3  s.t.  x1 x2 x3 x4 >= product_min,
// x1^2 + x2^2 + x3^2 + x4^2 = 40, 1 <= x <= 5; start (1, 5, 5, 1).
class Hs071 final : public Problem {
 public:
  Hs071() : Problem(4, 2) {}
  double product_min = 25;

 private:
  void Bounds(double* xl, double* xu, double* gl, double* gu) const override {
    std::fill(xl, xl + 4, 1.0);
    std::fill(xu, xu + 4, 5.0);
    gl[0] = product_min;
    gu[0] = 2e19;  // Ipopt's default nlp_upper_bound_inf is 1e19: no upper bound
    gl[1] = gu[1] = 40.0;
  }
  void Start(double* x0) const override {
    x0[0] = 1;
    x0[1] = 5;
    x0[2] = 5;
    x0[3] = 1;
  }
  double F(const double* x) const override { return x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2]; }
  void GradF(const double* x, double* g) const override {
    g[0] = x[3] * (2 * x[0] + x[1] + x[2]);
    g[1] = x[0] * x[3];
    g[2] = x[0] * x[3] + 1;
    g[3] = x[0] * (x[0] + x[1] + x[2]);
  }
  void G(const double* x, double* g) const override {
    g[0] = x[0] * x[1] * x[2] * x[3];
    g[1] = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3];
  }
  void JacG(const double* x, double* J) const override {
    J[0] = x[1] * x[2] * x[3];
    J[1] = x[0] * x[2] * x[3];
    J[2] = x[0] * x[1] * x[3];
    J[3] = x[0] * x[1] * x[2];
    for (int j = 0; j < 4; ++j) J[4 + j] = 2 * x[j];
  }
  void Hess(const double* x, double sf, const double* lam, double* H) const override {
    const double l0 = lam[0], l1 = lam[1];
    auto set = [&](int i, int j, double v) { H[i * 4 + j] = H[j * 4 + i] = v; };
    set(0, 0, sf * 2 * x[3] + 2 * l1);
    set(1, 0, sf * x[3] + l0 * x[2] * x[3]);
    set(1, 1, 2 * l1);
    set(2, 0, sf * x[3] + l0 * x[1] * x[3]);
    set(2, 1, l0 * x[0] * x[3]);
    set(2, 2, 2 * l1);
    set(3, 0, sf * (2 * x[0] + x[1] + x[2]) + l0 * x[1] * x[2]);
    set(3, 1, sf * x[0] + l0 * x[0] * x[2]);
    set(3, 2, sf * x[0] + l0 * x[0] * x[1]);
    set(3, 3, 2 * l1);
  }
};

// HS036: min -x1 x2 x3  s.t.  x1 + 2 x2 + 2 x3 <= 72, 0 <= x <= (20, 11, 42); start (10, 10,
// 10); solution (20, 11, 15), f = -3300.
class Hs036 final : public Problem {
 public:
  Hs036() : Problem(3, 1) {}

 private:
  void Bounds(double* xl, double* xu, double* gl, double* gu) const override {
    std::fill(xl, xl + 3, 0.0);
    xu[0] = 20;
    xu[1] = 11;
    xu[2] = 42;
    gl[0] = -2e19;
    gu[0] = 72;
  }
  void Start(double* x0) const override { std::fill(x0, x0 + 3, 10.0); }
  double F(const double* x) const override { return -x[0] * x[1] * x[2]; }
  void GradF(const double* x, double* g) const override {
    g[0] = -x[1] * x[2];
    g[1] = -x[0] * x[2];
    g[2] = -x[0] * x[1];
  }
  void G(const double* x, double* g) const override { g[0] = x[0] + 2 * x[1] + 2 * x[2]; }
  void JacG(const double*, double* J) const override {
    J[0] = 1;
    J[1] = 2;
    J[2] = 2;
  }
  void Hess(const double* x, double sf, const double*, double* H) const override {
    H[0] = H[4] = H[8] = 0;
    H[1] = H[3] = -sf * x[2];
    H[2] = H[6] = -sf * x[1];
    H[5] = H[7] = -sf * x[0];
  }
};

// ------------------------------------------------------------------------------------------
// Both paths, compared
// ------------------------------------------------------------------------------------------

// Ipopt's own convergence tolerance: tight, so both paths end on the same point.
constexpr double kIpoptTol = 1e-10;
// Largest |x_custom - x_mumps| or |lambda_custom - lambda_mumps| accepted at a solution
// (variables and multipliers of order 1 to 1e3 here; round-off differences between the two
// linear solvers stay near 1e-12).
constexpr double kSolutionTol = 1e-8;
// Per-iteration objective agreement, relative to 1 + |f| (the paths differ by round-off).
constexpr double kTraceTol = 1e-8;

struct Solve {
  Ipopt::ApplicationReturnStatus status = Ipopt::Internal_Error;
  int iterations = -1;
  std::vector<Iterate> trace;
  std::vector<double> x, lambda;
};

struct PathRun {
  std::vector<Solve> solves;
  std::string error;  // non-empty: the custom path misbehaved (journalist, guard, no calls)
};

// Solves `problem` (a fresh Problem from make()) once cold and then `resolves` more times
// warm after `change(problem, i)`, with linear_solver custom (AlgorithmBuilder + DenseKkt,
// through TNLPAdapter / OptimizeNLP / ReOptimizeNLP as nmpc.cc) or mumps.
template <class P, class Change>
PathRun RunPath(bool custom, int resolves, Change change) {
  PathRun run;
  KktCalls calls;
  {
    Ipopt::SmartPtr<P> problem = new P();
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    Ipopt::OptionsList& o = *app->Options();
    o.SetIntegerValue("print_level", 0);
    o.SetStringValue("sb", "yes");
    o.SetNumericValue("tol", kIpoptTol);
    o.SetStringValue("mu_strategy", "monotone");
    o.SetIntegerValue("max_iter", 200);
    o.SetStringValue("linear_solver", custom ? "custom" : "mumps");
    if (app->Initialize() != Ipopt::Solve_Succeeded) {
      run.error = "IpoptApplication::Initialize failed";
      return run;
    }
    Ipopt::SmartPtr<Ipopt::AlgorithmBuilder> builder;
    Ipopt::SmartPtr<Ipopt::NLP> adapter;
    if (custom) {
      builder = new Ipopt::AlgorithmBuilder(new DenseKkt(&calls));
      adapter = new Ipopt::TNLPAdapter(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(problem)),
                                       Ipopt::ConstPtr(app->Jnlst()));
    }
    for (int i = 0; i <= resolves; ++i) {
      if (i > 0) {
        change(*problem, i);
        problem->warm = true;
        o.SetStringValue("warm_start_init_point", "yes");
      }
      problem->trace.clear();
      Solve s;
      const Ipopt::SmartPtr<Ipopt::TNLP> tnlp(GetRawPtr(problem));
      if (custom)
        s.status = i == 0 ? app->OptimizeNLP(adapter, builder) : app->ReOptimizeNLP(adapter);
      else
        s.status = i == 0 ? app->OptimizeTNLP(tnlp) : app->ReOptimizeTNLP(tnlp);
      if (Ipopt::IsValid(app->Statistics())) s.iterations = app->Statistics()->IterationCount();
      s.trace = problem->trace;
      s.x = problem->x;
      s.lambda = problem->lambda;
      run.solves.push_back(std::move(s));
    }
    if (custom) {
      if (calls.initialize == 0 || calls.solve == 0)
        run.error = "libipopt never called the custom AugSystemSolver (initialize " +
                    std::to_string(calls.initialize) + ", solve " + std::to_string(calls.solve) + ")";
      else if (calls.journalist != GetRawPtr(app->Jnlst()))
        run.error =
            "AlgorithmStrategyObject layout: the journalist read back is not the "
            "application's";
      else if (!calls.guard_intact)
        run.error = "AlgorithmStrategyObject layout: libipopt wrote past the declared members";
      else if (calls.provides_inertia == 0)
        run.error = "libipopt never asked ProvidesInertia (vtable order?)";
      std::printf(
          "  custom solver calls: initialize %d, solve %d, provides_inertia %d, "
          "neg_evals %d, increase_quality %d\n",
          calls.initialize, calls.solve, calls.provides_inertia, calls.neg_evals, calls.increase_quality);
    }
  }  // app, builder, solver and problem freed here: their guard zones are checked
  return run;
}

double MaxAbsDiff(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return INFINITY;
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

struct Totals {
  int custom_iterations = 0, mumps_iterations = 0, regularized = 0;
  double max_dx = 0;
  std::string failure;
};

// Compares the two paths on one problem; the first difference goes to totals->failure.
void Compare(const char* name, const PathRun& c, const PathRun& m, Totals* totals) {
  auto fail = [&](const std::string& why) {
    if (totals->failure.empty()) totals->failure = std::string(name) + ": " + why;
  };
  if (!c.error.empty()) return fail(c.error);
  if (!m.error.empty()) return fail(m.error);
  if (c.solves.size() != m.solves.size()) return fail("different numbers of solves");
  for (std::size_t k = 0; k < c.solves.size(); ++k) {
    const Solve &a = c.solves[k], &b = m.solves[k];
    const double dx = std::max(MaxAbsDiff(a.x, b.x), MaxAbsDiff(a.lambda, b.lambda));
    int regularized = 0;
    for (const Iterate& it : a.trace) regularized += it.regularization > 0;
    std::printf(
        "  %s solve %zu: custom KKT status %d, %d iterations (%d regularised); MUMPS "
        "status %d, %d iterations; max |dx|, |dlambda| %.1e\n",
        name, k + 1, static_cast<int>(a.status), a.iterations, regularized, static_cast<int>(b.status),
        b.iterations, dx);
    const std::string which = "solve " + std::to_string(k + 1) + ": ";
    if (b.status != Ipopt::Solve_Succeeded)
      return fail(which + "MUMPS did not converge (status " + std::to_string(b.status) + ")");
    if (a.status != Ipopt::Solve_Succeeded)
      return fail(which + "custom KKT did not converge (status " + std::to_string(a.status) + ")");
    if (a.iterations != b.iterations || a.trace.size() != b.trace.size())
      return fail(which + "iterations differ (custom " + std::to_string(a.iterations) + ", MUMPS " +
                  std::to_string(b.iterations) + ")");
    for (std::size_t i = 0; i < a.trace.size(); ++i) {
      const Iterate &p = a.trace[i], &q = b.trace[i];
      if (p.ls_trials != q.ls_trials || (p.regularization > 0) != (q.regularization > 0) ||
          std::abs(p.obj - q.obj) > kTraceTol * (1 + std::abs(q.obj)))
        return fail(which + "iteration " + std::to_string(i) + " differs");
    }
    if (!(dx <= kSolutionTol)) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "solutions differ by %.1e (> %.0e)", dx, kSolutionTol);
      return fail(which + buf);
    }
    totals->custom_iterations += a.iterations;
    totals->mumps_iterations += b.iterations;
    totals->regularized += regularized;
    totals->max_dx = std::max(totals->max_dx, dx);
  }
}

}  // namespace

int main() {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // lines so far reach run.log even if we crash
  std::printf(
      "teleopsim Ipopt ABI probe: Ipopt %s (IpoptConfig.h), declarations from "
      "teleop/ipopt_abi.h\n",
      IPOPT_VERSION);
  Totals totals;
  auto raise_bound = [](Hs071& p, int i) { p.product_min = 25.0 + i; };
  auto no_change = [](Hs036&, int) {};
  Compare("HS071", RunPath<Hs071>(true, 2, raise_bound), RunPath<Hs071>(false, 2, raise_bound), &totals);
  Compare("HS036", RunPath<Hs036>(true, 0, no_change), RunPath<Hs036>(false, 0, no_change), &totals);
  if (totals.failure.empty() && totals.regularized == 0)
    totals.failure = "no iteration was regularised: the inertia path went untested";
  if (totals.failure.empty() && heap_guard::overwritten > 0)
    totals.failure = "a heap block's guard zone was overwritten (" + std::to_string(heap_guard::overwritten) +
                     " blocks, the first of " + std::to_string(heap_guard::first_overwritten_size) +
                     " bytes): a declared size is too small";
  if (!totals.failure.empty()) {
    std::printf("failed: %s\n", totals.failure.c_str());
    return 1;
  }
  std::printf("passed: custom KKT: %d iterations, MUMPS: %d, max |dx| %.0e\n", totals.custom_iterations,
              totals.mumps_iterations, totals.max_dx);
  return 0;
}
