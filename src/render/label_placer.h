#pragma once
// LabelPlacer: where the overlay's text labels go (friction patches, wind zones, events,
// section ticks; src/render/overlay.cc), so they land on open ground next to what they name
// and not on each other or on the furniture (scale bar, legend).
//
// Inputs:  Build: the image drawn so far and the map rectangle (the image minus the title
//          band). Place: a label's box size and candidate centres in order of preference.
//          Reserve: a box other furniture occupies.
// Outputs: Place: the chosen box (inside the map whenever a candidate fits there).
// State:   the ink map (integral image, half resolution) of the image at Build, and every
//          box placed or reserved since.
//
// Ink: pixels whose grey-level morphological gradient (3 x 3) exceeds 8, plus the asphalt
// (palette::kAsphalt +- 4 per channel), at half resolution: flat fills carry no ink, lines,
// text, markers and roads do. Ink(r) is the ink count in r in full-resolution pixels.
// Place scores every candidate i whose box r lies inside the map,
//   score_i = Ink(r) + 2 i + 4 sum_q area(r & q)     (q: the boxes placed or reserved),
// and takes the lowest (the first on a tie): an overlap costs 4 per pixel, more than any ink
// (at most 1 per pixel), so a label only overlaps another when every candidate does. When no
// candidate box fits inside the map, the first is clamped into it.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

namespace teleopsim::render {

class LabelPlacer {
 public:
  // Snapshot of the ink in `img` (8-bit BGR) and the map rectangle the labels must stay in.
  // Forgets nothing placed before.
  void Build(const cv::Mat& img, const cv::Rect& map);
  // Chooses the box of a label of `size` (padding included) among boxes centred on
  // `centres` (pixels); the box counts as occupied for later labels.
  cv::Rect Place(const cv::Size& size, const std::vector<Eigen::Vector2d>& centres);
  // Marks r as occupied (not a label, e.g. the scale bar).
  void Reserve(const cv::Rect& r) { placed_.push_back(r); }
  // Ink pixels in r (full-resolution pixels, estimated from the half-resolution map).
  double Ink(const cv::Rect& r) const;

 private:
  static constexpr double kScale = 0.5;  // ink map resolution: labels are tens of pixels
  cv::Rect map_;
  cv::Mat integral_;
  std::vector<cv::Rect> placed_;
};

// Candidate centres for the label of a polygon (pixels): every vertex (at most ~24 of them)
// pushed away from the centroid c by push_px plus half the label, per axis,
//   centre = v + d .* (push_px + w / 2, push_px + h / 2),  d = (v - c) / |v - c|,
// then the centroid itself as the last resort. Vertices at the centroid are skipped.
std::vector<Eigen::Vector2d> AroundPolygon(const std::vector<Eigen::Vector2d>& px, double push_px,
                                           const cv::Size& label);

}  // namespace teleopsim::render
