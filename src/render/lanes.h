#pragma once
// Lane geometry and the top-down lane painter shared by the bird's-eye overlays (overlay.h)
// and the station window's bird's-eye camera (station_view.h): asphalt polygons from a lane's
// centre shape and width, and the markings (solid white outer road edges, dashed white lines
// between lanes of one edge: 0.15 m wide, 3 m dashes, 6 m gaps; below markings_min_lane_px
// of lane width only thin grey road edges). The world -> pixel map is passed in, so a view
// may be north up (WorldToPixel) or turned to a heading.
#include <Eigen/Core>
#include <functional>
#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

#include "src/render/scene.h"

namespace teleopsim::render {

inline constexpr double kMarkingWidthM = 0.15, kMarkingDashM = 3.0, kMarkingGapM = 6.0;

// Polyline shifted by d to its left (d < 0: right), mitred at the vertices; the mitre is
// limited to 3 x |d| so sharp SUMO kinks do not spike.
std::vector<Eigen::Vector2d> OffsetPolyline(const std::vector<Eigen::Vector2d>& in, double d);
// The polyline with its first and last segments prolonged by d.
std::vector<Eigen::Vector2d> ExtendedPolyline(const std::vector<Eigen::Vector2d>& in, double d);

// Per edge id, the lowest and highest lane index among `lanes` (internal lanes and lanes
// without an edge id left out): a lane's right border is a road edge when its index is the
// lowest, its left border when it is the highest; otherwise the border separates two lanes.
std::map<std::string, std::pair<int, int>> LaneIndexRanges(const std::vector<const LaneShape*>& lanes);

using GroundToPixel = std::function<Eigen::Vector2d(const Eigen::Vector2d&)>;
// Asphalt for every lane first (each lengthened by 0.6 px so neighbours leave no seam), then
// the markings; px_per_m is the view's scale (the map must be a similarity).
void DrawLanesTopDown(cv::Mat& img, const std::vector<const LaneShape*>& lanes, const GroundToPixel& to_px,
                      double px_per_m, double markings_min_lane_px);

}  // namespace teleopsim::render
