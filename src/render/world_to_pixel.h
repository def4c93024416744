#pragma once
// Bounds and the world -> image transform of the bird's-eye overlays.
//
// World frame W: x east, y north [m]. Image: u to the right, v down [px], OpenCV's
// convention that integer coordinates are pixel centres. One scale for both axes (no
// distortion of the geometry), y flipped so north is up:
//   u = (x - x_left_m) * px_per_m,   v = (y_top_m - y) * px_per_m
// where (x_left_m, y_top_m) is the world point at pixel (0, 0).
#include <Eigen/Core>
#include <limits>
#include <opencv2/core.hpp>

namespace teleopsim::render {

// Axis-aligned box in the world frame; empty (Valid() == false) until something is added.
struct Bounds {
  Eigen::Vector2d min{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Eigen::Vector2d max{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};

  void Extend(const Eigen::Vector2d& p);  // non-finite points are ignored
  void Extend(const Bounds& other);
  // Grows every side by margin_m (also turns a single point into a box).
  void Pad(double margin_m);
  bool Valid() const { return min.x() <= max.x() && min.y() <= max.y(); }
  double Width() const { return max.x() - min.x(); }
  double Height() const { return max.y() - min.y(); }
  Eigen::Vector2d Center() const { return 0.5 * (min + max); }
};

struct WorldToPixel {
  double px_per_m = 1.0;
  double x_left_m = 0.0;  // world x at u = 0
  double y_top_m = 0.0;   // world y at v = 0

  // The largest scale at which `bounds` fits inside `viewport` (pixel rectangle), centred
  // in it. Degenerate bounds are widened to at least 1 m on each axis first; invalid bounds
  // are replaced by a 100 m square at the origin so that an empty scene still renders.
  static WorldToPixel FitToBounds(const Bounds& bounds, const cv::Rect& viewport);

  Eigen::Vector2d ToPixel(const Eigen::Vector2d& p_W) const {
    return {(p_W.x() - x_left_m) * px_per_m, (y_top_m - p_W.y()) * px_per_m};
  }
  Eigen::Vector2d ToWorld(const Eigen::Vector2d& uv) const {
    return {x_left_m + uv.x() / px_per_m, y_top_m - uv.y() / px_per_m};
  }
  // The pixel (row/column indices) that contains a world point.
  cv::Point ToPixelIndex(const Eigen::Vector2d& p_W) const;
};

}  // namespace teleopsim::render
