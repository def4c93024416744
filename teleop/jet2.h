// Second-order forward automatic differentiation in N directions: a value, its gradient and
// its Hessian (packed lower triangle), propagated through +, -, *, / and the elementary
// functions the single-track model uses (vehicle/single_track.h).
//
// Why not Eigen's nested AutoDiffScalar<Matrix<AutoDiffScalar<...>>>: it carries the full
// N x N second derivatives (81 entries for N = 9 where 45 are distinct) through nested
// expression templates and temporaries. The NMPC's whole Euler-exact Hessian evaluation
// (teleop/nmpc_hessian.cc, DynamicsCurvature, with the tyre terms in 5 directions) is ~1.8x faster
// with this type (BM_HessianEuler in tools/bench/teleop_nmpc_bench.cc: 195 against 355 us;
// docs/nmpc.md). Tests compare both to 1e-12.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace teleopsim::teleop {

template <int N>
struct Jet2 {
  static constexpr int kPacked = N * (N + 1) / 2;  // (i, j), j <= i, at i (i + 1) / 2 + j
  using Grad = Eigen::Matrix<double, N, 1>;
  using Hess = Eigen::Matrix<double, kPacked, 1>;

  double v = 0;
  Grad g = Grad::Zero();
  Hess h = Hess::Zero();

  Jet2() = default;
  Jet2(double value) : v(value) {}  // NOLINT: constants mix with jets as in plain arithmetic
  // An independent variable: d/dx_i = seed.
  static Jet2 Variable(double value, int i, double seed = 1.0) {
    Jet2 j(value);
    j.g[i] = seed;
    return j;
  }
  double Second(int i, int j) const { return i >= j ? h[i * (i + 1) / 2 + j] : h[j * (j + 1) / 2 + i]; }

  // h += s (a b' + b a'), packed.
  static void AddSymOuter(Hess& h, double s, const Grad& a, const Grad& b) {
    int e = 0;
    for (int i = 0; i < N; ++i)
      for (int j = 0; j <= i; ++j) h[e++] += s * (a[i] * b[j] + b[i] * a[j]);
  }
  // f(x) with f' = d1, f'' = d2 at x.
  static Jet2 Chain(const Jet2& x, double f, double d1, double d2) {
    Jet2 r;
    r.v = f;
    r.g = d1 * x.g;
    r.h = d1 * x.h;
    AddSymOuter(r.h, 0.5 * d2, x.g, x.g);
    return r;
  }

  Jet2& operator+=(const Jet2& b) {
    v += b.v;
    g += b.g;
    h += b.h;
    return *this;
  }
  Jet2& operator-=(const Jet2& b) {
    v -= b.v;
    g -= b.g;
    h -= b.h;
    return *this;
  }
  Jet2& operator*=(double s) {
    v *= s;
    g *= s;
    h *= s;
    return *this;
  }
};

template <int N>
Jet2<N> operator-(const Jet2<N>& a) {
  Jet2<N> r;
  r.v = -a.v;
  r.g = -a.g;
  r.h = -a.h;
  return r;
}
template <int N>
Jet2<N> operator+(Jet2<N> a, const Jet2<N>& b) {
  return a += b;
}
template <int N>
Jet2<N> operator-(Jet2<N> a, const Jet2<N>& b) {
  return a -= b;
}
template <int N>
Jet2<N> operator+(Jet2<N> a, double s) {
  a.v += s;
  return a;
}
template <int N>
Jet2<N> operator+(double s, Jet2<N> a) {
  a.v += s;
  return a;
}
template <int N>
Jet2<N> operator-(Jet2<N> a, double s) {
  a.v -= s;
  return a;
}
template <int N>
Jet2<N> operator-(double s, const Jet2<N>& a) {
  Jet2<N> r = -a;
  r.v += s;
  return r;
}
template <int N>
Jet2<N> operator*(Jet2<N> a, double s) {
  return a *= s;
}
template <int N>
Jet2<N> operator*(double s, Jet2<N> a) {
  return a *= s;
}
template <int N>
Jet2<N> operator/(Jet2<N> a, double s) {
  return a *= 1.0 / s;
}

template <int N>
Jet2<N> operator*(const Jet2<N>& a, const Jet2<N>& b) {
  Jet2<N> r;
  r.v = a.v * b.v;
  r.g = a.v * b.g + b.v * a.g;
  r.h = a.v * b.h + b.v * a.h;
  Jet2<N>::AddSymOuter(r.h, 1.0, a.g, b.g);
  return r;
}
template <int N>
Jet2<N> Inverse(const Jet2<N>& b) {
  const double i = 1.0 / b.v;
  return Jet2<N>::Chain(b, i, -i * i, 2.0 * i * i * i);
}
template <int N>
Jet2<N> operator/(const Jet2<N>& a, const Jet2<N>& b) {
  return a * Inverse(b);
}
template <int N>
Jet2<N> operator/(double s, const Jet2<N>& b) {
  return s * Inverse(b);
}

template <int N>
Jet2<N> sin(const Jet2<N>& x) {
  const double s = std::sin(x.v), c = std::cos(x.v);
  return Jet2<N>::Chain(x, s, c, -s);
}
template <int N>
Jet2<N> cos(const Jet2<N>& x) {
  const double s = std::sin(x.v), c = std::cos(x.v);
  return Jet2<N>::Chain(x, c, -s, -c);
}
template <int N>
Jet2<N> tan(const Jet2<N>& x) {
  const double t = std::tan(x.v), d1 = 1.0 + t * t;
  return Jet2<N>::Chain(x, t, d1, 2.0 * t * d1);
}
template <int N>
Jet2<N> atan(const Jet2<N>& x) {
  const double d1 = 1.0 / (1.0 + x.v * x.v);
  return Jet2<N>::Chain(x, std::atan(x.v), d1, -2.0 * x.v * d1 * d1);
}
template <int N>
Jet2<N> sqrt(const Jet2<N>& x) {
  const double s = std::sqrt(x.v);
  return Jet2<N>::Chain(x, s, 0.5 / s, -0.25 / (s * x.v));
}

// Comparisons act on the value (the model's branches, e.g. eq. (Fxf) by the sign of a).
template <int N>
bool operator>=(const Jet2<N>& a, double b) {
  return a.v >= b;
}
template <int N>
bool operator<=(const Jet2<N>& a, double b) {
  return a.v <= b;
}
template <int N>
bool operator>(const Jet2<N>& a, double b) {
  return a.v > b;
}
template <int N>
bool operator<(const Jet2<N>& a, double b) {
  return a.v < b;
}

}  // namespace teleopsim::teleop
