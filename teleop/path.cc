#include "teleop/path.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "common/errors.h"
#include "common/units.h"

namespace teleopsim::teleop {
namespace {

constexpr double kDuplicateTol = 1e-6;  // [m] points closer than this are one point

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Cumulative chord length of a polyline.
std::vector<double> ChordLengths(const std::vector<Eigen::Vector2d>& pts) {
  std::vector<double> s(pts.size(), 0.0);
  for (std::size_t i = 1; i < pts.size(); ++i) s[i] = s[i - 1] + (pts[i] - pts[i - 1]).norm();
  return s;
}

// Uniform resampling at n+1 points spanning the polyline.
std::vector<Eigen::Vector2d> Resample(const std::vector<Eigen::Vector2d>& pts, double spacing) {
  const std::vector<double> s = ChordLengths(pts);
  const double total = s.back();
  const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil(total / spacing)));
  std::vector<Eigen::Vector2d> out;
  out.reserve(n + 1);
  std::size_t seg = 0;
  for (std::size_t k = 0; k <= n; ++k) {
    const double sk = total * static_cast<double>(k) / static_cast<double>(n);
    while (seg + 2 < pts.size() && s[seg + 1] < sk) ++seg;
    const double len = s[seg + 1] - s[seg];
    const double t = len > 0 ? std::clamp((sk - s[seg]) / len, 0.0, 1.0) : 0.0;
    out.push_back(pts[seg] + t * (pts[seg + 1] - pts[seg]));
  }
  return out;
}

// Centred moving average over +-half samples; the window shrinks symmetrically near the
// ends so the end points stay where they are.
std::vector<Eigen::Vector2d> Smooth(const std::vector<Eigen::Vector2d>& pts, int half) {
  if (half <= 0) return pts;
  const int n = static_cast<int>(pts.size());
  std::vector<Eigen::Vector2d> prefix(pts.size() + 1, Eigen::Vector2d::Zero());
  for (int i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + pts[i];
  std::vector<Eigen::Vector2d> out(pts.size());
  for (int i = 0; i < n; ++i) {
    const int h = std::min({half, i, n - 1 - i});
    out[i] = (prefix[i + h + 1] - prefix[i - h]) / static_cast<double>(2 * h + 1);
  }
  return out;
}

}  // namespace

ReferencePath ReferencePath::FromPolyline(const std::vector<Eigen::Vector2d>& points, double spacing,
                                          double smoothing_m) {
  TELEOPSIM_CHECK(spacing > 0, "ReferencePath spacing must be positive");
  std::vector<Eigen::Vector2d> pts;
  for (const auto& p : points) {
    TELEOPSIM_CHECK(p.allFinite(), "ReferencePath point is not finite");
    if (pts.empty() || (p - pts.back()).norm() > kDuplicateTol) pts.push_back(p);
  }
  ReferencePath path;
  if (pts.size() < 2) return path;

  pts = Resample(pts, spacing);
  if (smoothing_m > 0) {
    pts = Smooth(pts, static_cast<int>(std::lround(0.5 * smoothing_m / spacing)));
    pts = Resample(pts, spacing);  // smoothing shortens corners: restore uniform spacing
  }
  const std::vector<double> s = ChordLengths(pts);
  const std::size_t n = pts.size();
  path.samples_.resize(n);
  // Heading: the mean of the adjacent chord headings inside (second-order accurate on
  // uniform samples); at the two ends extrapolated by half a chord turn, so an arc's end
  // heading carries no half-chord bias. Unwrapped so it is continuous in s.
  std::vector<double> chord(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Eigen::Vector2d d = pts[i + 1] - pts[i];
    chord[i] = std::atan2(d.y(), d.x());
    if (i > 0) chord[i] = chord[i - 1] + WrapAngle(chord[i] - chord[i - 1]);
  }
  for (std::size_t i = 0; i < n; ++i) {
    double h;
    if (n == 2) {
      h = chord[0];
    } else if (i == 0) {
      h = chord[0] - 0.5 * (chord[1] - chord[0]);
    } else if (i + 1 == n) {
      h = chord[n - 2] + 0.5 * (chord[n - 2] - chord[n - 3]);
    } else {
      h = 0.5 * (chord[i - 1] + chord[i]);
    }
    path.samples_[i] = PathSample{s[i], pts[i].x(), pts[i].y(), h, 0.0};
  }
  // Curvature = d(heading)/ds by central differences.
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1;
    const std::size_t b = i + 1 == n ? n - 1 : i + 1;
    const double ds = path.samples_[b].s - path.samples_[a].s;
    path.samples_[i].curvature = ds > 0 ? (path.samples_[b].heading - path.samples_[a].heading) / ds : 0.0;
  }
  return path;
}

ReferencePath ReferencePath::FromSamples(std::vector<PathSample> samples) {
  TELEOPSIM_CHECK(samples.size() >= 2, "ReferencePath::FromSamples needs at least two samples");
  TELEOPSIM_CHECK(samples.front().s == 0.0, "ReferencePath::FromSamples: s must start at 0");
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const PathSample& q = samples[i];
    TELEOPSIM_CHECK(std::isfinite(q.s) && std::isfinite(q.x) && std::isfinite(q.y) &&
                        std::isfinite(q.heading) && std::isfinite(q.curvature),
                    "ReferencePath::FromSamples: sample is not finite");
    TELEOPSIM_CHECK(i == 0 || q.s > samples[i - 1].s, "ReferencePath::FromSamples: s must increase");
  }
  ReferencePath path;
  path.samples_ = std::move(samples);
  return path;
}

ReferencePath ReferencePath::WithLateralOffset(const std::function<double(double)>& offset) const {
  std::vector<Eigen::Vector2d> pts;
  pts.reserve(samples_.size());
  for (const auto& q : samples_) {
    const double d = offset(q.s);
    pts.emplace_back(q.x - d * std::sin(q.heading), q.y + d * std::cos(q.heading));
  }
  const double spacing = samples_.size() > 1 ? Length() / static_cast<double>(samples_.size() - 1) : 0.25;
  return FromPolyline(pts, spacing, 0.0);
}

double ReferencePath::Length() const { return samples_.empty() ? 0.0 : samples_.back().s; }

PathSample ReferencePath::At(double s) const {
  TELEOPSIM_CHECK(!samples_.empty(), "ReferencePath::At on an empty path");
  if (s <= samples_.front().s) return samples_.front();
  if (s >= samples_.back().s) return samples_.back();
  auto it = std::upper_bound(samples_.begin(), samples_.end(), s,
                             [](double v, const PathSample& q) { return v < q.s; });
  const PathSample& b = *it;
  const PathSample& a = *(it - 1);
  const double t = (s - a.s) / (b.s - a.s);
  return PathSample{s, a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.heading + t * (b.heading - a.heading),
                    a.curvature + t * (b.curvature - a.curvature)};
}

PathProjection ReferencePath::Project(const Eigen::Vector2d& p, double s_hint, double window) const {
  TELEOPSIM_CHECK(samples_.size() >= 2, "ReferencePath::Project on a path with fewer than 2 samples");
  std::size_t lo = 0, hi = samples_.size() - 1;  // segment range [lo, hi)
  if (std::isfinite(s_hint)) {
    auto first = std::lower_bound(samples_.begin(), samples_.end(), s_hint - window,
                                  [](const PathSample& q, double v) { return q.s < v; });
    auto last = std::upper_bound(samples_.begin(), samples_.end(), s_hint + window,
                                 [](double v, const PathSample& q) { return v < q.s; });
    lo = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, (first - samples_.begin()) - 1));
    hi = static_cast<std::size_t>(
        std::min<std::ptrdiff_t>(static_cast<std::ptrdiff_t>(samples_.size()) - 1, last - samples_.begin()));
    if (hi <= lo) hi = std::min(lo + 1, samples_.size() - 1), lo = hi - 1;
  }
  double best_d2 = std::numeric_limits<double>::infinity();
  std::size_t best = lo;
  double best_t = 0.0;
  for (std::size_t i = lo; i < hi; ++i) {
    const Eigen::Vector2d a(samples_[i].x, samples_[i].y);
    const Eigen::Vector2d ab = Eigen::Vector2d(samples_[i + 1].x, samples_[i + 1].y) - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const double d2 = (a + t * ab - p).squaredNorm();
    if (d2 < best_d2) best_d2 = d2, best = i, best_t = t;
  }
  const PathSample& a = samples_[best];
  const PathSample& b = samples_[best + 1];
  const Eigen::Vector2d pa(a.x, a.y);
  const Eigen::Vector2d ab = Eigen::Vector2d(b.x, b.y) - pa;
  PathProjection out;
  out.segment = best;
  out.s = a.s + best_t * (b.s - a.s);
  // Signed distance to the segment's line (+ left of travel): exact inside the segment and
  // the natural extension beyond the path's ends.
  out.lateral = ab.norm() > 0 ? Cross(ab, p - pa) / ab.norm() : 0.0;
  out.heading = a.heading + best_t * (b.heading - a.heading);
  out.curvature = a.curvature + best_t * (b.curvature - a.curvature);
  return out;
}

}  // namespace teleopsim::teleop
