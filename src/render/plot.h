#pragma once
// Axes for the 2-D plots (signals against distance, RMS bars): "nice" tick values
// (1, 2, 5 x 10^k), a data -> pixel map for one rectangular panel, and the grid, ticks,
// tick labels and axis labels drawn around it.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "src/render/style.h"

namespace teleopsim::render {

struct Ticks {
  double lo = 0, hi = 1;  // the axis range, widened to whole steps
  double step = 0.2;
  int decimals = 1;  // enough to print every tick distinctly
  std::vector<double> values;
};

// Ticks covering [lo, hi] with about `target` intervals (step = 1, 2 or 5 x 10^k).
// lo == hi is widened to lo +- 1 (or +- |lo| / 10); non-finite input yields [0, 1].
Ticks NiceTicks(double lo, double hi, int target = 5);

// One plot panel: data (x, y) in [x_lo, x_hi] x [y_lo, y_hi] onto the pixel rectangle
// `rect` (y up). Drawing inside rect is clipped by drawing into rect's sub-image.
struct PlotFrame {
  cv::Rect rect;
  double x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;

  double U(double x) const { return rect.x + (x - x_lo) / (x_hi - x_lo) * (rect.width - 1); }
  double V(double y) const { return rect.y + (y_hi - y) / (y_hi - y_lo) * (rect.height - 1); }
};

// White panel, grid lines at the ticks, frame, tick marks and numbers (x numbers only when
// x_numbers is true, so stacked panels can share the axis of the bottom one).
void DrawAxes(cv::Mat& img, const PlotFrame& f, const Ticks& x, const Ticks& y, bool x_numbers);
// Grid lines at the ticks over whatever was drawn in the panel (keeps shading light).
void DrawGrid(cv::Mat& img, const PlotFrame& f, const Ticks* x, const Ticks* y);

// Points of one series (x, y x scale) in the pixels of f, keeping the min and max sample of
// each pixel column (in sample order), so that a 10,000-sample trace becomes at most 2 points
// per column with its extremes intact (the segment between columns joins their extremes,
// which is what a 2 px line shows anyway). Non-finite samples are skipped.
std::vector<Eigen::Vector2d> ColumnMinMax(const std::vector<double>& x, const std::vector<double>& y,
                                          double scale, const PlotFrame& f);

// A legend of line (or box) swatches in a row, right-aligned to `right`, vertically centred at y.
struct LegendEntry {
  std::string label;
  cv::Scalar color;
  bool box = false;  // filled box instead of a line
};
void DrawLegendRow(cv::Mat& img, const std::vector<LegendEntry>& entries, int right, int y);

// The header of a plot against time or distance: `title` left in the title band (height
// title_band_px), and below it one legend line per mode (ModeLabel, ModeColor; "no modes
// recorded" if none), right-aligned to legend_right in the legend band.
void DrawTitleAndModeLegend(cv::Mat& img, const std::string& title, const std::vector<std::string>& modes,
                            int legend_right, int title_band_px, int legend_band_px);

}  // namespace teleopsim::render
