#include "teleop/nmpc.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include <time.h>

#include <unsupported/Eigen/AutoDiff>

// Eigen 3.4's AutoDiffScalar has atan2 (returning a heap-allocated dynamic derivative) but no
// atan; the single-track slip angles need one (vehicle/single_track.h finds it by ADL).
namespace Eigen {
// Works nested (AutoDiffScalar of AutoDiffScalar) for the second-order Hessian mode.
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

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpIpoptData.hpp>
#include <coin/IpSolveStatistics.hpp>
#include <coin/IpTNLP.hpp>
#include <coin/IpTNLPAdapter.hpp>
#include <coin/IpTimingStatistics.hpp>
#include <nlohmann/json.hpp>

#include "teleop/cubic_spline.h"
#include "teleop/jet2.h"
#include "teleop/stage_kkt_ipopt.h"
#include "vehicle/errors.h"

namespace teleopsim::teleop {

namespace {

using vehicle::kAccel;
using vehicle::kBeta;
using vehicle::kDelta;
using vehicle::kFyF;
using vehicle::kFyR;
using vehicle::kPosX;
using vehicle::kPosY;
using vehicle::kSpeed;
using vehicle::kSteerRate;
using vehicle::kYaw;
using vehicle::kYawRate;

constexpr int kNx = vehicle::kSt9Size;
constexpr int kNu = vehicle::kStInputSize;
constexpr int kNz = kNx + kNu;  // one shooting interval's (x_k, u_k)
enum Axle { kFront = 0, kRear, kAxles };
constexpr double kInf = 2e19;   // beyond Ipopt's nlp_upper_bound_inf (1e19)
constexpr double kDeg = M_PI / 180.0;

// NLP variable = physical state / scale: tyre forces in kN so every variable is O(1)
// (docs/nmpc.md, "Ipopt 3.11.9 facts relied on").
constexpr std::array<double, kNx> kScale = {1, 1, 1, 1000, 1000, 1, 1, 1, 1};

// Structural dependencies of one RK4 interval x_{k+1} = F(x_k, u_k): row = component of
// x_{k+1}, column = component of (x_k, u_k). Yaw and position enter only the position rows
// (and yaw its own row); delta and V are pure integrators. Derived from eq. (statesDot);
// verified against a dense finite-difference Jacobian in tests/teleop/nmpc_test.cc.
constexpr bool kDep[kNx][kNz] = {
    //         beta r  yaw FyF FyR x  y  del V  ddot a
    /*beta*/ {1, 1, 0, 1, 1, 0, 0, 1, 1, 1, 1},
    /*r   */ {1, 1, 0, 1, 1, 0, 0, 1, 1, 1, 1},
    /*yaw */ {1, 1, 1, 1, 1, 0, 0, 1, 1, 1, 1},
    /*FyF */ {1, 1, 0, 1, 1, 0, 0, 1, 1, 1, 1},
    /*FyR */ {1, 1, 0, 1, 1, 0, 0, 1, 1, 1, 1},
    /*x   */ {1, 1, 1, 1, 1, 1, 0, 1, 1, 1, 1},
    /*y   */ {1, 1, 1, 1, 1, 0, 1, 1, 1, 1, 1},
    /*del */ {0, 0, 0, 0, 0, 0, 0, 1, 0, 1, 0},
    /*V   */ {0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 1},
};
// The ellipse row of node k depends on (beta, r, delta, V, a) of node k.
constexpr std::array<int, 5> kEllipseDeps = {kBeta, kYawRate, kDelta, kSpeed, kNx + kAccel};

using AdInterval = Eigen::AutoDiffScalar<Eigen::Matrix<double, kNz, 1>>;
// (x_k, u_k) components that enter eq. (statesDot) nonlinearly (x, y do not enter it at all).
constexpr int kNc = 9;
constexpr std::array<int, kNc> kCurvedVars = {kBeta, kYawRate, kYaw, kFyF, kFyR, kDelta, kSpeed,
                                              kNx + kSteerRate, kNx + kAccel};
// Where each tyre-model input (kEllipseDeps) sits among kCurvedVars (increasing).
constexpr std::array<int, 5> kTyreInCurved = [] {
  std::array<int, 5> r{};
  for (int i = 0; i < 5; ++i)
    for (int q = 0; q < kNc; ++q)
      if (kCurvedVars[q] == kEllipseDeps[i]) r[i] = q;
  return r;
}();
static_assert(kTyreInCurved[0] < kTyreInCurved[1] && kTyreInCurved[1] < kTyreInCurved[2] &&
              kTyreInCurved[2] < kTyreInCurved[3] && kTyreInCurved[3] < kTyreInCurved[4]);
// Second order over kCurvedVars for the Euler-level Lagrangian Hessian (forward over forward;
// 9 instead of 11 directions costs (9/11)^2 = 0.67 of the full nested evaluation).
using AdInner = Eigen::AutoDiffScalar<Eigen::Matrix<double, kNc, 1>>;
using AdOuter = Eigen::AutoDiffScalar<Eigen::Matrix<AdInner, kNc, 1>>;
using AdEllipse = Eigen::AutoDiffScalar<Eigen::Matrix<double, 5, 1>>;

// Variable and constraint indices (docs/nmpc.md, "Variables layout").
struct Layout {
  int N = 0;
  int X(int k, int j) const { return k * kNz + j; }            // state j of node k, k = 0..N
  int U(int k, int j) const { return k * kNz + kNx + j; }      // input j of interval k < N
  int S(int k, int a) const { return N * kNz + kNx + k * kAxles + a; }  // ellipse slack
  int n() const { return N * kNz + kNx + N * kAxles; }
  int RowNode(int k, int j) const { return k * kNx + j; }      // k = 0: x_0 = x0; else dynamics
  int RowEllipse(int k, int a) const { return (N + 1) * kNx + k * kAxles + a; }
  int m() const { return (N + 1) * kNx + N * kAxles; }
};

double Wrap(double a) {
  a = std::remainder(a, 2.0 * M_PI);
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

double ThreadCpuMs() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

Pose2 ToVehicleFrame(const Pose2& vehicle_W, const Pose2& target_W) {
  const double c = std::cos(vehicle_W.yaw), s = std::sin(vehicle_W.yaw);
  const double dx = target_W.x - vehicle_W.x, dy = target_W.y - vehicle_W.y;
  return Pose2{c * dx + s * dy, -s * dx + c * dy, Wrap(target_W.yaw - vehicle_W.yaw)};
}

Pose2 ToWorldFrame(const Pose2& vehicle_W, const Pose2& pose_V) {
  const double c = std::cos(vehicle_W.yaw), s = std::sin(vehicle_W.yaw);
  return Pose2{vehicle_W.x + c * pose_V.x - s * pose_V.y, vehicle_W.y + s * pose_V.x + c * pose_V.y,
               Wrap(vehicle_W.yaw + pose_V.yaw)};
}

const char* ToString(SolveStatus s) {
  switch (s) {
    case SolveStatus::kConverged: return "converged";
    case SolveStatus::kAcceptable: return "acceptable";
    case SolveStatus::kIterationLimit: return "iteration_limit";
    case SolveStatus::kTimeLimit: return "time_limit";
    case SolveStatus::kInfeasible: return "infeasible";
    case SolveStatus::kNumericalFailure: return "numerical_failure";
  }
  return "unknown";
}

void NmpcConfig::Validate() const {
  const auto require = [](bool ok, const char* field, const char* msg) {
    if (!ok) throw InputError("nmpc", field, msg);
  };
  require(num_intervals >= 2 && num_intervals <= 1000, "num_intervals", "must be in [2, 1000]");
  require(horizon_s > 0 && horizon_s <= 10, "horizon_s", "must be in (0, 10] s");
  require(rk4_substeps >= 1 && rk4_substeps <= 20, "rk4_substeps", "must be in [1, 20]");
  require(steer_rate_max_deg_s > 0, "steer_rate_max_deg_s", "must be > 0");
  require(steer_max_deg > 0 && steer_max_deg < 90, "steer_max_deg", "must be in (0, 90)");
  require(accel_max_per_mu > 0, "accel_max_per_mu", "must be > 0");
  require(decel_max_per_mu > 0, "decel_max_per_mu", "must be > 0");
  require(r_steer_rate > 0 && r_accel > 0, "r_steer_rate", "input weights must be > 0");
  require(q_speed >= 0 && p_lateral >= 0 && p_heading >= 0, "q_speed", "weights must be >= 0");
  require(ellipse_penalty > 0, "ellipse_penalty", "must be > 0");
  require(max_iter >= 1, "max_iter", "must be >= 1");
  require(tol > 0, "tol", "must be > 0");
  require(mu_init_warm > 0 && mu_init_cold > 0, "mu_init_warm", "must be > 0");
  require(deadline_ms >= 0, "deadline_ms", "must be >= 0 (0 = no deadline)");
  require(min_target_ahead_m > 0, "min_target_ahead_m", "must be > 0");
  require(max_target_heading_deg > 0 && max_target_heading_deg < 90, "max_target_heading_deg",
          "must be in (0, 90)");
}

// ------------------------------------------------------------------------------------------
// JSON lines
// ------------------------------------------------------------------------------------------

std::string ToJsonLine(const NmpcProblem& p) {
  nlohmann::json j;
  j["x0"] = p.x0;
  j["target"] = {p.target_V.x, p.target_V.y, p.target_V.yaw};
  j["v_ref"] = p.v_ref_mps;
  j["mu_cons"] = p.mu_cons;
  return j.dump();
}

NmpcProblem NmpcProblemFromJsonLine(const std::string& line, const std::string& source,
                                    int line_number) {
  const std::string where = "line " + std::to_string(line_number);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(line);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source, where, std::string("not valid JSON: ") + e.what());
  }
  const auto numbers = [&](const char* key, std::size_t count) {
    if (!j.is_object() || !j.contains(key)) throw InputError(source, where + ": " + key, "missing");
    const nlohmann::json& v = j[key];
    std::vector<double> out;
    if (count == 1) {
      if (!v.is_number()) throw InputError(source, where + ": " + key, "must be a number");
      out.push_back(v.get<double>());
    } else {
      if (!v.is_array() || v.size() != count)
        throw InputError(source, where + ": " + key,
                         "must be an array of " + std::to_string(count) + " numbers");
      for (const auto& e : v) {
        if (!e.is_number()) throw InputError(source, where + ": " + key, "must hold numbers");
        out.push_back(e.get<double>());
      }
    }
    for (double d : out)
      if (!std::isfinite(d)) throw InputError(source, where + ": " + key, "must be finite");
    return out;
  };
  NmpcProblem p;
  const std::vector<double> x0 = numbers("x0", kNx);
  std::copy(x0.begin(), x0.end(), p.x0.begin());
  const std::vector<double> t = numbers("target", 3);
  p.target_V = Pose2{t[0], t[1], t[2]};
  p.v_ref_mps = numbers("v_ref", 1)[0];
  p.mu_cons = numbers("mu_cons", 1)[0];
  if (p.mu_cons <= 0 || p.mu_cons > 2)
    throw InputError(source, where + ": mu_cons", "must be in (0, 2]");
  if (p.v_ref_mps < 0) throw InputError(source, where + ": v_ref", "must be >= 0");
  return p;
}

std::vector<NmpcProblem> ReadNmpcProblems(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open file");
  std::vector<NmpcProblem> out;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    out.push_back(NmpcProblemFromJsonLine(line, path, n));
  }
  return out;
}

// ------------------------------------------------------------------------------------------
// The TNLP
// ------------------------------------------------------------------------------------------

class Nmpc::Nlp : public Ipopt::TNLP {
 public:
  using Index = Ipopt::Index;
  using Number = Ipopt::Number;

  Nlp(const vehicle::SingleTrackParams& p, const NmpcConfig& c) : p_(p), c_(c) {
    L_.N = c.num_intervals;
    h_ = c.dt() / c.rk4_substeps;
    BuildJacobianStructure();
    BuildHessianStructure();
    w_.assign(L_.n(), 0.0);
    zl_.assign(L_.n(), 0.0);
    zu_.assign(L_.n(), 0.0);
    lam_.assign(L_.m(), 0.0);
  }

  const Layout& layout() const { return L_; }

  // Problem data for the next solve; the spline is computed once here (eq. spline2).
  void SetProblem(const NmpcProblem& prob) {
    prob_ = prob;
    const double psi_max = c_.max_target_heading_deg * kDeg;
    const double psi_ref = std::clamp(prob.target_V.yaw, -psi_max, psi_max);
    spline_ = CubicSpline::FromPoseTarget(prob.target_V.x, prob.target_V.y, psi_ref,
                                          prob.x0[kBeta]);
  }

  // ---- evaluation (also used by NmpcNlpProbe) ----
  // One interval x_{k+1} = F(x_k, u_k) in scaled variables; z = (x_k / scale, u_k).
  void IntervalValue(const double* z, double* out) const {
    double x[kNx], xn[kNx];
    for (int j = 0; j < kNx; ++j) x[j] = z[j] * kScale[j];
    const double u[kNu] = {z[kNx + kSteerRate], z[kNx + kAccel]};
    for (int s = 0; s < c_.rk4_substeps; ++s) {
      vehicle::SingleTrack9Rk4Step<double>(p_, prob_.mu_cons, x, u, h_, xn);
      std::copy(xn, xn + kNx, x);
    }
    for (int j = 0; j < kNx; ++j) out[j] = x[j] / kScale[j];
  }
  // Value and dense 9 x 11 Jacobian (row-major) by forward AutoDiff with fixed-size
  // derivative vectors (no heap; 2 us per RK4 step in the Ipopt note's probe).
  void IntervalJacobian(const double* z, double* out, double* jac) const {
    AdInterval x[kNx], xn[kNx], u[kNu];
    for (int j = 0; j < kNx; ++j) {
      x[j].value() = z[j] * kScale[j];
      x[j].derivatives().setZero();
      x[j].derivatives()[j] = kScale[j];
    }
    for (int j = 0; j < kNu; ++j) {
      u[j].value() = z[kNx + j];
      u[j].derivatives().setZero();
      u[j].derivatives()[kNx + j] = 1.0;
    }
    for (int s = 0; s < c_.rk4_substeps; ++s) {
      vehicle::SingleTrack9Rk4Step<AdInterval>(p_, prob_.mu_cons, x, u, h_, xn);
      std::copy(xn, xn + kNx, x);
    }
    for (int j = 0; j < kNx; ++j) {
      out[j] = x[j].value() / kScale[j];
      for (int c = 0; c < kNz; ++c) jac[j * kNz + c] = x[j].derivatives()[c] / kScale[j];
    }
  }
  // Squared friction utilisation of both axles at node k (without the slack), and optionally
  // its gradient with respect to kEllipseDeps.
  template <class T>
  void Utilisation(const T& beta, const T& r, const T& delta, const T& V, const T& a, T* util) const {
    const vehicle::SingleTrackTyreTerms<T> t =
        vehicle::SingleTrackTyres<T>(p_, prob_.mu_cons, beta, r, delta, V, a);
    const double nf = 1.0 / (p_.mF() * p_.g), nr = 1.0 / (p_.mR() * p_.g);
    const T lat_f = t.zeta_F * p_.C_alpha_f * t.alpha_F * nf, lon_f = t.Fx_F * nf;
    const T lat_r = t.zeta_R * p_.C_alpha_r * t.alpha_R * nr, lon_r = t.Fx_R * nr;
    util[kFront] = lat_f * lat_f + lon_f * lon_f;
    util[kRear] = lat_r * lat_r + lon_r * lon_r;
  }

  double Objective(const double* w) const {
    double f = 0.0;
    for (int k = 0; k < L_.N; ++k) {
      const double dd = w[L_.U(k, kSteerRate)], a = w[L_.U(k, kAccel)];
      const double ev = prob_.v_ref_mps - w[L_.X(k, kSpeed)];
      f += c_.r_steer_rate * dd * dd + c_.r_accel * a * a + c_.q_speed * ev * ev;
      f += c_.ellipse_penalty * (w[L_.S(k, kFront)] + w[L_.S(k, kRear)]);
    }
    double r1, r2;
    TerminalResiduals(w, &r1, &r2, nullptr, nullptr);
    const double tw = c_.TerminalCostScale();
    return f + tw * (c_.p_lateral * r1 * r1 + c_.p_heading * r2 * r2);
  }
  void Gradient(const double* w, double* g) const {
    std::fill(g, g + L_.n(), 0.0);
    for (int k = 0; k < L_.N; ++k) {
      g[L_.U(k, kSteerRate)] = 2.0 * c_.r_steer_rate * w[L_.U(k, kSteerRate)];
      g[L_.U(k, kAccel)] = 2.0 * c_.r_accel * w[L_.U(k, kAccel)];
      g[L_.X(k, kSpeed)] = -2.0 * c_.q_speed * (prob_.v_ref_mps - w[L_.X(k, kSpeed)]);
      g[L_.S(k, kFront)] = c_.ellipse_penalty;
      g[L_.S(k, kRear)] = c_.ellipse_penalty;
    }
    double r1, r2, J1[3], J2[3];
    TerminalResiduals(w, &r1, &r2, J1, J2);
    const int idx[3] = {L_.X(L_.N, kPosX), L_.X(L_.N, kPosY), L_.X(L_.N, kYaw)};
    const double tw = c_.TerminalCostScale();
    for (int i = 0; i < 3; ++i)
      g[idx[i]] += tw * 2.0 * (c_.p_lateral * r1 * J1[i] + c_.p_heading * r2 * J2[i]);
  }
  // r1 = S(x_N) - y_N, r2 = atan(S'(x_N)) - psi_N and their gradients over (x_N, y_N, psi_N).
  void TerminalResiduals(const double* w, double* r1, double* r2, double* J1, double* J2) const {
    const double xN = w[L_.X(L_.N, kPosX)];
    const double slope = spline_.Slope(xN);
    *r1 = spline_.Value(xN) - w[L_.X(L_.N, kPosY)];
    *r2 = std::atan(slope) - w[L_.X(L_.N, kYaw)];
    if (J1) {
      J1[0] = slope, J1[1] = -1.0, J1[2] = 0.0;
      J2[0] = spline_.SecondDerivative(xN) / (1.0 + slope * slope), J2[1] = 0.0, J2[2] = -1.0;
    }
  }

  void Constraints(const double* w, double* g) {
    for (int j = 0; j < kNx; ++j) g[L_.RowNode(0, j)] = w[L_.X(0, j)];
    for (int k = 0; k < L_.N; ++k) {
      double next[kNx];
      IntervalValue(&w[L_.X(k, 0)], next);
      for (int j = 0; j < kNx; ++j) g[L_.RowNode(k + 1, j)] = w[L_.X(k + 1, j)] - next[j];
      double util[kAxles];
      Utilisation<double>(w[L_.X(k, kBeta)], w[L_.X(k, kYawRate)], w[L_.X(k, kDelta)],
                          w[L_.X(k, kSpeed)], w[L_.U(k, kAccel)], util);
      for (int a = 0; a < kAxles; ++a) g[L_.RowEllipse(k, a)] = util[a] - w[L_.S(k, a)];
    }
  }
  void JacobianValues(const double* w, double* v) {
    int e = 0;
    for (int j = 0; j < kNx; ++j) v[e++] = 1.0;
    for (int k = 0; k < L_.N; ++k) {
      double next[kNx], jac[kNx * kNz];
      IntervalJacobian(&w[L_.X(k, 0)], next, jac);
      for (int j = 0; j < kNx; ++j) {
        for (int c = 0; c < kNz; ++c)
          if (kDep[j][c]) v[e++] = -jac[j * kNz + c];
        v[e++] = 1.0;  // x_{k+1, j}
      }
    }
    for (int k = 0; k < L_.N; ++k) {
      AdEllipse in[5];
      for (int d = 0; d < 5; ++d) {
        const int c = kEllipseDeps[d];
        in[d].value() = w[L_.X(k, 0) + c];
        in[d].derivatives().setZero();
        in[d].derivatives()[d] = 1.0;
      }
      AdEllipse util[kAxles];
      Utilisation<AdEllipse>(in[0], in[1], in[2], in[3], in[4], util);
      for (int a = 0; a < kAxles; ++a) {
        for (int d = 0; d < 5; ++d) v[e++] = util[a].derivatives()[d];
        v[e++] = -1.0;  // slack
      }
    }
    TELEOPSIM_CHECK(e == static_cast<int>(jac_rows_.size()), "Jacobian value count");
  }
  // Hessian of the Lagrangian sigma f + lambda' g, lower triangle: Gauss-Newton on the cost;
  // with kGaussNewtonKinematic also -lambda' (curvature of x_{k+1} - F) for the position rows
  // approximated at Euler level, F_x ~ x + h V cos(theta), F_y ~ y + h V sin(theta),
  // theta = psi + beta (so d theta = d psi + d beta):
  //   d2/dtheta2 = -h V (lx cos + ly sin),  d2/dtheta dV = h (-lx sin + ly cos),  d2/dV2 = 0,
  // entering with a minus sign because g = x_{k+1} - F.
  void HessianValues(const double* w, double obj_factor, const double* lambda, double* v) const {
    int e = 0;
    const bool kin = c_.hessian == NmpcHessian::kGaussNewtonKinematic;
    const bool euler = c_.hessian == NmpcHessian::kEulerExact;
    const double hk = c_.dt();
    for (int k = 0; k < L_.N; ++k) {
      v[e++] = obj_factor * 2.0 * c_.r_steer_rate;
      v[e++] = obj_factor * 2.0 * c_.r_accel;
      v[e++] = obj_factor * 2.0 * c_.q_speed;
      if (kin) {
        const double th = w[L_.X(k, kYaw)] + w[L_.X(k, kBeta)], V = w[L_.X(k, kSpeed)];
        const double lx = lambda[L_.RowNode(k + 1, kPosX)], ly = lambda[L_.RowNode(k + 1, kPosY)];
        const double c = std::cos(th), s = std::sin(th);
        const double tt = hk * V * (lx * c + ly * s);  // theta-theta
        const double tv = hk * (lx * s - ly * c);       // theta-V
        // entries (beta,beta), (yaw,beta), (yaw,yaw), (V,beta), (V,yaw)
        v[e++] = tt;
        v[e++] = tt;
        v[e++] = tt;
        v[e++] = tv;
        v[e++] = tv;
      }
      if (euler) e += DynamicsCurvature(w, k, lambda, &v[e]);
      if (c_.hessian != NmpcHessian::kGaussNewton) e += EllipseCurvature(w, k, lambda, &v[e]);
    }
    double r1, r2, J1[3], J2[3];  // over (x_N, y_N, psi_N)
    TerminalResiduals(w, &r1, &r2, J1, J2);
    for (const auto& [a, b] : kTerminalPairs)
      v[e++] = obj_factor * c_.TerminalCostScale() * 2.0 *
               (c_.p_lateral * J1[a] * J1[b] + c_.p_heading * J2[a] * J2[b]);
  }

  // Generalised Gauss-Newton curvature of the friction ellipse rows (convex-over-nonlinear:
  // g = |v|^2 with v = (lat, lon) / (m_A g), so lambda d2g ~ 2 lambda J_v' J_v, PSD for the
  // lambda >= 0 of an active upper bound): the dropped curvature of active ellipse rows made
  // Ipopt cycle on low-friction problems. 15 lower-triangle entries over kEllipseDeps.
  int EllipseCurvature(const double* w, int k, const double* lambda, double* v) const {
    AdEllipse in[5];
    for (int d = 0; d < 5; ++d) {
      in[d].value() = w[L_.X(k, 0) + kEllipseDeps[d]];
      in[d].derivatives().setZero();
      in[d].derivatives()[d] = 1.0;
    }
    const vehicle::SingleTrackTyreTerms<AdEllipse> t =
        vehicle::SingleTrackTyres<AdEllipse>(p_, prob_.mu_cons, in[0], in[1], in[2], in[3], in[4]);
    const double nf = 1.0 / (p_.mF() * p_.g), nr = 1.0 / (p_.mR() * p_.g);
    const AdEllipse comp[4] = {AdEllipse(t.zeta_F * p_.C_alpha_f * t.alpha_F * nf),
                               AdEllipse(t.Fx_F * nf),
                               AdEllipse(t.zeta_R * p_.C_alpha_r * t.alpha_R * nr),
                               AdEllipse(t.Fx_R * nr)};
    const double lf = std::max(0.0, lambda[L_.RowEllipse(k, kFront)]);
    const double lr = std::max(0.0, lambda[L_.RowEllipse(k, kRear)]);
    int e = 0;
    for (int a = 0; a < 5; ++a)
      for (int b = 0; b <= a; ++b) {
        double h = 0.0;
        for (int q = 0; q < 4; ++q)
          h += (q < 2 ? lf : lr) * comp[q].derivatives()[a] * comp[q].derivatives()[b];
        v[e++] = 2.0 * h;
      }
    return e;
  }

  // Euler-level exact curvature of the dynamics rows: with F ~ x + h f(x, u) (continuous
  // eq. statesDot) and g_j = z_{k+1,j} - F_j / S_j, lambda' d2g = -h S (d2 sum_j (lambda_j /
  // S_j) f_j) S. The RK4 step's exact Hessian differs by O(h). 45 entries over kCurvedVars.
  int DynamicsCurvature(const double* w, int k, const double* lambda, double* v) const {
    if (reference_curvature_) return DynamicsCurvatureNested(w, k, lambda, v);
    using J = Jet2<kNc>;
    J z[kNz], f[kNx];
    for (int c = 0; c < kNz; ++c) z[c] = J(w[L_.X(k, 0) + c] * (c < kNx ? kScale[c] : 1.0));
    for (int q = 0; q < kNc; ++q) {  // seed d/dz_q (physical = scale * NLP variable)
      const int c = kCurvedVars[q];
      z[c].g[q] = c < kNx ? kScale[c] : 1.0;
    }
    // The tyre terms (most of the arithmetic) depend on 5 of the 9 variables: evaluated with
    // 5 directions (15 second-order entries instead of 45), then embedded (exact: the other
    // 4 variables enter them with zero derivatives).
    using J5 = Jet2<5>;
    J5 in[5];
    for (int i = 0; i < 5; ++i) {
      const int c = kEllipseDeps[i];
      in[i] = J5::Variable(z[c].v, i, c < kNx ? kScale[c] : 1.0);
    }
    const vehicle::SingleTrackTyreTerms<J5> t5 =
        vehicle::SingleTrackTyres<J5>(p_, prob_.mu_cons, in[0], in[1], in[2], in[3], in[4]);
    const auto lift = [](const J5& a) {
      J b(a.v);
      for (int i = 0, e = 0; i < 5; ++i) {
        b.g[kTyreInCurved[i]] = a.g[i];
        for (int j = 0; j <= i; ++j, ++e) {
          const int qi = kTyreInCurved[i], qj = kTyreInCurved[j];  // qi >= qj: increasing map
          b.h[qi * (qi + 1) / 2 + qj] = a.h[e];
        }
      }
      return b;
    };
    vehicle::SingleTrackTyreTerms<J> t;
    t.Fx_F = lift(t5.Fx_F);
    t.Fx_R = lift(t5.Fx_R);
    t.zeta_F = lift(t5.zeta_F);
    t.zeta_R = lift(t5.zeta_R);
    t.alpha_F = lift(t5.alpha_F);
    t.alpha_R = lift(t5.alpha_R);
    t.v_den = lift(t5.v_den);
    vehicle::SingleTrack9DerivativeGivenTyres<J>(p_, z, z + kNx, t, f);
    J::Hess H = J::Hess::Zero();  // packed lower triangle: (a, b <= a) in the order Ipopt gets
    for (int j = 0; j < kNx; ++j) {
      const double mu = -c_.dt() * lambda[L_.RowNode(k + 1, j)] / kScale[j];
      if (mu != 0.0) H += mu * f[j].h;
    }
    std::copy(H.data(), H.data() + J::kPacked, v);
    return J::kPacked;
  }

  // The same by Eigen's nested AutoDiffScalar over all 9 curved variables: the reference the
  // Jet2 evaluation is tested against (~1.8x slower over the whole Hessian, docs/nmpc.md).
  int DynamicsCurvatureNested(const double* w, int k, const double* lambda, double* v) const {
    AdOuter z[kNz], f[kNx];
    for (int c = 0; c < kNz; ++c) {
      const double scale = c < kNx ? kScale[c] : 1.0;
      z[c].value() = AdInner(w[L_.X(k, 0) + c] * scale);
      z[c].value().derivatives().setZero();
      z[c].derivatives().setConstant(AdInner(0.0));
      for (int q = 0; q < kNc; ++q) z[c].derivatives()[q].derivatives().setZero();
    }
    for (int q = 0; q < kNc; ++q) {  // seed d/dz_q (physical = scale * NLP variable)
      const int c = kCurvedVars[q];
      const double scale = c < kNx ? kScale[c] : 1.0;
      z[c].value().derivatives()[q] = scale;
      z[c].derivatives()[q] = AdInner(scale);
      z[c].derivatives()[q].derivatives().setZero();
    }
    vehicle::SingleTrack9Derivative<AdOuter>(p_, prob_.mu_cons, z, z + kNx, f);
    Eigen::Matrix<double, kNc, kNc> H = Eigen::Matrix<double, kNc, kNc>::Zero();
    for (int j = 0; j < kNx; ++j) {
      const double mu = -c_.dt() * lambda[L_.RowNode(k + 1, j)] / kScale[j];
      if (mu == 0.0) continue;
      for (int a = 0; a < kNc; ++a) H.row(a) += mu * f[j].derivatives()[a].derivatives().transpose();
    }
    int e = 0;
    for (int a = 0; a < kNc; ++a)
      for (int b = 0; b <= a; ++b) v[e++] = H(a, b);
    return e;
  }

  // Tests: evaluate the dynamics curvature by the nested evaluation over all 9 variables.
  void set_reference_curvature(bool on) { reference_curvature_ = on; }

  const std::vector<int>& jac_rows() const { return jac_rows_; }
  const std::vector<int>& jac_cols() const { return jac_cols_; }
  const std::vector<int>& hess_rows() const { return hess_rows_; }
  const std::vector<int>& hess_cols() const { return hess_cols_; }

  // Bounds for the current problem.
  void Bounds(double* x_l, double* x_u, double* g_l, double* g_u) const {
    std::fill(x_l, x_l + L_.n(), -kInf);
    std::fill(x_u, x_u + L_.n(), kInf);
    const double steer_max = c_.steer_max_deg * kDeg, rate_max = c_.steer_rate_max_deg_s * kDeg;
    for (int k = 0; k < L_.N; ++k) {
      x_l[L_.U(k, kSteerRate)] = -rate_max;
      x_u[L_.U(k, kSteerRate)] = rate_max;
      x_l[L_.U(k, kAccel)] = -c_.decel_max_per_mu * prob_.mu_cons;
      x_u[L_.U(k, kAccel)] = c_.accel_max_per_mu * prob_.mu_cons;
      x_l[L_.S(k, kFront)] = x_l[L_.S(k, kRear)] = 0.0;
    }
    for (int k = 1; k <= L_.N; ++k) {  // node 0 is fixed by the x0 equality constraints
      x_l[L_.X(k, kDelta)] = -steer_max;
      x_u[L_.X(k, kDelta)] = steer_max;
      x_l[L_.X(k, kSpeed)] = 0.0;
    }
    for (int j = 0; j < kNx; ++j) g_l[L_.RowNode(0, j)] = g_u[L_.RowNode(0, j)] = prob_.x0[j] / kScale[j];
    for (int k = 1; k <= L_.N; ++k)
      for (int j = 0; j < kNx; ++j) g_l[L_.RowNode(k, j)] = g_u[L_.RowNode(k, j)] = 0.0;
    const double mu2 = prob_.mu_cons * prob_.mu_cons;
    for (int k = 0; k < L_.N; ++k)
      for (int a = 0; a < kAxles; ++a) {
        g_l[L_.RowEllipse(k, a)] = -kInf;
        g_u[L_.RowEllipse(k, a)] = mu2;
      }
  }

  // x0 propagated with constant inputs (cold start), slacks = slack.
  void Rollout(double steer_rate, double accel, double slack, double* w) const {
    for (int j = 0; j < kNx; ++j) w[L_.X(0, j)] = prob_.x0[j] / kScale[j];
    const double rate_max = c_.steer_rate_max_deg_s * kDeg;
    for (int k = 0; k < L_.N; ++k) {
      w[L_.U(k, kSteerRate)] = std::clamp(steer_rate, -rate_max, rate_max);
      w[L_.U(k, kAccel)] = accel;
      IntervalValue(&w[L_.X(k, 0)], &w[L_.X(k + 1, 0)]);
      w[L_.S(k, kFront)] = w[L_.S(k, kRear)] = slack;
    }
  }

  // ---- Ipopt TNLP ----
  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = L_.n();
    m = L_.m();
    nnz_jac_g = static_cast<Index>(jac_rows_.size());
    nnz_h_lag = c_.hessian != NmpcHessian::kLimitedMemory ? static_cast<Index>(hess_rows_.size()) : 0;
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index, Number* x_l, Number* x_u, Index, Number* g_l, Number* g_u) override {
    Bounds(x_l, x_u, g_l, g_u);
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U,
                          Index m, bool init_lambda, Number* lambda) override {
    if (init_x) std::copy(w_.begin(), w_.end(), x);
    if (init_z) {
      std::copy(zl_.begin(), zl_.end(), z_L);
      std::copy(zu_.begin(), zu_.end(), z_U);
    }
    if (init_lambda) std::copy(lam_.begin(), lam_.end(), lambda);
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& obj_value) override {
    const auto t0 = std::chrono::steady_clock::now();
    obj_value = Objective(x);
    eval_ms_ += MsSince(t0);
    return std::isfinite(obj_value);
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* grad_f) override {
    const auto t0 = std::chrono::steady_clock::now();
    Gradient(x, grad_f);
    eval_ms_ += MsSince(t0);
    return AllFinite(grad_f, n);
  }
  bool eval_g(Index, const Number* x, bool, Index m, Number* g) override {
    const auto t0 = std::chrono::steady_clock::now();
    Constraints(x, g);
    eval_ms_ += MsSince(t0);
    return AllFinite(g, m);
  }
  bool eval_jac_g(Index, const Number* x, bool, Index, Index nele_jac, Index* iRow, Index* jCol,
                  Number* values) override {
    if (values == nullptr) {
      std::copy(jac_rows_.begin(), jac_rows_.end(), iRow);
      std::copy(jac_cols_.begin(), jac_cols_.end(), jCol);
      return true;
    }
    const auto t0 = std::chrono::steady_clock::now();
    JacobianValues(x, values);
    eval_ms_ += MsSince(t0);
    return AllFinite(values, nele_jac);
  }
  bool eval_h(Index, const Number* x, bool, Number obj_factor, Index, const Number* lambda, bool,
              Index nele_hess, Index* iRow, Index* jCol, Number* values) override {
    if (c_.hessian == NmpcHessian::kLimitedMemory) return false;
    if (values == nullptr) {
      std::copy(hess_rows_.begin(), hess_rows_.end(), iRow);
      std::copy(hess_cols_.begin(), hess_cols_.end(), jCol);
      return true;
    }
    const auto t0 = std::chrono::steady_clock::now();
    HessianValues(x, obj_factor, lambda, values);
    eval_ms_ += MsSince(t0);
    return AllFinite(values, nele_hess);
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_L,
                         const Number* z_U, Index m, const Number*, const Number* lambda,
                         Number obj_value, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    sol_w_.assign(x, x + n);
    sol_zl_.assign(z_L, z_L + n);
    sol_zu_.assign(z_U, z_U + n);
    sol_lam_.assign(lambda, lambda + m);
    sol_obj_ = obj_value;
    have_solution_ = true;
  }
  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number, Number,
                             Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    iterations_ = iter;
    // Wall-clock deadline: max_cpu_time accumulates across ReOptimizeTNLP in Ipopt 3.11.9
    // and there is no max_wall_time (docs/nmpc.md).
    if (c_.deadline_ms > 0 && std::chrono::steady_clock::now() > deadline_) {
      deadline_hit_ = true;
      return false;
    }
    return true;
  }

  // ---- state shared with Nmpc::Solve ----
  std::vector<double> w_, zl_, zu_, lam_;  // starting point (shifted previous solution)
  std::vector<double> sol_w_, sol_zl_, sol_zu_, sol_lam_;  // last finalize_solution
  double sol_obj_ = 0;
  bool have_solution_ = false;
  bool reference_curvature_ = false;  // set_reference_curvature
  int iterations_ = 0;
  double eval_ms_ = 0;
  bool deadline_hit_ = false;
  std::chrono::steady_clock::time_point deadline_;
  const NmpcProblem& problem() const { return prob_; }
  const CubicSpline& spline() const { return spline_; }
  double h() const { return h_; }

 private:
  static bool AllFinite(const double* v, int n) {
    for (int i = 0; i < n; ++i)
      if (!std::isfinite(v[i])) return false;
    return true;
  }
  void BuildJacobianStructure() {
    for (int j = 0; j < kNx; ++j) Add(L_.RowNode(0, j), L_.X(0, j));
    for (int k = 0; k < L_.N; ++k)
      for (int j = 0; j < kNx; ++j) {
        for (int c = 0; c < kNz; ++c)
          if (kDep[j][c]) Add(L_.RowNode(k + 1, j), L_.X(k, 0) + c);
        Add(L_.RowNode(k + 1, j), L_.X(k + 1, j));
      }
    for (int k = 0; k < L_.N; ++k)
      for (int a = 0; a < kAxles; ++a) {
        for (int d : kEllipseDeps) Add(L_.RowEllipse(k, a), L_.X(k, 0) + d);
        Add(L_.RowEllipse(k, a), L_.S(k, a));
      }
  }
  void Add(int r, int c) {
    jac_rows_.push_back(r);
    jac_cols_.push_back(c);
  }
  void BuildHessianStructure() {
    const auto add = [&](int r, int c) {
      hess_rows_.push_back(std::max(r, c));  // lower triangle: row >= col
      hess_cols_.push_back(std::min(r, c));
    };
    for (int k = 0; k < L_.N; ++k) {
      for (int idx : {L_.U(k, kSteerRate), L_.U(k, kAccel), L_.X(k, kSpeed)}) add(idx, idx);
      if (c_.hessian == NmpcHessian::kGaussNewtonKinematic) {
        add(L_.X(k, kBeta), L_.X(k, kBeta));
        add(L_.X(k, kYaw), L_.X(k, kBeta));
        add(L_.X(k, kYaw), L_.X(k, kYaw));
        add(L_.X(k, kSpeed), L_.X(k, kBeta));
        add(L_.X(k, kSpeed), L_.X(k, kYaw));
      }
      if (c_.hessian == NmpcHessian::kEulerExact)
        for (int a = 0; a < kNc; ++a)
          for (int b = 0; b <= a; ++b)
            add(L_.X(k, 0) + kCurvedVars[a], L_.X(k, 0) + kCurvedVars[b]);
      if (c_.hessian != NmpcHessian::kGaussNewton)
        for (int a = 0; a < 5; ++a)
          for (int b = 0; b <= a; ++b)
            add(L_.X(k, 0) + kEllipseDeps[a], L_.X(k, 0) + kEllipseDeps[b]);  // duplicates sum
    }
    const int idx[3] = {L_.X(L_.N, kPosX), L_.X(L_.N, kPosY), L_.X(L_.N, kYaw)};
    for (const auto& [a, b] : kTerminalPairs) {
      hess_rows_.push_back(std::max(idx[a], idx[b]));  // lower triangle: row >= col
      hess_cols_.push_back(std::min(idx[a], idx[b]));
    }
  }
  // (x_N, y_N, psi_N) index pairs of the terminal 3 x 3 block, each unordered pair once.
  static constexpr std::array<std::pair<int, int>, 6> kTerminalPairs = {
      {{0, 0}, {1, 0}, {1, 1}, {2, 0}, {2, 1}, {2, 2}}};

  vehicle::SingleTrackParams p_;
  NmpcConfig c_;
  Layout L_;
  double h_ = 0;
  NmpcProblem prob_;
  CubicSpline spline_;
  std::vector<int> jac_rows_, jac_cols_, hess_rows_, hess_cols_;
};

// ------------------------------------------------------------------------------------------
// Nmpc
// ------------------------------------------------------------------------------------------

struct Nmpc::IpoptState {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  Ipopt::SmartPtr<Nlp> nlp;
  bool initialized = false;  // OptimizeTNLP called once; afterwards ReOptimizeTNLP
  KktSolverStats kkt;
  bool riccati = false;
#if TELEOPSIM_IPOPT_CUSTOM_KKT
  Ipopt::SmartPtr<Ipopt::AlgorithmBuilder> builder;  // holds the Riccati KKT solver
  Ipopt::SmartPtr<Ipopt::NLP> adapter;               // our TNLPAdapter around nlp
#endif
  bool have_previous = false;  // sol_* hold a solution usable for the warm start
  int shifts_since_solution = 0;  // intervals the stored plan has aged without a new solution
};

Nmpc::Nmpc(const vehicle::SingleTrackParams& params, const NmpcConfig& config)
    : params_(params), config_(config), ipopt_(std::make_unique<IpoptState>()) {
  params_.Validate();
  config_.Validate();
  ipopt_->nlp = new Nlp(params_, config_);
  ipopt_->app = IpoptApplicationFactory();
  Ipopt::OptionsList& o = *ipopt_->app->Options();
  o.SetIntegerValue("print_level", config_.print_level);
  o.SetStringValue("sb", "yes");
  o.SetIntegerValue("max_iter", config_.max_iter);
  o.SetNumericValue("tol", config_.tol);
  o.SetStringValue("mu_strategy", "monotone");
  o.SetStringValue("hessian_approximation",
                   config_.hessian == NmpcHessian::kLimitedMemory ? "limited-memory" : "exact");
  // Warm start: keep the shifted iterate and its multipliers as they are (tiny pushes).
  o.SetNumericValue("warm_start_bound_push", 1e-9);
  o.SetNumericValue("warm_start_bound_frac", 1e-9);
  o.SetNumericValue("warm_start_slack_bound_push", 1e-9);
  o.SetNumericValue("warm_start_slack_bound_frac", 1e-9);
  o.SetNumericValue("warm_start_mult_bound_push", 1e-9);
  // MUMPS settings measured faster in the Ipopt note's second probe.
  o.SetIntegerValue("mumps_scaling", 0);
  o.SetIntegerValue("mumps_pivot_order", 6);
  o.SetIntegerValue("mumps_mem_percent", 10);
  if (!config_.ipopt_extra_options.empty()) {
    std::istringstream is(config_.ipopt_extra_options);
    if (!o.ReadFromStream(*ipopt_->app->Jnlst(), is))
      throw InputError("nmpc", "ipopt_extra_options", "Ipopt rejected an option");
  }
#if TELEOPSIM_IPOPT_CUSTOM_KKT
  if (config_.kkt == NmpcKkt::kRiccati && config_.hessian != NmpcHessian::kLimitedMemory) {
    // Where each NLP variable sits in the Riccati solver's stage-major vector
    // [x_0 w_0 ... x_{N-1} w_{N-1} x_N], w_k = (u_k, s_F,k, s_R,k).
    const Layout& L = ipopt_->nlp->layout();
    StageLayout sl;
    sl.N = L.N;
    sl.z_index.assign(L.n(), -1);
    constexpr int kStage = kNx + kNu + kAxles;
    static_assert(kNx == 9 && kNu + kAxles == 4, "StageRiccati<9, 4> is instantiated");
    for (int k = 0; k <= L.N; ++k)
      for (int j = 0; j < kNx; ++j) sl.z_index[L.X(k, j)] = k * kStage + j;
    for (int k = 0; k < L.N; ++k) {
      for (int j = 0; j < kNu; ++j) sl.z_index[L.U(k, j)] = k * kStage + kNx + j;
      for (int a = 0; a < kAxles; ++a) sl.z_index[L.S(k, a)] = k * kStage + kNx + kNu + a;
    }
    // A linear_solver given in ipopt_extra_options (read above) wins; GetStringValue is true
    // only for a value that was set, not for Ipopt's default.
    std::string solver;
    if (!o.GetStringValue("linear_solver", solver, "")) {
      solver = "custom";
      o.SetStringValue("linear_solver", solver);
    }
    if (solver == "custom") {
      ipopt_->builder = new Ipopt::AlgorithmBuilder(MakeStageKktSolver(std::move(sl), &ipopt_->kkt));
      ipopt_->riccati = true;
    }
  }
#endif
  const Ipopt::ApplicationReturnStatus st = ipopt_->app->Initialize();
  TELEOPSIM_CHECK(st == Ipopt::Solve_Succeeded, "Ipopt initialisation failed");
}

const KktSolverStats& Nmpc::kkt_stats() const { return ipopt_->kkt; }
bool Nmpc::uses_riccati_kkt() const { return ipopt_->riccati; }

Nmpc::~Nmpc() = default;

void Nmpc::ResetWarmStart() { ipopt_->have_previous = false; }

// Moves the stored solution one interval on: node k+1 becomes node k, expressed in the frame
// of the predicted pose at node 1 (the pose reset of the next solve); the last node is
// re-simulated with the last input. Multipliers follow their constraints; the position rows'
// multipliers rotate with the frame (lambda' = R^T lambda keeps lambda' c' = lambda c).
void Nmpc::ShiftStoredSolution() {
  Nlp& nlp = *ipopt_->nlp;
  const Layout& L = nlp.layout();
  std::vector<double>& w = nlp.sol_w_;
  std::vector<double>& zl = nlp.sol_zl_;
  std::vector<double>& zu = nlp.sol_zu_;
  std::vector<double>& lam = nlp.sol_lam_;
  const double px = w[L.X(1, kPosX)], py = w[L.X(1, kPosY)], psi = w[L.X(1, kYaw)];
  const double c = std::cos(psi), s = std::sin(psi);
  const auto shift_block = [&](std::vector<double>& v, int first, int len, int stride, int count) {
    for (int k = 0; k + 1 < count; ++k)
      std::copy(&v[first + (k + 1) * stride], &v[first + (k + 1) * stride] + len, &v[first + k * stride]);
  };
  for (std::vector<double>* v : {&w, &zl, &zu}) {
    shift_block(*v, L.X(0, 0), kNx, kNz, L.N + 1);       // states: node k <- node k+1
    shift_block(*v, L.U(0, 0), kNu, kNz, L.N);           // inputs: u_k <- u_{k+1}, last kept
    shift_block(*v, L.S(0, 0), kAxles, kAxles, L.N);     // slacks
  }
  for (int k = 0; k < L.N; ++k) {  // re-express nodes 0..N-1 in the new frame
    const double dx = w[L.X(k, kPosX)] - px, dy = w[L.X(k, kPosY)] - py;
    w[L.X(k, kPosX)] = c * dx + s * dy;
    w[L.X(k, kPosY)] = -s * dx + c * dy;
    w[L.X(k, kYaw)] -= psi;
  }
  nlp.IntervalValue(&w[L.X(L.N - 1, 0)], &w[L.X(L.N, 0)]);
  shift_block(lam, L.RowNode(0, 0), kNx, kNx, L.N + 1);
  shift_block(lam, L.RowEllipse(0, 0), kAxles, kAxles, L.N);
  for (int k = 0; k <= L.N; ++k) {
    const double lx = lam[L.RowNode(k, kPosX)], ly = lam[L.RowNode(k, kPosY)];
    lam[L.RowNode(k, kPosX)] = c * lx + s * ly;
    lam[L.RowNode(k, kPosY)] = -s * lx + c * ly;
  }
}

NmpcResult Nmpc::Solve(const NmpcProblem& problem) {
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = ThreadCpuMs();
  NmpcResult r;
  Nlp& nlp = *ipopt_->nlp;
  const Layout& L = nlp.layout();
  // The stored plan ages by one interval per call whatever happens below.
  bool warm = false;
  // A plan that has aged by half the horizon without a new solution is a poor start.
  if (ipopt_->shifts_since_solution >= L.N / 2) ipopt_->have_previous = false;
  if (ipopt_->have_previous && config_.warm_start) {
    ShiftStoredSolution();
    ++ipopt_->shifts_since_solution;
    warm = true;
  }
  const auto finish = [&](SolveStatus st, std::string why) {
    r.status = st;
    r.reason = std::move(why);
    r.wall_ms = MsSince(t0);
    r.cpu_ms = ThreadCpuMs() - cpu0;
    return r;
  };
  bool finite = std::isfinite(problem.v_ref_mps) && std::isfinite(problem.mu_cons) &&
                std::isfinite(problem.target_V.x) && std::isfinite(problem.target_V.y) &&
                std::isfinite(problem.target_V.yaw);
  for (double v : problem.x0) finite = finite && std::isfinite(v);
  if (!finite) return finish(SolveStatus::kNumericalFailure, "non-finite problem data");
  if (problem.mu_cons <= 0.0) return finish(SolveStatus::kInfeasible, "mu_cons <= 0");
  if (problem.target_V.x < config_.min_target_ahead_m)
    return finish(SolveStatus::kInfeasible, "target not ahead of the vehicle");

  try {
    nlp.SetProblem(problem);
    if (warm) {
      nlp.w_ = nlp.sol_w_;
      nlp.zl_ = nlp.sol_zl_;
      nlp.zu_ = nlp.sol_zu_;
      nlp.lam_ = nlp.sol_lam_;
    } else {
      nlp.Rollout(0.0, 0.0, 0.0, nlp.w_.data());
    }
    Ipopt::OptionsList& o = *ipopt_->app->Options();
    o.SetStringValue("warm_start_init_point", warm ? "yes" : "no");
    o.SetNumericValue("mu_init", warm ? config_.mu_init_warm : config_.mu_init_cold);
    nlp.iterations_ = 0;
    nlp.eval_ms_ = 0;
    nlp.deadline_hit_ = false;
    nlp.have_solution_ = false;
    // The deadline applies to warm-started solves; a cold solve is the initialisation (first
    // call, or after N/2 intervals without a solution) and may take several times longer.
    nlp.deadline_ = warm ? t0 + std::chrono::microseconds(static_cast<long>(config_.deadline_ms * 1000))
                         : std::chrono::steady_clock::time_point::max();
    double lin_before = 0;
    if (ipopt_->initialized && Ipopt::IsValid(ipopt_->app->IpoptDataObject()))
      lin_before = ipopt_->app->IpoptDataObject()->TimingStats().PDSystemSolverTotal().TotalCpuTime();
    Ipopt::ApplicationReturnStatus st;
#if TELEOPSIM_IPOPT_CUSTOM_KKT
    if (ipopt_->riccati) {
      // What OptimizeTNLP does, with our algorithm builder (linear_solver = custom).
      if (!ipopt_->initialized) {
        ipopt_->adapter = new Ipopt::TNLPAdapter(Ipopt::SmartPtr<Ipopt::TNLP>(&nlp),
                                                 Ipopt::ConstPtr(ipopt_->app->Jnlst()));
        st = ipopt_->app->OptimizeNLP(ipopt_->adapter, ipopt_->builder);
      } else {
        st = ipopt_->app->ReOptimizeNLP(ipopt_->adapter);
      }
    } else
#endif
    {
      st = ipopt_->initialized ? ipopt_->app->ReOptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(&nlp))
                               : ipopt_->app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(&nlp));
    }
    ipopt_->initialized = true;
    if (Ipopt::IsValid(ipopt_->app->IpoptDataObject())) {
      const double lin =
          ipopt_->app->IpoptDataObject()->TimingStats().PDSystemSolverTotal().TotalCpuTime();
      r.linear_solver_ms = 1e3 * (lin >= lin_before ? lin - lin_before : lin);
    }
    r.iterations = nlp.iterations_;
    r.eval_ms = nlp.eval_ms_;
    switch (st) {
      case Ipopt::Solve_Succeeded: r.status = SolveStatus::kConverged; break;
      case Ipopt::Solved_To_Acceptable_Level: r.status = SolveStatus::kAcceptable; break;
      case Ipopt::Maximum_Iterations_Exceeded: r.status = SolveStatus::kIterationLimit; break;
      case Ipopt::User_Requested_Stop:
      case Ipopt::Maximum_CpuTime_Exceeded: r.status = SolveStatus::kTimeLimit; break;
      case Ipopt::Infeasible_Problem_Detected:
      case Ipopt::Restoration_Failed:
      case Ipopt::Not_Enough_Degrees_Of_Freedom: r.status = SolveStatus::kInfeasible; break;
      default: r.status = SolveStatus::kNumericalFailure; break;
    }
    r.reason = "ipopt status " + std::to_string(static_cast<int>(st));
  } catch (const std::exception& e) {
    r.status = SolveStatus::kNumericalFailure;
    r.reason = std::string("exception: ") + e.what();
  } catch (...) {
    r.status = SolveStatus::kNumericalFailure;
    r.reason = "unknown exception";
  }
  if (nlp.have_solution_ && static_cast<int>(nlp.sol_w_.size()) == L.n()) {
    const std::vector<double>& w = nlp.sol_w_;
    bool ok = true;
    for (double v : w) ok = ok && std::isfinite(v);
    if (!ok && IsUsable(r.status)) {
      r.status = SolveStatus::kNumericalFailure;
      r.reason = "non-finite solution";
    }
    r.states.resize(L.N + 1);
    r.inputs.resize(L.N);
    for (int k = 0; k <= L.N; ++k)
      for (int j = 0; j < kNx; ++j) r.states[k][j] = w[L.X(k, j)] * kScale[j];
    for (int k = 0; k < L.N; ++k) {
      for (int j = 0; j < kNu; ++j) r.inputs[k][j] = w[L.U(k, j)];
      r.max_ellipse_slack = std::max({r.max_ellipse_slack, w[L.S(k, kFront)], w[L.S(k, kRear)]});
    }
    r.steer_rate_radps = r.inputs[0][kSteerRate];
    r.accel_mps2 = r.inputs[0][kAccel];
    r.cost = nlp.sol_obj_;
  }
  if (IsUsable(r.status)) {
    ipopt_->have_previous = true;  // sol_* now hold this solution for the next warm start
    ipopt_->shifts_since_solution = 0;
  } else if (warm) {
    // Keep the previous plan (already shifted above) as the next warm start: restore it.
    nlp.sol_w_ = nlp.w_;
    nlp.sol_zl_ = nlp.zl_;
    nlp.sol_zu_ = nlp.zu_;
    nlp.sol_lam_ = nlp.lam_;
  }
  r.wall_ms = MsSince(t0);
  r.cpu_ms = ThreadCpuMs() - cpu0;
  return r;
}

// ------------------------------------------------------------------------------------------
// NmpcNlpProbe
// ------------------------------------------------------------------------------------------

NmpcNlpProbe::NmpcNlpProbe(const vehicle::SingleTrackParams& params, const NmpcConfig& config,
                           const NmpcProblem& problem)
    : nlp_(std::make_unique<Nmpc::Nlp>(params, config)) {
  nlp_->SetProblem(problem);
}
NmpcNlpProbe::~NmpcNlpProbe() = default;
int NmpcNlpProbe::num_variables() const { return nlp_->layout().n(); }
int NmpcNlpProbe::num_constraints() const { return nlp_->layout().m(); }
double NmpcNlpProbe::Objective(const Eigen::VectorXd& w) const { return nlp_->Objective(w.data()); }
Eigen::VectorXd NmpcNlpProbe::Gradient(const Eigen::VectorXd& w) const {
  Eigen::VectorXd g(num_variables());
  nlp_->Gradient(w.data(), g.data());
  return g;
}
Eigen::VectorXd NmpcNlpProbe::Constraints(const Eigen::VectorXd& w) const {
  Eigen::VectorXd g(num_constraints());
  nlp_->Constraints(w.data(), g.data());
  return g;
}
Eigen::MatrixXd NmpcNlpProbe::ConstraintJacobian(const Eigen::VectorXd& w) const {
  std::vector<double> v(nlp_->jac_rows().size());
  nlp_->JacobianValues(w.data(), v.data());
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(num_constraints(), num_variables());
  for (std::size_t e = 0; e < v.size(); ++e) J(nlp_->jac_rows()[e], nlp_->jac_cols()[e]) += v[e];
  return J;
}
Eigen::MatrixXd NmpcNlpProbe::Hessian(const Eigen::VectorXd& w, const Eigen::VectorXd& lambda) const {
  std::vector<double> v(nlp_->hess_rows().size());
  nlp_->HessianValues(w.data(), 1.0, lambda.data(), v.data());
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(num_variables(), num_variables());
  for (std::size_t e = 0; e < v.size(); ++e) {
    const int i = nlp_->hess_rows()[e], j = nlp_->hess_cols()[e];
    H(i, j) += v[e];
    if (i != j) H(j, i) += v[e];
  }
  return H;
}
void NmpcNlpProbe::HessianValues(const Eigen::VectorXd& w, const Eigen::VectorXd& lambda,
                                 double* values) const {
  nlp_->HessianValues(w.data(), 1.0, lambda.data(), values);
}
int NmpcNlpProbe::num_hessian_entries() const { return static_cast<int>(nlp_->hess_rows().size()); }
void NmpcNlpProbe::set_reference_curvature(bool on) { nlp_->set_reference_curvature(on); }
Eigen::VectorXd NmpcNlpProbe::Rollout(double steer_rate, double accel) const {
  Eigen::VectorXd w(num_variables());
  nlp_->Rollout(steer_rate, accel, 0.1, w.data());
  return w;
}

}  // namespace teleopsim::teleop
