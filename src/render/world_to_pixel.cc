#include "src/render/world_to_pixel.h"

#include <algorithm>
#include <cmath>

namespace teleopsim::render {

void Bounds::Extend(const Eigen::Vector2d& p) {
  if (!std::isfinite(p.x()) || !std::isfinite(p.y())) return;
  min = min.cwiseMin(p);
  max = max.cwiseMax(p);
}

void Bounds::Extend(const Bounds& other) {
  if (!other.Valid()) return;
  Extend(other.min);
  Extend(other.max);
}

void Bounds::Pad(double margin_m) {
  if (!Valid()) return;
  min.array() -= margin_m;
  max.array() += margin_m;
}

WorldToPixel WorldToPixel::FitToBounds(const Bounds& bounds, const cv::Rect& viewport) {
  Bounds b = bounds;
  if (!b.Valid()) {
    b = Bounds{};
    b.Extend(Eigen::Vector2d(-50, -50));
    b.Extend(Eigen::Vector2d(50, 50));
  }
  constexpr double kMinExtentM = 1.0;  // a point or a straight axis-aligned line still gets a scale
  const Eigen::Vector2d c = b.Center();
  const double w = std::max(b.Width(), kMinExtentM);
  const double h = std::max(b.Height(), kMinExtentM);
  WorldToPixel t;
  t.px_per_m = std::min(std::max(viewport.width, 1) / w, std::max(viewport.height, 1) / h);
  // Centre of the bounds at the centre of the viewport (pixel-centre convention).
  const double u_c = viewport.x + 0.5 * (viewport.width - 1);
  const double v_c = viewport.y + 0.5 * (viewport.height - 1);
  t.x_left_m = c.x() - u_c / t.px_per_m;
  t.y_top_m = c.y() + v_c / t.px_per_m;
  return t;
}

cv::Point WorldToPixel::ToPixelIndex(const Eigen::Vector2d& p_W) const {
  const Eigen::Vector2d uv = ToPixel(p_W);
  return {static_cast<int>(std::lround(uv.x())), static_cast<int>(std::lround(uv.y()))};
}

}  // namespace teleopsim::render
