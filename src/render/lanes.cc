#include "src/render/lanes.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "src/render/canvas.h"
#include "src/render/style.h"

namespace teleopsim::render {
namespace {

using Eigen::Vector2d;
using Polyline = std::vector<Vector2d>;

Vector2d Left(const Vector2d& t) { return {-t.y(), t.x()}; }

Polyline ToPixels(const GroundToPixel& to_px, const Polyline& world) {
  Polyline out;
  out.reserve(world.size());
  for (const auto& p : world) out.push_back(to_px(p));
  return out;
}

}  // namespace

Polyline OffsetPolyline(const Polyline& in, double d) {
  Polyline c;
  c.reserve(in.size());
  for (const auto& p : in) {
    if (p.allFinite() && (c.empty() || (p - c.back()).squaredNorm() > 1e-12)) c.push_back(p);
  }
  Polyline out;
  if (c.size() < 2) return out;
  out.reserve(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Vector2d t_prev = (c[i > 0 ? i : 1] - c[i > 0 ? i - 1 : 0]).normalized();
    const Vector2d t_next = (c[i + 1 < c.size() ? i + 1 : i] - c[i + 1 < c.size() ? i : i - 1]).normalized();
    Vector2d t = t_prev + t_next;
    if (t.squaredNorm() < 1e-12) t = t_next;
    t.normalize();
    const Vector2d n = Left(t);
    const double cos_half = std::max(n.dot(Left(t_next)), 1.0 / 3.0);
    out.push_back(c[i] + n * (d / cos_half));
  }
  return out;
}

Polyline ExtendedPolyline(const Polyline& in, double d) {
  Polyline out = in;
  if (out.size() < 2) return out;
  const Vector2d t0 = out[1] - out[0], t1 = out[out.size() - 1] - out[out.size() - 2];
  if (t0.norm() > 1e-9) out.front() -= d * t0.normalized();
  if (t1.norm() > 1e-9) out.back() += d * t1.normalized();
  return out;
}

std::map<std::string, std::pair<int, int>> LaneIndexRanges(const std::vector<const LaneShape*>& lanes) {
  std::map<std::string, std::pair<int, int>> index_range;
  for (const LaneShape* lane : lanes) {
    if (lane->internal || lane->edge_id.empty()) continue;
    auto [it, inserted] = index_range.try_emplace(lane->edge_id, lane->index, lane->index);
    if (!inserted) {
      it->second.first = std::min(it->second.first, lane->index);
      it->second.second = std::max(it->second.second, lane->index);
    }
  }
  return index_range;
}

void DrawLanesTopDown(cv::Mat& img, const std::vector<const LaneShape*>& lanes, const GroundToPixel& to_px,
                      double px_per_m, double markings_min_lane_px) {
  // Asphalt first for every lane, so markings are never covered by a neighbour's fill.
  for (const LaneShape* lane : lanes) {
    // Lengthened by a few centimetres at both ends: consecutive lanes then overlap and the
    // anti-aliased polygon edges leave no light seam across the road.
    const Polyline shape = ExtendedPolyline(lane->shape, 0.6 / px_per_m);
    Polyline left = OffsetPolyline(shape, 0.5 * lane->width_m);
    const Polyline right = OffsetPolyline(shape, -0.5 * lane->width_m);
    if (left.size() < 2) continue;
    left.insert(left.end(), right.rbegin(), right.rend());
    FillPolygon(img, ToPixels(to_px, left), palette::kAsphalt);
  }
  const auto index_range = LaneIndexRanges(lanes);
  for (const LaneShape* lane : lanes) {
    if (lane->internal) continue;
    const double width_px = lane->width_m * px_per_m;
    const bool markings = width_px >= markings_min_lane_px;
    int lo = lane->index, hi = lane->index;
    if (auto it = index_range.find(lane->edge_id); !lane->edge_id.empty() && it != index_range.end()) {
      std::tie(lo, hi) = it->second;
    }
    const Polyline left_px = ToPixels(to_px, OffsetPolyline(lane->shape, 0.5 * lane->width_m));
    const Polyline right_px = ToPixels(to_px, OffsetPolyline(lane->shape, -0.5 * lane->width_m));
    if (!markings) {
      if (lane->index == hi) DrawPolyline(img, left_px, palette::kAsphaltEdge, 1);
      if (lane->index == lo) DrawPolyline(img, right_px, palette::kAsphaltEdge, 1);
      continue;
    }
    const int t = std::max(1, static_cast<int>(std::lround(kMarkingWidthM * px_per_m)));
    if (lane->index == lo) DrawPolyline(img, right_px, palette::kMarking, t);
    if (lane->index == hi) {
      DrawPolyline(img, left_px, palette::kMarking, t);
    } else {
      DrawDashedPolyline(img, left_px, palette::kMarking, t, kMarkingDashM * px_per_m,
                         kMarkingGapM * px_per_m);
    }
  }
}

}  // namespace teleopsim::render
