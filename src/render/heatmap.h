#pragma once
// A grid of coloured cells with the value written in each (the sweep's maps, docs/results.md
// "Sweeps"): columns are the values of one parameter (x), rows those of another (y, the
// first value at the bottom), or a single row for a 1-D grid. A colour bar at the right maps
// colour to value; cells without a value are grey with "n/a"; marked cells get a bold black
// border. Deterministic: the same input gives the same pixels.
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace teleopsim::render {

struct Heatmap {
  std::string title;
  std::string x_label, y_label;                 // y_label "" for a single row
  std::vector<std::string> x_values, y_values;  // y_values: one "" for a single row
  std::vector<double> values;                   // [row * x_values.size() + col]; NaN: no value
  std::vector<bool> marked;                     // empty, or one per value
  std::string colorbar_label;
  int decimals = 3;
  bool signed_values = false;                      // "+0.012"; with diverging colours symmetric about 0
  std::optional<std::pair<double, double>> range;  // colour range; default: the values' min..max
  std::string note;                                // a line under the map
  int width_px = 1400, height_px = 900;
};

// Sequential colour (dark blue -> green -> yellow) at t in [0, 1], BGR.
cv::Scalar SequentialColor(double t);
// Diverging colour (blue -> white -> red) at t in [-1, 1], BGR.
cv::Scalar DivergingColor(double t);

cv::Mat DrawHeatmap(const Heatmap& map);
void RenderHeatmap(const Heatmap& map, const std::string& png_path);

}  // namespace teleopsim::render
