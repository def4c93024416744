#include "teleop/reference_smoothing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "common/errors.h"
#include "common/units.h"

namespace teleopsim::teleop {
namespace {

using Vec2 = Eigen::Vector2d;

constexpr double kDuplicateTol = 1e-6;  // [m] points closer than this are one point (as FromPolyline)

double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// The input centre line: a polyline with its arc length, closest points searched over a
// window of arc length.
class CentreLine {
 public:
  explicit CentreLine(const std::vector<Vec2>& points) {
    for (const Vec2& q : points) {
      TELEOPSIM_CHECK(q.allFinite(), "centre line point is not finite");
      if (pts_.empty() || (q - pts_.back()).norm() > kDuplicateTol) pts_.push_back(q);
    }
    s_.assign(pts_.size(), 0.0);
    for (std::size_t i = 1; i < pts_.size(); ++i) s_[i] = s_[i - 1] + (pts_[i] - pts_[i - 1]).norm();
  }
  std::size_t Size() const { return pts_.size(); }
  double Length() const { return s_.empty() ? 0.0 : s_.back(); }
  Vec2 StartDirection() const { return (pts_[1] - pts_[0]).normalized(); }
  Vec2 EndDirection() const { return (pts_.back() - pts_[pts_.size() - 2]).normalized(); }

  Vec2 At(double s) const {
    if (s <= 0.0) return pts_.front();
    if (s >= Length()) return pts_.back();
    const std::size_t i = Segment(s);
    const double t = (s - s_[i]) / (s_[i + 1] - s_[i]);
    return pts_[i] + t * (pts_[i + 1] - pts_[i]);
  }

  struct Closest {
    Vec2 point = Vec2::Zero();
    double s = 0;
    double distance = std::numeric_limits<double>::infinity();
    std::size_t segment = 0;
    double t = 0;  // position on the segment, 0..1
  };
  // Closest point of the segments that overlap [s_lo, s_hi] in arc length.
  Closest Nearest(const Vec2& q, double s_lo, double s_hi) const {
    Closest best;
    const std::size_t last = Segment(std::min(s_hi, Length()));
    for (std::size_t i = Segment(std::max(s_lo, 0.0)); i <= last; ++i) {
      const Vec2 ab = pts_[i + 1] - pts_[i];
      const double t = std::clamp((q - pts_[i]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      const Vec2 c = pts_[i] + t * ab;
      const double d = (q - c).norm();
      if (d < best.distance) best = Closest{c, s_[i] + t * (s_[i + 1] - s_[i]), d, i, t};
    }
    return best;
  }

  // Unit gradient of the signed distance (+ left of the centre line) at q, whose closest
  // point is c: the segment's left normal, or at a vertex the direction from it to q.
  Vec2 SignedNormal(const Vec2& q, const Closest& c) const {
    const Vec2 left = LeftNormal(c.segment);
    const bool at_start = c.t <= 0.0 && c.segment > 0, at_end = c.t >= 1.0 && c.segment + 2 < pts_.size();
    if (!at_start && !at_end) return left;
    if (c.distance > 1e-9) {
      const Vec2 u = (q - c.point) / c.distance;
      return u.dot(left) >= 0 ? u : Vec2(-u);
    }
    const Vec2 other = LeftNormal(at_start ? c.segment - 1 : c.segment + 1);
    return (left + other).normalized();
  }

 private:
  Vec2 LeftNormal(std::size_t i) const {
    const Vec2 d = (pts_[i + 1] - pts_[i]).normalized();
    return Vec2(-d.y(), d.x());
  }
  // Segment [i, i+1] containing arc length s (the later one at a vertex, the last at the end).
  std::size_t Segment(double s) const {
    const auto it = std::upper_bound(s_.begin(), s_.end(), s);
    const auto i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, (it - s_.begin()) - 1));
    return std::min(i, pts_.size() - 2);
  }

  std::vector<Vec2> pts_;
  std::vector<double> s_;
};

// C2 cubic spline through points, parameterised by cumulative chord length, with clamped
// end tangents: re-spaces a window's knots when they have drifted far from uniform
// (RespaceRange).
class ChordSpline {
 public:
  ChordSpline(const std::vector<Vec2>& knots, const Vec2& start_tangent, const Vec2& end_tangent)
      : y_(knots), t_(knots.size(), 0.0), m_(knots.size(), Vec2::Zero()) {
    const std::size_t n = knots.size();
    TELEOPSIM_CHECK(n >= 2, "spline needs two knots");
    for (std::size_t i = 1; i < n; ++i) t_[i] = t_[i - 1] + (y_[i] - y_[i - 1]).norm();
    // Moments M_i = y''(t_i): tridiagonal system, solved by the Thomas algorithm.
    std::vector<double> a(n, 0.0), b(n, 0.0), c(n, 0.0);
    std::vector<Vec2> r(n, Vec2::Zero());
    auto slope = [&](std::size_t i) { return Vec2((y_[i + 1] - y_[i]) / (t_[i + 1] - t_[i])); };
    const double h0 = t_[1] - t_[0], hn = t_[n - 1] - t_[n - 2];
    b[0] = 2.0 * h0, c[0] = h0, r[0] = 6.0 * (slope(0) - start_tangent);
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const double hl = t_[i] - t_[i - 1], hr = t_[i + 1] - t_[i];
      a[i] = hl, b[i] = 2.0 * (hl + hr), c[i] = hr;
      r[i] = 6.0 * (slope(i) - slope(i - 1));
    }
    a[n - 1] = hn, b[n - 1] = 2.0 * hn, r[n - 1] = 6.0 * (end_tangent - slope(n - 2));
    for (std::size_t i = 1; i < n; ++i) {
      const double w = a[i] / b[i - 1];
      b[i] -= w * c[i - 1];
      r[i] -= w * r[i - 1];
    }
    m_[n - 1] = r[n - 1] / b[n - 1];
    for (std::size_t i = n - 1; i-- > 0;) m_[i] = (r[i] - c[i] * m_[i + 1]) / b[i];
  }

  double Length() const { return t_.back(); }

  Vec2 At(double t) const {
    t = std::clamp(t, 0.0, Length());
    const auto it = std::upper_bound(t_.begin(), t_.end(), t);
    std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, (it - t_.begin()) - 1));
    i = std::min(i, t_.size() - 2);
    const double h = t_[i + 1] - t_[i], u = t - t_[i], v = t_[i + 1] - t;
    return m_[i] * (v * v * v) / (6.0 * h) + m_[i + 1] * (u * u * u) / (6.0 * h) +
           (y_[i] / h - m_[i] * h / 6.0) * v + (y_[i + 1] / h - m_[i + 1] * h / 6.0) * u;
  }

 private:
  std::vector<Vec2> y_;
  std::vector<double> t_;
  std::vector<Vec2> m_;
};

// Largest relative deviation of a knot spacing from their mean, over knots a..b.
double Unevenness(const std::vector<Vec2>& x, int a, int b) {
  double len = 0.0;
  for (int i = a + 1; i <= b; ++i) len += (x[i] - x[i - 1]).norm();
  const double h = len / (b - a);
  double worst = 0.0;
  for (int i = a + 1; i <= b; ++i) worst = std::max(worst, std::abs((x[i] - x[i - 1]).norm() / h - 1.0));
  return worst;
}

// A row of a difference operator on the knot displacements: coefficients from index first.
struct Row {
  int first = 0, len = 0;
  double c[6] = {0, 0, 0, 0, 0, 0};
  double Dot(const std::vector<double>& d) const {
    double v = 0.0;
    for (int a = 0; a < len; ++a) v += c[a] * d[first + a];
    return v;
  }
  // Adds v * c to out (the row as a column).
  void AddTo(std::vector<double>& out, double v) const {
    for (int a = 0; a < len; ++a) out[first + a] += v * c[a];
  }
  // d[dep] = factor * d[base]: moves dep's coefficient onto base.
  void Substitute(int dep, int base, double factor) {
    if (dep < first || dep >= first + len) return;
    const double v = c[dep - first];
    c[dep - first] = 0.0;
    if (base < first) {
      const int shift = first - base;
      for (int a = len - 1; a >= 0; --a) c[a + shift] = c[a];
      for (int a = 0; a < shift; ++a) c[a] = 0.0;
      first = base, len += shift;
    } else if (base >= first + len) {
      for (int a = len; a <= base - first; ++a) c[a] = 0.0;
      len = base - first + 1;
    }
    c[base - first] += factor * v;
  }
};

// Symmetric band matrix (half-bandwidth kBand, lower triangle by rows) with an in-place
// LDL^T factorisation: O(n kBand^2), deterministic.
class Band {
 public:
  static constexpr int kBand = 4;
  explicit Band(int n) : n_(n), a_(static_cast<std::size_t>(n) * (kBand + 1), 0.0) {}
  void AddOuter(const Row& r, double w) {  // += w r r^T
    TELEOPSIM_CHECK(r.len <= kBand + 1, "row wider than the band");
    for (int a = 0; a < r.len; ++a) {
      for (int b = 0; b <= a; ++b) a_[Index(r.first + a, r.first + b)] += w * r.c[a] * r.c[b];
    }
  }
  void AddDiagonal(int i, double w) { a_[Index(i, i)] += w; }
  void CopyFrom(const Band& o) { std::copy(o.a_.begin(), o.a_.end(), a_.begin()); }
  void MultiplyInto(const std::vector<double>& x, std::vector<double>& y) const {
    std::fill(y.begin(), y.end(), 0.0);
    for (int i = 0; i < n_; ++i) {
      y[i] += a_[Index(i, i)] * x[i];
      for (int k = std::max(0, i - kBand); k < i; ++k) {
        const double v = a_[Index(i, k)];
        y[i] += v * x[k];
        y[k] += v * x[i];
      }
    }
  }
  // Factorises in place; rows and columns of `fixed` become the identity.
  void Factor(const std::vector<char>& fixed) {
    for (int i = 0; i < n_; ++i) {
      const int j0 = std::max(0, i - kBand);
      if (fixed[i]) {
        for (int k = j0; k < i; ++k) a_[Index(i, k)] = 0.0;
        a_[Index(i, i)] = 1.0;
        continue;
      }
      for (int k = j0; k < i; ++k) {
        if (fixed[k]) {
          a_[Index(i, k)] = 0.0;
          continue;
        }
        double v = a_[Index(i, k)];
        for (int j = j0; j < k; ++j) v -= a_[Index(i, j)] * a_[Index(k, j)] * a_[Index(j, j)];
        a_[Index(i, k)] = v / a_[Index(k, k)];
      }
      const double diagonal = a_[Index(i, i)];
      double d = diagonal;
      for (int j = j0; j < i; ++j) d -= a_[Index(i, j)] * a_[Index(i, j)] * a_[Index(j, j)];
      TELEOPSIM_CHECK(std::isfinite(d), "knot system is not finite");
      // A pivot lost to rounding (an interior-point matrix near the end of its iterations has
      // entries 1e20 apart): replaced by a huge one, which zeroes that component of the
      // solution instead of blowing it up (Wright, "Modified Cholesky factorizations in
      // interior-point algorithms", 1999).
      if (!(d > kPivotTol * diagonal)) d = kHugePivot;
      a_[Index(i, i)] = d;
    }
  }
  // After Factor: solves in place (the entries of fixed unknowns must be 0 on input).
  void Solve(std::vector<double>& r) const {
    for (int i = 0; i < n_; ++i) {
      for (int k = std::max(0, i - kBand); k < i; ++k) r[i] -= a_[Index(i, k)] * r[k];
    }
    for (int i = 0; i < n_; ++i) r[i] /= a_[Index(i, i)];
    for (int i = n_ - 1; i >= 0; --i) {
      for (int k = i + 1; k <= std::min(n_ - 1, i + kBand); ++k) r[i] -= a_[Index(k, i)] * r[k];
    }
  }

 private:
  static constexpr double kPivotTol = 1e-14, kHugePivot = 1e64;
  std::size_t Index(int i, int k) const {
    return static_cast<std::size_t>(i) * (kBand + 1) + (i - k);
  }  // k <= i
  int n_;
  std::vector<double> a_;
};

// The pass programme, a convex quadratic programme in the knot displacements d (n) and the
// excesses e (one per soft row):
//   minimise 1/2 d^T P d + q^T d + sum_j 1/2 w_j e_j^2
//   subject to |c_j + a_j . d| <= bound_j + e_j   (soft rows: curvature, distance to the centre)
//              sign_k row_k . d + b_k >= 0        (hard rows: trust region)
//              d_i = 0                            (fixed knots)
// solved by a primal-dual interior-point method with Mehrotra's predictor-corrector: every
// iteration one banded factorisation (the excesses eliminated, P + sum_j c_j a_j a_j^T +
// sum_k c_k row_k row_k^T keeps P's band) and two solves, 4-13 iterations (measured) whatever
// the active set; the start need not be feasible (slacks with residuals), and d = 0 is
// feasible for the hard rows, so the programme always is.
struct PassQp {
  struct Hard {
    Row row;
    double sign = 1, b = 0;
    double scale = 1;  // typical size of the value [m], for the starting slack
  };
  Band P;
  std::vector<double> q;
  std::vector<Row> a;
  std::vector<double> c0, bound, weight;  // per soft row
  std::vector<Hard> hard;
  std::vector<char> fixed;

  explicit PassQp(int n) : P(n), q(n, 0.0), fixed(n, 0) {}

  std::vector<double> Solve() const {
    const int n = static_cast<int>(q.size());
    const int ns = static_cast<int>(a.size()), nh = static_cast<int>(hard.size());
    const int m = 2 * ns + nh;
    // Start: d = 0, e the present excess; slacks at least kStartSlack of their scale;
    // multipliers kStartMultiplier. Constraint kinds: u (soft upper), w (soft lower), h (hard).
    std::vector<double> d(n, 0.0), e(ns), ad(ns, 0.0), hd(nh, 0.0);
    std::vector<double> zu(ns), zw(ns), zh(nh), lu(ns, kStartMultiplier), lw(ns, kStartMultiplier),
        lh(nh, kStartMultiplier);
    double scale = 1.0;
    for (int j = 0; j < ns; ++j) {
      e[j] = std::max(0.0, std::abs(c0[j]) - bound[j]);
      const double slack = kStartSlack * std::max(bound[j], kMinScale);
      zu[j] = std::max(bound[j] + e[j] - c0[j], slack);
      zw[j] = std::max(bound[j] + e[j] + c0[j], slack);
      scale = std::max(scale, weight[j] * bound[j]);
    }
    for (int k = 0; k < nh; ++k) zh[k] = std::max(hard[k].b, kStartSlack * hard[k].scale);
    for (double v : q) scale = std::max(scale, std::abs(v));
    double best_merit = std::numeric_limits<double>::infinity();
    std::vector<double> best = d;
    // Work arrays: residuals (r*), complementarity targets (c*), directions (d*) and their
    // affine predictions (*A).
    std::vector<double> rd(n), re(ns), ru(ns), rw(ns), rh(nh), cu(ns), cw(ns), ch(nh);
    std::vector<double> tu(ns), tw(ns), th(nh), rhs_e(ns), pivot(ns), coupling(ns), add(ns);
    std::vector<double> dd(n), de(ns), dzu(ns), dzw(ns), dzh(nh), dlu(ns), dlw(ns), dlh(nh);
    std::vector<double> ddA(n), deA(ns), dzuA(ns), dzwA(ns), dzhA(nh), dluA(ns), dlwA(ns), dlhA(nh);
    Band M(n);
    for (int it = 0; it < kMaxIterations; ++it) {
      // Residuals: stationarity in d and e, primal (constraint value - slack), complementarity.
      P.MultiplyInto(d, rd);
      double mu = 0.0, res_p = 0.0, res_d = 0.0;
      for (int i = 0; i < n; ++i) rd[i] += q[i];
      for (int j = 0; j < ns; ++j) {
        a[j].AddTo(rd, lu[j] - lw[j]);
        re[j] = weight[j] * e[j] - lu[j] - lw[j];
        ru[j] = bound[j] + e[j] - c0[j] - ad[j] - zu[j];
        rw[j] = bound[j] + e[j] + c0[j] + ad[j] - zw[j];
        res_d = std::max(res_d, std::abs(re[j]));
        res_p = std::max({res_p, std::abs(ru[j]), std::abs(rw[j])});
        mu += zu[j] * lu[j] + zw[j] * lw[j];
      }
      for (int k = 0; k < nh; ++k) {
        hard[k].row.AddTo(rd, -hard[k].sign * lh[k]);
        rh[k] = hard[k].sign * hd[k] + hard[k].b - zh[k];
        res_p = std::max(res_p, std::abs(rh[k]));
        mu += zh[k] * lh[k];
      }
      for (int i = 0; i < n; ++i) res_d = std::max(res_d, fixed[i] ? 0.0 : std::abs(rd[i]));
      mu /= std::max(1, m);
      // Converged, relative to the size of the gradients; the best iterate is kept should
      // rounding stall the last digits (it then only moves away).
      const double merit = std::max({res_p, res_d / scale, mu / scale});
      if (!(merit < best_merit * kDivergence)) break;
      if (merit < best_merit) best_merit = merit, best = d;
      if (merit < kTol) break;
      // The reduced matrix: P + sum_j (Du + Dw - (Dw - Du)^2 / S_j) a_j a_j^T
      // + sum_k Dh_k row_k row_k^T, with D = l / z and S_j = w_j + Du + Dw the pivot of the
      // eliminated excess.
      M.CopyFrom(P);
      for (int j = 0; j < ns; ++j) {
        const double du = lu[j] / zu[j], dw = lw[j] / zw[j];
        pivot[j] = weight[j] + du + dw;
        coupling[j] = dw - du;
        // du + dw - (dw - du)^2 / S, written without the cancellation.
        M.AddOuter(a[j], (weight[j] * (du + dw) + 4.0 * du * dw) / pivot[j]);
      }
      for (int k = 0; k < nh; ++k) M.AddOuter(hard[k].row, lh[k] / zh[k]);
      M.Factor(fixed);
      // Newton direction for the complementarity targets c (target - z l per constraint):
      // t = (c - l rp) / z; right-hand side -r + sum grad g t with the excesses eliminated;
      // then dz = grad g . dx + rp and dl = t - (l / z) grad g . dx.
      auto direction = [&](std::vector<double>& ddir, std::vector<double>& edir, std::vector<double>& dzu_,
                           std::vector<double>& dzw_, std::vector<double>& dzh_, std::vector<double>& dlu_,
                           std::vector<double>& dlw_, std::vector<double>& dlh_) {
        for (int i = 0; i < n; ++i) ddir[i] = -rd[i];
        for (int j = 0; j < ns; ++j) {
          tu[j] = (cu[j] - lu[j] * ru[j]) / zu[j];
          tw[j] = (cw[j] - lw[j] * rw[j]) / zw[j];
          rhs_e[j] = -re[j] + tu[j] + tw[j];
          a[j].AddTo(ddir, -tu[j] + tw[j] - coupling[j] * rhs_e[j] / pivot[j]);
        }
        for (int k = 0; k < nh; ++k) {
          th[k] = (ch[k] - lh[k] * rh[k]) / zh[k];
          hard[k].row.AddTo(ddir, hard[k].sign * th[k]);
        }
        for (int i = 0; i < n; ++i) {
          if (fixed[i]) ddir[i] = 0.0;
        }
        M.Solve(ddir);
        for (int j = 0; j < ns; ++j) {
          add[j] = a[j].Dot(ddir);
          edir[j] = (rhs_e[j] - coupling[j] * add[j]) / pivot[j];
          const double gu = edir[j] - add[j], gw = edir[j] + add[j];
          dzu_[j] = gu + ru[j], dlu_[j] = tu[j] - lu[j] / zu[j] * gu;
          dzw_[j] = gw + rw[j], dlw_[j] = tw[j] - lw[j] / zw[j] * gw;
        }
        for (int k = 0; k < nh; ++k) {
          const double g = hard[k].sign * hard[k].row.Dot(ddir);
          dzh_[k] = g + rh[k], dlh_[k] = th[k] - lh[k] / zh[k] * g;
        }
      };
      // Largest step in (0, 1] keeping v + alpha dv >= 0 for the three kinds.
      auto max_step = [](const std::vector<double>& v0, const std::vector<double>& dv0,
                         const std::vector<double>& v1, const std::vector<double>& dv1,
                         const std::vector<double>& v2, const std::vector<double>& dv2) {
        double alpha = 1.0;
        for (std::size_t k = 0; k < v0.size(); ++k) {
          if (dv0[k] < 0) alpha = std::min(alpha, -v0[k] / dv0[k]);
          if (dv1[k] < 0) alpha = std::min(alpha, -v1[k] / dv1[k]);
        }
        for (std::size_t k = 0; k < v2.size(); ++k) {
          if (dv2[k] < 0) alpha = std::min(alpha, -v2[k] / dv2[k]);
        }
        return alpha;
      };
      // Predictor (affine scaling): targets -z l.
      for (int j = 0; j < ns; ++j) cu[j] = -zu[j] * lu[j], cw[j] = -zw[j] * lw[j];
      for (int k = 0; k < nh; ++k) ch[k] = -zh[k] * lh[k];
      direction(ddA, deA, dzuA, dzwA, dzhA, dluA, dlwA, dlhA);
      const double ap = max_step(zu, dzuA, zw, dzwA, zh, dzhA);
      const double al = max_step(lu, dluA, lw, dlwA, lh, dlhA);
      double mu_aff = 0.0;
      for (int j = 0; j < ns; ++j) {
        mu_aff +=
            (zu[j] + ap * dzuA[j]) * (lu[j] + al * dluA[j]) + (zw[j] + ap * dzwA[j]) * (lw[j] + al * dlwA[j]);
      }
      for (int k = 0; k < nh; ++k) mu_aff += (zh[k] + ap * dzhA[k]) * (lh[k] + al * dlhA[k]);
      mu_aff /= std::max(1, m);
      // Corrector: centring sigma mu (sigma = (mu_aff / mu)^3) and the predictor's
      // second-order term.
      const double sigma_mu = std::pow(mu_aff / mu, 3) * mu;
      for (int j = 0; j < ns; ++j) {
        cu[j] += sigma_mu - dzuA[j] * dluA[j];
        cw[j] += sigma_mu - dzwA[j] * dlwA[j];
      }
      for (int k = 0; k < nh; ++k) ch[k] += sigma_mu - dzhA[k] * dlhA[k];
      direction(dd, de, dzu, dzw, dzh, dlu, dlw, dlh);
      const double step_p = std::min(1.0, kToBoundary * max_step(zu, dzu, zw, dzw, zh, dzh));
      const double step_d = std::min(1.0, kToBoundary * max_step(lu, dlu, lw, dlw, lh, dlh));
      for (int i = 0; i < n; ++i) d[i] += step_p * dd[i];
      for (int j = 0; j < ns; ++j) {
        e[j] += step_p * de[j];
        zu[j] += step_p * dzu[j], zw[j] += step_p * dzw[j];
        lu[j] += step_d * dlu[j], lw[j] += step_d * dlw[j];
        ad[j] = a[j].Dot(d);
      }
      for (int k = 0; k < nh; ++k) {
        zh[k] += step_p * dzh[k], lh[k] += step_d * dlh[k];
        hd[k] = hard[k].row.Dot(d);
      }
    }
    return best;
  }

  static constexpr int kMaxIterations = 60;
  // Start slacks at least this fraction of their constraint's scale; steps to this fraction
  // of the way to the boundary; converged when the primal residual [m, 1/m], the dual residual
  // and the complementarity (both relative to the largest gradient) are below kTol; stop if
  // the residual grows kDivergence-fold over the best (rounding).
  static constexpr double kStartSlack = 0.1;
  static constexpr double kMinScale = 1e-3;
  // The multipliers of active tube and curvature rows end at 1e2-1e6: starting them at 100
  // rather than 1 saves a fifth of the iterations (measured on BM_SmoothJunctions).
  static constexpr double kStartMultiplier = 100.0;
  static constexpr double kToBoundary = 0.99;
  static constexpr double kTol = 1e-10;
  static constexpr double kDivergence = 1e3;
};

// The fixed ends of the reference: end points and unit end tangents of the input.
struct Ends {
  Vec2 first, last, t0, t1;
};

// The knots are the control points of a uniform cubic B-spline, the output curve
// (SampleKnots). At the joint of knot i its tangent is c_i = (x_{i+1} - x_{i-1}) / 2 and its
// second derivative the second difference D_i = x_{i-1} - 2 x_i + x_{i+1} (per unit
// parameter), so its curvature there is  kappa_i = (c_i x D_i) / |c_i|^3,  and between
// joints curvature varies nearly linearly (the second derivative is the linear blend of
// the two joints' D): the curvature the passes bound at the knots is the output's, without
// the overshoot of an interpolating spline (whose moments are the knots' curvature through
// a (1 4 1) / 6 filter: 3-6 % above a 1/7 1/m plateau at its edges). Beyond each end a
// ghost knot 6 x_first - 4 x_0 - x_1 puts the curve's start exactly on the input's first
// point (and likewise at the far end); the curve then leaves along 3 x_first - 2 x_0 - x_1
// rotated by pi, that is along x_1 + 2 x_0 - 3 x_first, with second derivative
// 6 (x_first - x_0): knot 0 sets the end curvature, knot 1 the end heading (OnEndTangents).
Vec2 GhostBefore(const std::vector<Vec2>& x, const Ends& e) { return 6.0 * e.first - 4.0 * x[0] - x[1]; }
Vec2 GhostAfter(const std::vector<Vec2>& x, const Ends& e) {
  const std::size_t n = x.size();
  return 6.0 * e.last - 4.0 * x[n - 1] - x[n - 2];
}

struct KnotFrame {
  double h = 0;                   // mean knot spacing [m]
  std::vector<Vec2> normal;       // unit left normal of the curve at each joint
  std::vector<double> curvature;  // [1/m] of the curve at each joint
  std::vector<double> speed;      // |c_i| [m], the local knot spacing
};

// The frame of knots i0..i1 (all by default), at local indices 0..i1-i0; h is their mean
// spacing.
KnotFrame FrameOf(const std::vector<Vec2>& x, const Ends& e, int i0 = 0, int i1 = -1) {
  const int n = static_cast<int>(x.size());
  if (i1 < 0) i1 = n - 1;
  KnotFrame f;
  double len = 0.0;
  for (int i = i0 + 1; i <= i1; ++i) len += (x[i] - x[i - 1]).norm();
  f.h = len / std::max(1, i1 - i0);
  const int m = i1 - i0 + 1;
  f.normal.resize(m);
  f.curvature.resize(m);
  f.speed.resize(m);
  for (int k = 0; k < m; ++k) {
    const int i = i0 + k;
    const Vec2 prev = i > 0 ? x[i - 1] : GhostBefore(x, e);
    const Vec2 next = i + 1 < n ? x[i + 1] : GhostAfter(x, e);
    const Vec2 c = 0.5 * (next - prev), dd = prev - 2.0 * x[i] + next;
    const double speed = c.norm();
    f.normal[k] = Vec2(-c.y(), c.x()) / speed;
    f.curvature[k] = Cross(c, dd) / (speed * speed * speed);
    f.speed[k] = speed;
  }
  return f;
}

// Puts knot 1 where the curve leaves along the start tangent (x_1 + 2 x_0 - 3 x_first
// parallel to t0), one mean spacing ahead of knot 0 along it; likewise knot n-2 at the end.
void OnEndTangents(std::vector<Vec2>& x, const Ends& e) {
  const std::size_t n = x.size();
  double len = 0.0;
  for (std::size_t i = 1; i < n; ++i) len += (x[i] - x[i - 1]).norm();
  const double h = len / static_cast<double>(n - 1);
  x[1] = 3.0 * e.first - 2.0 * x[0] + (h - 3.0 * e.t0.dot(e.first - x[0])) * e.t0;
  x[n - 2] = 3.0 * e.last - 2.0 * x[n - 1] - (h - 3.0 * e.t1.dot(x[n - 1] - e.last)) * e.t1;
}

// Re-spaces knots a+1..b-1 uniformly (in chord length, to O(h^2 kappa^2)) along the C2 spline
// through knots a..b, which stay.
void RespaceRange(std::vector<Vec2>& x, int a, int b) {
  const std::vector<Vec2> part(x.begin() + a, x.begin() + b + 1);
  const ChordSpline spline(part, (part[1] - part[0]).normalized(),
                           (part[part.size() - 1] - part[part.size() - 2]).normalized());
  const double h = spline.Length() / (b - a);
  for (int k = a + 1; k < b; ++k) x[k] = spline.At(h * (k - a));
}

// The knot optimisation (header comment), solved window by window as a sequence of quadratic
// programmes (PassQp) in the knots' displacements d_i along the curve's normals at their
// joints, one per pass: distance of the curve's joints and span midpoints to the centre line
// linearised at their closest points, curvature by its first variation
// kappa + d'' + kappa^2 d (d'' the second difference over the local spacing squared), the
// trust region as bounds on d_i; each step accepted when it lowers the window's merit (the
// same objective on the true geometry). Knot 1 moves by -2 d_0 (and knot n-2 by -2 d_{n-1}),
// which keeps the end headings (FrameOf) while knot 0 sets the end curvature (-6 d_0 / h^2).
class KnotSolver {
 public:
  KnotSolver(const CentreLine& line, const TubeSmoothing& p, const Ends& ends)
      : line_(line), p_(p), e_(ends) {}

  // The centre line resampled into n knots and smoothed by the data and smoothing terms
  // alone (no bound, one linear solve per coordinate): a start without kinks, so that
  // curvature and normals are meaningful from the first pass.
  std::vector<Vec2> Start(std::size_t n) {
    const double len = line_.Length();
    const int ni = static_cast<int>(n);
    std::vector<Vec2> a(n);
    for (int k = 0; k < ni; ++k) a[k] = line_.At(len * k / (ni - 1));
    const double w3 = std::pow(p_.kink_smoothing_m / (len / (ni - 1)), 6);
    static constexpr double kD3[4] = {-1.0, 3.0, -3.0, 1.0};
    std::vector<char> fixed(n, 0);
    fixed.front() = fixed.back() = 1;
    std::vector<Vec2> out(a);
    Band m(ni);
    std::vector<Row> d3(ni - 3);
    for (int k = 0; k + 3 < ni; ++k) {
      d3[k].first = k, d3[k].len = 4;
      std::copy(kD3, kD3 + 4, d3[k].c);
      m.AddOuter(d3[k], w3);
    }
    for (int i = 0; i < ni; ++i) m.AddDiagonal(i, 1.0);
    m.Factor(fixed);
    for (int c = 0; c < 2; ++c) {
      // In u = x - a (the fixed ends have u = 0): minimise |u|^2 + w3 |D3 (u + a)|^2.
      std::vector<double> u(n, 0.0), ac(n);
      for (int i = 0; i < ni; ++i) ac[i] = a[i][c];
      for (const Row& r : d3) r.AddTo(u, -w3 * r.Dot(ac));
      u.front() = u.back() = 0.0;
      m.Solve(u);
      for (int i = 0; i < ni; ++i) out[i][c] += u[i];
    }
    OnEndTangents(out, e_);
    radius_.assign(n, std::max(0.0, p_.tube_m - kTubeMargin));
    sigma_.resize(n);
    sigma_mid_.resize(n);
    for (int k = 0; k < ni; ++k) sigma_[k] = len * k / (ni - 1), sigma_mid_[k] = len * (k + 0.5) / (ni - 1);
    return out;
  }

  std::vector<double>& Radius() { return radius_; }

  // A point of the curve as a weighted sum of knots: the joint of knot g ((1 4 1) / 6 on
  // g-1..g+1) or the midpoint of span g ((1 23 23 1) / 48 on g-1..g+2); ghost knots resolved
  // onto the knots they are made of (GhostBefore: -4 on knot 0, -1 on knot 1).
  struct CurvePoint {
    Vec2 position;
    Row weights;  // on global knot indices
  };
  CurvePoint PointOf(const std::vector<Vec2>& x, int g, bool midpoint) const {
    const int n = static_cast<int>(x.size());
    static constexpr double kJoint[3] = {1.0 / 6, 4.0 / 6, 1.0 / 6};
    static constexpr double kMid[4] = {1.0 / 48, 23.0 / 48, 23.0 / 48, 1.0 / 48};
    const double* w = midpoint ? kMid : kJoint;
    const int len = midpoint ? 4 : 3;
    CurvePoint p{Vec2::Zero(), Row{}};
    p.weights.first = std::max(0, g - 1);
    p.weights.len = std::min(n - 1, g - 1 + len - 1) - p.weights.first + 1;
    for (int a = 0; a < len; ++a) {
      const int i = g - 1 + a;
      if (i < 0) {
        p.position += w[a] * GhostBefore(x, e_);
        p.weights.c[0 - p.weights.first] += -4.0 * w[a], p.weights.c[1 - p.weights.first] += -w[a];
      } else if (i >= n) {
        p.position += w[a] * GhostAfter(x, e_);
        p.weights.c[n - 1 - p.weights.first] += -4.0 * w[a], p.weights.c[n - 2 - p.weights.first] += -w[a];
      } else {
        p.position += w[a] * x[i];
        p.weights.c[i - p.weights.first] += w[a];
      }
    }
    return p;
  }

  // One pass on knots i0..i1 (the others held); returns the largest displacement [m]. A window
  // that does not reach an end of the reference holds its two first and two last knots, so
  // that the curvature at its edges joins the held knots' without a kink.
  double Pass(std::vector<Vec2>& x, int i0, int i1) {
    const int total = static_cast<int>(x.size());
    const int n = i1 - i0 + 1;
    const bool at_start = i0 == 0, at_end = i1 == total - 1;
    const KnotFrame f = FrameOf(x, e_, i0, i1);
    const double kappa_max = p_.max_curvature * kCurvatureMargin;
    const double w_kappa = kCurvatureWeight / (kappa_max * kappa_max);
    const double w_rate = std::pow(p_.kink_smoothing_m, 6) / (f.h * f.h);
    const double window = kWindowM + 2.0 * p_.tube_m;
    const int reach = static_cast<int>(std::ceil(kTrustReachM / f.h));

    // Fixed knots: the window's held edges, or at an end of the reference knot 1, which
    // follows knot 0 (d_1 = -2 d_0, FrameOf).
    PassQp qp(n);
    std::vector<std::pair<int, int>> follows;
    if (at_start) follows.emplace_back(1, 0);
    if (at_end) follows.emplace_back(n - 2, n - 1);
    for (const auto& fl : follows) qp.fixed[fl.first] = 1;
    if (!at_start) qp.fixed[0] = qp.fixed[1] = 1;
    if (!at_end) qp.fixed[n - 1] = qp.fixed[n - 2] = 1;
    // A global row as a local one: window indices, held knots dropped, followers substituted.
    auto local = [&](const Row& global) {
      Row r;
      r.first = std::max(0, global.first - i0);
      const int last = std::min(n - 1, global.first + global.len - 1 - i0);
      r.len = std::max(0, last - r.first + 1);
      for (int a = 0; a < r.len; ++a) r.c[a] = global.c[r.first + i0 - global.first + a];
      for (const auto& [dep, base] : follows) r.Substitute(dep, base, -2.0);
      return r;
    };

    // Trust region per knot: kTrust times the smallest radius of curvature near it.
    std::vector<double> trust(n);
    for (int i = 0; i < n; ++i) {
      double kappa_near = 1e-9;
      for (int k = std::max(0, i - reach); k <= std::min(n - 1, i + reach); ++k) {
        kappa_near = std::max(kappa_near, std::abs(f.curvature[k]));
      }
      trust[i] = std::min(kMaxStepM, kTrust / kappa_near);
      if (qp.fixed[i]) continue;
      Row r;
      r.first = i, r.len = 1, r.c[0] = 1.0;
      qp.hard.push_back({r, 1.0, trust[i], trust[i]});
      qp.hard.push_back({r, -1.0, trust[i], trust[i]});
    }
    // Curve points (every joint and span midpoint in the window): signed distance to the
    // centre line, linearised along the curve normal there; the joints' distances are the
    // data term, every point's is bounded by the tube (a soft row, kTubeWeight on the squared
    // excess, so that the programme stays feasible where the trust region or the curvature
    // rows cannot reach the tube in one pass).
    for (int g = i0; g <= i1; ++g) {
      for (const bool mid : {false, true}) {
        if ((!mid && (g == 0 || g == total - 1)) || (mid && g == i1))
          continue;  // end joints are the end points
        const CurvePoint cp = PointOf(x, g, mid);
        double& sigma = mid ? sigma_mid_[g] : sigma_[g];
        const CentreLine::Closest c = line_.Nearest(cp.position, sigma - window, sigma + window);
        sigma = c.s;
        const int l = g - i0;
        const Vec2 nu = mid ? Vec2((f.normal[l] + f.normal[l + 1]).normalized()) : f.normal[l];
        const Vec2 mu = line_.SignedNormal(cp.position, c);
        const double off = mu.dot(cp.position - c.point);
        const double grad = std::max(mu.dot(nu), kMinGrad);
        Row r = local(cp.weights);
        for (int a = 0; a < r.len; ++a) r.c[a] *= grad;
        if (!mid) {  // data: (off + r . d)^2, halved: P += 2 r r^T, q += 2 off r
          qp.P.AddOuter(r, 2.0);
          r.AddTo(qp.q, 2.0 * off);
        }
        qp.a.push_back(r);
        qp.c0.push_back(off);
        qp.bound.push_back(mid ? std::min(radius_[g], radius_[g + 1]) : radius_[g]);
        qp.weight.push_back(kTubeWeight);
      }
    }

    // Curvature kappa_j(d) = kappa_j + krow[j] . d at every joint, curvature rate
    // rrow[j] = krow[j + 1] - krow[j] (entries on held knots dropped).
    std::vector<Row> krow(n), rrow(n - 1);
    for (int j = 0; j < n; ++j) {
      Row g;
      const double qj = 1.0 / (f.speed[j] * f.speed[j]);
      if ((at_start && j == 0) || (at_end && j == n - 1)) {
        g.first = i0 + j, g.len = 1, g.c[0] = -6.0 * qj;  // FrameOf's ghost knots
      } else {
        g.first = i0 + j - 1, g.len = 3;
        g.c[0] = qj, g.c[1] = -2.0 * qj + f.curvature[j] * f.curvature[j], g.c[2] = qj;
      }
      krow[j] = local(g);
    }
    for (int j = 0; j + 1 < n; ++j) {
      Row& r = rrow[j];
      r.first = std::min(krow[j].first, krow[j + 1].first);
      r.len = std::max(krow[j].first + krow[j].len, krow[j + 1].first + krow[j + 1].len) - r.first;
      for (int k = 0; k < krow[j + 1].len; ++k) r.c[krow[j + 1].first + k - r.first] += krow[j + 1].c[k];
      for (int k = 0; k < krow[j].len; ++k) r.c[krow[j].first + k - r.first] -= krow[j].c[k];
      // Rate: w_rate (kappa_{j+1} - kappa_j + r . d)^2, halved.
      qp.P.AddOuter(r, 2.0 * w_rate);
      r.AddTo(qp.q, 2.0 * w_rate * (f.curvature[j + 1] - f.curvature[j]));
    }
    for (int j = 0; j < n; ++j) {
      qp.a.push_back(krow[j]);
      qp.c0.push_back(f.curvature[j]);
      qp.bound.push_back(kappa_max);
      qp.weight.push_back(2.0 * w_kappa);
    }
    std::vector<double> d = qp.Solve();
    for (const auto& [dep, base] : follows) d[dep] = -2.0 * d[base];
    // A follower moves along its base knot's normal: then x_1 + 2 x_0 - 3 x_first, the start
    // tangent, does not change at all (and likewise at the far end).
    std::vector<Vec2> normal = f.normal;
    for (const auto& [dep, base] : follows) normal[dep] = f.normal[base];
    // Globalisation: the step, halved until the window's merit (the programme's objective on
    // the true geometry) decreases; none found: the window is at a (local) minimum.
    const double merit = Merit(x, i0, i1);
    const std::vector<Vec2> before(x.begin() + i0, x.begin() + i1 + 1);
    for (double alpha = 1.0; alpha >= kMinAlpha; alpha *= 0.5) {
      double largest = 0.0;
      for (int i = 0; i < n; ++i) {
        x[i0 + i] = before[i] + alpha * d[i] * normal[i];
        largest = std::max(largest, alpha * std::abs(d[i]));
      }
      if (Merit(x, i0, i1) < merit) return largest;
    }
    std::copy(before.begin(), before.end(), x.begin() + i0);
    return 0.0;
  }

  // The pass objective on the true geometry of window i0..i1: squared distance of the
  // joints, w_rate (curvature change)^2, w_kappa (curvature excess)^2 and kTubeWeight / 2
  // (tube excess of joints and span midpoints)^2.
  double Merit(const std::vector<Vec2>& x, int i0, int i1) const {
    const int total = static_cast<int>(x.size());
    const int n = i1 - i0 + 1;
    const KnotFrame f = FrameOf(x, e_, i0, i1);
    const double kappa_max = p_.max_curvature * kCurvatureMargin;
    const double w_kappa = kCurvatureWeight / (kappa_max * kappa_max);
    const double w_rate = std::pow(p_.kink_smoothing_m, 6) / (f.h * f.h);
    const double window = kWindowM + 2.0 * p_.tube_m;
    double v = 0.0;
    for (int j = 0; j < n; ++j) {
      if (j + 1 < n)
        v += w_rate * (f.curvature[j + 1] - f.curvature[j]) * (f.curvature[j + 1] - f.curvature[j]);
      const double excess = std::abs(f.curvature[j]) - kappa_max;
      if (excess > 0) v += w_kappa * excess * excess;
    }
    for (int g = i0; g <= i1; ++g) {
      for (const bool mid : {false, true}) {
        if ((!mid && (g == 0 || g == total - 1)) || (mid && g == i1)) continue;
        const double sigma = mid ? sigma_mid_[g] : sigma_[g];
        const double dist =
            line_.Nearest(PointOf(x, g, mid).position, sigma - window, sigma + window).distance;
        if (!mid) v += dist * dist;
        const double excess = dist - (mid ? std::min(radius_[g], radius_[g + 1]) : radius_[g]);
        if (excess > 0) v += 0.5 * kTubeWeight * excess * excess;
      }
    }
    return v;
  }

  // Windows of knots to optimise: every knot whose joint's curvature or distance to the
  // centre line is above kHot of its bound, with kWindowReachM of knots on both sides,
  // overlapping windows merged. Elsewhere the start (smoothing alone) already is the
  // solution: the bounds are inactive there and the two objectives agree to the
  // linearisation.
  std::vector<std::pair<int, int>> HotWindows(const std::vector<Vec2>& x) {
    const int n = static_cast<int>(x.size());
    const KnotFrame f = FrameOf(x, e_);
    const double kappa_max = p_.max_curvature * kCurvatureMargin;
    const double window = kWindowM + 2.0 * p_.tube_m;
    const int reach = static_cast<int>(std::ceil(kWindowReachM / f.h));
    std::vector<std::pair<int, int>> out;
    for (int i = 0; i < n; ++i) {
      // The ends always: the start sets no end curvature (its knot 1 on the end tangent
      // makes it zero), the passes do (knot 0).
      bool hot = i == 0 || i == n - 1 || std::abs(f.curvature[i]) > kHot * kappa_max;
      if (!hot) {
        const CentreLine::Closest c =
            line_.Nearest(PointOf(x, i, false).position, sigma_[i] - window, sigma_[i] + window);
        hot = c.distance > kHot * radius_[i];
      }
      if (!hot) continue;
      const int a = std::max(0, i - reach), b = std::min(n - 1, i + reach);
      if (!out.empty() && a <= out.back().second + 1) {
        out.back().second = b;
      } else {
        out.emplace_back(a, b);
      }
    }
    // A window needs free knots between its held edges.
    for (auto& [a, b] : out) {
      if (b - a < 8) a = std::max(0, b - 8), b = std::min(n - 1, a + 8);
    }
    return out;
  }

  // Passes stop when no knot moved by more than this [m]: the steps shrink fast near the end
  // (by 5-20x a pass), so the last one left undone is well under it (stopping at 0.1 mm
  // instead changes the curvature by less than 1e-4 1/m on the tests' turns).
  static constexpr double kStepTolM = 1e-3;

 private:
  // Internal constants, each with its reason:
  // The tube the curve's joints and span midpoints see is this much narrower, for the curve
  // between them (off the chord by (h / 2)^2 kappa / 8 = 2 mm at h = 0.5 m, kappa = 0.25).
  static constexpr double kTubeMargin = 5e-3;  // [m]
  // The curvature bound the knots see, a little lower, so that the curve's curvature
  // between joints and the passes' tolerance stay under the caller's bound.
  static constexpr double kCurvatureMargin = 0.98;
  // Weight of the curvature excess: an excess of 1 % of the bound costs as much as 1 m of
  // distance from the centre line, so the bound wins wherever the tube leaves room.
  static constexpr double kCurvatureWeight = 1e4;
  // Weight of a tube excess [1/m^2]: 1 mm outside costs as much as 10 m from the centre line
  // (the tube must win against everything; the samples are checked after, SmoothInTube).
  static constexpr double kTubeWeight = 1e8;
  // Trust region: a knot moves at most kTrust times the smallest radius of curvature within
  // kTrustReachM of it per pass (where the first variation holds and normals do not cross),
  // and never more than kMaxStepM.
  static constexpr double kTrust = 0.25;
  static constexpr double kTrustReachM = 5.0;  // [m]
  static constexpr double kMaxStepM = 0.5;     // [m]
  // Step halvings of the globalisation stop here.
  static constexpr double kMinAlpha = 1.0 / 64;
  // A knot normal at an angle to the centre line's normal changes the distance by the cosine;
  // below this it is taken as this (a knot moving nearly along the centre line; never / 0).
  static constexpr double kMinGrad = 0.2;
  // A knot is hot above this fraction of its curvature or tube bound; a window reaches this
  // far on both sides of its hot knots [m] (about five kink-smoothing lengths, so that the
  // held edges do not constrain the solution: 12 m and 20 m give the same curvature to
  // 1e-4 1/m on the tests' junction turns, 12 m with 30 % less work).
  static constexpr double kHot = 0.7;
  static constexpr double kWindowReachM = 12.0;
  // Arc-length window of the closest-point search around where a knot matched last [m].
  static constexpr double kWindowM = 5.0;

  const CentreLine& line_;
  const TubeSmoothing& p_;
  Ends e_;
  std::vector<double> radius_, sigma_, sigma_mid_;
};

struct Sampled {
  std::vector<PathSample> samples;
  std::vector<std::size_t> span;  // B-spline span (between joints span and span + 1) of each sample
};

// The output: the uniform cubic B-spline with the knots as control points (FrameOf), from the
// joint of knot 0 (the input's first point) to that of knot n-1 (its last), each span
// sampled at ceil(span chord / spacing) equal parameter steps.
Sampled SampleKnots(const std::vector<Vec2>& x, const Ends& e, double spacing) {
  const std::size_t n = x.size();
  const Vec2 before = GhostBefore(x, e), after = GhostAfter(x, e);
  auto knot = [&](std::ptrdiff_t i) {
    if (i < 0) return before;
    if (i >= static_cast<std::ptrdiff_t>(n)) return after;
    return x[static_cast<std::size_t>(i)];
  };
  Sampled out;
  double heading_prev = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const auto ii = static_cast<std::ptrdiff_t>(i);
    const Vec2 b0 = knot(ii - 1), b1 = knot(ii), b2 = knot(ii + 1), b3 = knot(ii + 2);
    const Vec2 j0 = (b0 + 4.0 * b1 + b2) / 6.0, j1 = (b1 + 4.0 * b2 + b3) / 6.0;
    const int steps = static_cast<int>(std::max(1.0, std::ceil((j1 - j0).norm() / spacing)));
    for (int k = i == 0 ? 0 : 1; k <= steps; ++k) {
      const double u = static_cast<double>(k) / steps, v = 1.0 - u;
      const double u2 = u * u, u3 = u2 * u;
      Vec2 pos =
          (v * v * v * b0 + (3 * u3 - 6 * u2 + 4) * b1 + (-3 * u3 + 3 * u2 + 3 * u + 1) * b2 + u3 * b3) / 6.0;
      if (i == 0 && k == 0) pos = e.first;
      if (i + 2 == n && k == steps) pos = e.last;
      const Vec2 d1 = 0.5 * (-v * v * b0 + (3 * u2 - 4 * u) * b1 + (-3 * u2 + 2 * u + 1) * b2 + u2 * b3);
      const Vec2 d2 = v * b0 + (3 * u - 2) * b1 + (1 - 3 * u) * b2 + u * b3;
      double heading = std::atan2(d1.y(), d1.x());
      if (!out.samples.empty()) heading = heading_prev + WrapAngle(heading - heading_prev);
      heading_prev = heading;
      const double speed = d1.norm();
      PathSample q;
      q.x = pos.x(), q.y = pos.y(), q.heading = heading;
      q.curvature = Cross(d1, d2) / (speed * speed * speed);
      q.s = out.samples.empty()
                ? 0.0
                : out.samples.back().s + std::hypot(q.x - out.samples.back().x, q.y - out.samples.back().y);
      out.samples.push_back(q);
      out.span.push_back(i);
    }
  }
  return out;
}

// Closest centre-line point of each sample, matched sample after sample: the first searched
// over the whole line, each next within kWindow of where the previous one matched plus the
// step along the reference.
std::vector<CentreLine::Closest> MatchSamples(const std::vector<PathSample>& samples,
                                              const CentreLine& line) {
  constexpr double kWindow = 20.0;  // [m]
  std::vector<CentreLine::Closest> out(samples.size());
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const Vec2 q(samples[k].x, samples[k].y);
    if (k == 0) {
      out[k] = line.Nearest(q, 0.0, line.Length());
    } else {
      const double ahead = out[k - 1].s + (samples[k].s - samples[k - 1].s);
      out[k] = line.Nearest(q, ahead - kWindow, ahead + kWindow);
    }
  }
  return out;
}

}  // namespace

ReferencePath SmoothInTube(const std::vector<Eigen::Vector2d>& centre, const TubeSmoothing& p) {
  TELEOPSIM_CHECK(p.tube_m >= 0, "TubeSmoothing.tube_m must be >= 0");
  TELEOPSIM_CHECK(p.max_curvature > 0, "TubeSmoothing.max_curvature must be positive");
  TELEOPSIM_CHECK(p.spacing_m > 0 && p.knot_spacing_m > 0, "TubeSmoothing spacings must be positive");
  TELEOPSIM_CHECK(p.kink_smoothing_m >= 0, "TubeSmoothing.kink_smoothing_m must be >= 0");
  TELEOPSIM_CHECK(p.max_iterations >= 1, "TubeSmoothing.max_iterations must be >= 1");
  const CentreLine line(centre);
  if (line.Size() < 2) return {};
  // Nothing to smooth on a line shorter than a few knots: the polyline as it is.
  constexpr double kMinLengthM = 1.0;
  if (line.Length() < kMinLengthM) return ReferencePath::FromPolyline(centre, p.spacing_m);
  const Ends ends{line.At(0.0), line.At(line.Length()), line.StartDirection(), line.EndDirection()};
  // At least 8 knot intervals, so that a short input still has free knots.
  const auto n = static_cast<std::size_t>(std::max(8.0, std::ceil(line.Length() / p.knot_spacing_m))) + 1;
  KnotSolver solver(line, p, ends);
  std::vector<Vec2> x = solver.Start(n);
  // Passes on the hot windows until no knot moves by more than kStepTolM; the windows
  // found again on the result (a window's solution may heat its surroundings) until none is
  // new, at most kRounds times. A window inside one already solved is converged.
  constexpr int kRounds = 3;
  constexpr double kRespaceAbove = 0.1;
  std::vector<std::pair<int, int>> done;
  auto run = [&]() {
    for (int round = 0; round < kRounds; ++round) {
      bool fresh = false;
      for (const auto& [i0, i1] : solver.HotWindows(x)) {
        bool solved = false;
        for (const auto& [a, b] : done) solved = solved || (a <= i0 && i1 <= b);
        if (solved) continue;
        fresh = true;
        for (int pass = 0; pass < p.max_iterations; ++pass) {
          // Re-space (the window inside its held edge knots) only when the knots have drifted
          // far from uniform: re-spacing slides every knot along the curve, and near an inner
          // corner of the tube a knot's distance changes quickly along the curve, so
          // re-spacing every pass would make the passes chase it.
          if (pass > 0 && Unevenness(x, i0 + 1, i1 - 1) > kRespaceAbove) RespaceRange(x, i0 + 1, i1 - 1);
          if (solver.Pass(x, i0, i1) < KnotSolver::kStepTolM) break;
        }
        done.emplace_back(i0, i1);
      }
      if (!fresh) break;
    }
  };
  run();
  // A sample may still leave the tube between the constrained points (joints and span
  // midpoints) of a span much longer than spacing_m, or by the solver's tolerance: tighten
  // the tube at the knots of those spans by the excess and solve their windows again, at
  // most kRetries times; then move what is left onto the tube (positions only).
  constexpr int kRetries = 4;
  constexpr double kRetryMarginM = 1e-3;  // [m] tightened by the excess and this much more
  for (int retry = 0;; ++retry) {
    Sampled out = SampleKnots(x, ends, p.spacing_m);
    const std::vector<CentreLine::Closest> match = MatchSamples(out.samples, line);
    bool outside = false;
    for (std::size_t k = 0; k < match.size(); ++k) {
      const double excess = match[k].distance - p.tube_m;
      if (excess <= 0) continue;
      outside = true;
      const int i = static_cast<int>(out.span[k]);
      for (int j = std::max(0, i - 1); j <= std::min(i + 2, static_cast<int>(n) - 1); ++j) {
        solver.Radius()[j] = std::max(0.0, solver.Radius()[j] - excess - kRetryMarginM);
      }
      std::erase_if(done,
                    [&](const std::pair<int, int>& w) { return w.first <= i + 2 && i - 1 <= w.second; });
    }
    if (!outside) return ReferencePath::FromSamples(std::move(out.samples));
    if (retry == kRetries) {
      for (std::size_t k = 0; k < match.size(); ++k) {
        PathSample& q = out.samples[k];
        const CentreLine::Closest& c = match[k];
        if (c.distance <= p.tube_m) continue;
        const Vec2 moved = c.point + (Vec2(q.x, q.y) - c.point) * (p.tube_m / c.distance);
        q.x = moved.x(), q.y = moved.y();
      }
      for (std::size_t k = 1; k < out.samples.size(); ++k) {
        out.samples[k].s = out.samples[k - 1].s + std::hypot(out.samples[k].x - out.samples[k - 1].x,
                                                             out.samples[k].y - out.samples[k - 1].y);
      }
      return ReferencePath::FromSamples(std::move(out.samples));
    }
    run();
  }
}

ReferenceQuality MeasureReference(const ReferencePath& ref, const std::vector<Eigen::Vector2d>& centre) {
  ReferenceQuality q;
  const CentreLine line(centre);
  const std::vector<PathSample>& s = ref.Samples();
  if (s.empty() || line.Size() < 2) return q;
  q.length_m = ref.Length();
  const std::vector<CentreLine::Closest> match = MatchSamples(s, line);
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (std::abs(s[k].curvature) > q.max_curvature) {
      q.max_curvature = std::abs(s[k].curvature), q.s_at_max_curvature = s[k].s;
    }
    if (match[k].distance > q.max_offset_m) q.max_offset_m = match[k].distance, q.s_at_max_offset = s[k].s;
    if (k == 0) continue;
    const double dk = std::abs(s[k].curvature - s[k - 1].curvature);
    q.max_curvature_jump = std::max(q.max_curvature_jump, dk);
    q.max_curvature_rate = std::max(q.max_curvature_rate, dk / (s[k].s - s[k - 1].s));
    q.max_heading_jump_rad =
        std::max(q.max_heading_jump_rad, std::abs(WrapAngle(s[k].heading - s[k - 1].heading)));
  }
  return q;
}

}  // namespace teleopsim::teleop
