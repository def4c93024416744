#include "src/sim/environment_field.h"

#include <algorithm>
#include <cmath>

namespace teleopsim::sim {
namespace {

constexpr double kCell = 0.25;  // [m] raster cell: a tenth of a tyre contact-patch blend

double Ramp(double d, double blend) {  // d: signed distance inside the edge [m]
  if (blend <= 0) return d >= 0 ? 1.0 : 0.0;
  return std::clamp(d / blend + 0.5, 0.0, 1.0);
}

// Signed distance to a polygon's boundary: positive inside (even-odd rule).
double SignedDistance(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  double dmin = std::numeric_limits<double>::infinity();
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Eigen::Vector2d& a = poly[j];
    const Eigen::Vector2d& b = poly[i];
    const Eigen::Vector2d ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
    dmin = std::min(dmin, (a + t * ab - p).norm());
    if (((a.y() > p.y()) != (b.y() > p.y())) &&
        (p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()))
      inside = !inside;
  }
  return inside ? dmin : -dmin;
}

struct Extent {
  Eigen::AlignedBox2d box;
  std::vector<Eigen::Vector2d> outline;
  std::function<double(const Eigen::Vector2d&)> weight;
};

template <class Zone>
Extent MakeExtent(const Zone& z, const teleop::ReferencePath& line) {
  Extent e;
  const double margin = z.blend_m;
  if (!z.polygon.empty()) {
    for (const auto& p : z.polygon) e.box.extend(p);
    e.outline = z.polygon;
    const auto poly = z.polygon;
    const double blend = z.blend_m;
    e.weight = [poly, blend](const Eigen::Vector2d& p) { return Ramp(SignedDistance(poly, p), blend); };
  } else {
    const double lo = std::max(0.0, z.start_m - margin), hi = std::min(line.Length(), z.end_m + margin);
    std::vector<Eigen::Vector2d> left, right;
    for (double s = lo; s <= hi + 1e-9; s += 0.5) {
      const auto q = line.At(s);
      const Eigen::Vector2d n(-std::sin(q.heading), std::cos(q.heading));
      const Eigen::Vector2d c(q.x, q.y);
      e.box.extend(c + (z.half_width_m + margin) * n);
      e.box.extend(c - (z.half_width_m + margin) * n);
      if (s >= z.start_m && s <= z.end_m)
        left.push_back(c + z.half_width_m * n), right.push_back(c - z.half_width_m * n);
    }
    e.outline = left;
    e.outline.insert(e.outline.end(), right.rbegin(), right.rend());
    const double mid = 0.5 * (z.start_m + z.end_m);
    const double window = 0.5 * (z.end_m - z.start_m) + margin + z.half_width_m + 5.0;
    const double start = z.start_m, end = z.end_m, hw = z.half_width_m, blend = z.blend_m;
    e.weight = [&line, mid, window, start, end, hw, blend](const Eigen::Vector2d& p) {
      const auto pr = line.Project(p, mid, window);
      return Ramp(std::min(pr.s - start, end - pr.s), blend) * Ramp(hw - std::abs(pr.lateral), blend);
    };
  }
  e.box.min() -= Eigen::Vector2d::Constant(margin + kCell);
  e.box.max() += Eigen::Vector2d::Constant(margin + kCell);
  return e;
}

}  // namespace

template <class F>
WeightRaster WeightRaster::Build(const Eigen::AlignedBox2d& box, double cell, F&& weight) {
  WeightRaster r;
  r.box_ = box;
  r.cell_ = cell;
  r.nx_ = static_cast<int>(std::ceil(box.sizes().x() / cell)) + 1;
  r.ny_ = static_cast<int>(std::ceil(box.sizes().y() / cell)) + 1;
  r.w_.resize(static_cast<std::size_t>(r.nx_) * r.ny_);
  for (int j = 0; j < r.ny_; ++j)
    for (int i = 0; i < r.nx_; ++i)
      r.w_[static_cast<std::size_t>(j) * r.nx_ + i] =
          static_cast<float>(weight(Eigen::Vector2d(box.min().x() + i * cell, box.min().y() + j * cell)));
  return r;
}

double WeightRaster::Sample(double x, double y) const {
  if (w_.empty()) return 0.0;
  const double fx = (x - box_.min().x()) / cell_, fy = (y - box_.min().y()) / cell_;
  if (!(fx >= 0 && fy >= 0 && fx < nx_ - 1 && fy < ny_ - 1)) return 0.0;  // also rejects NaN
  const int i = static_cast<int>(fx), j = static_cast<int>(fy);
  const double tx = fx - i, ty = fy - j;
  const std::size_t k = static_cast<std::size_t>(j) * nx_ + i;
  const double a = w_[k] + tx * (w_[k + 1] - w_[k]);
  const double b = w_[k + nx_] + tx * (w_[k + nx_ + 1] - w_[k + nx_]);
  return a + ty * (b - a);
}

ScenarioEnvironment::ScenarioEnvironment(const Scenario& sc, const teleop::ReferencePath& centre_line)
    : base_mu_(sc.base_mu) {
  for (const auto& f : sc.friction) {
    Extent e = MakeExtent(f, centre_line);
    friction_.emplace_back(WeightRaster::Build(e.box, kCell, e.weight), f.mu);
    friction_outlines_.push_back({e.outline, f.mu, Eigen::Vector2d::Zero()});
  }
  for (const auto& w : sc.wind) {
    Extent e = MakeExtent(w, centre_line);
    wind_.emplace_back(WeightRaster::Build(e.box, kCell, e.weight), w.Velocity());
    wind_outlines_.push_back({e.outline, 0.0, w.Velocity()});
  }
}

double ScenarioEnvironment::Friction(double x, double y) const {
  double mu = base_mu_;
  for (const auto& [raster, mu_i] : friction_) mu += raster.Sample(x, y) * (mu_i - mu);
  return mu;
}

Eigen::Vector2d ScenarioEnvironment::Wind(double x, double y) const {
  Eigen::Vector2d v = Eigen::Vector2d::Zero();
  for (const auto& [raster, v_i] : wind_) v += raster.Sample(x, y) * v_i;
  return v;
}

}  // namespace teleopsim::sim
