#pragma once
// safety.png: the longitudinal record against time, three stacked panels sharing the time
// axis, every mode in its colour (style.h):
//   (a) speed          ModeTrace::speed_mps x 3.6 [km/h] solid, cmd_speed_mps x 3.6 dashed
//   (b) gap            ModeTrace::gap_m [m], bumper to bumper to the leader; no line where
//                      there is no leader (NaN)
//   (c) time to collision  ModeTrace::ttc_s [s], only while closing (NaN otherwise), clipped
//                      at ttc_clip_s (10 s: values above are drawn on the top edge), with a
//                      dashed line at ttc_warn_s (1.5 s)
// x: ModeTrace::t_s [s] from 0 to the longest run. Panel (a)'s y range covers both speeds,
// (b)'s [0, largest gap], (c)'s [0, ttc_clip_s]. Dense traces are reduced to the min and max
// per pixel column (ColumnMinMax, plot.h), a line is broken wherever a sample has no value.
#include <opencv2/core.hpp>
#include <string>

#include "src/render/scene.h"

namespace teleopsim::render {

struct SafetyPlotOptions {
  int width_px = 1600;
  int panel_height_px = 300;
  double ttc_clip_s = 10.0;
  double ttc_warn_s = 1.5;
};

// Height of the image for these options (title, legend, 3 panels, time axis).
int SafetyPlotHeight(const SafetyPlotOptions& options);

cv::Mat DrawSafetyPlot(const Scene& scene, const SafetyPlotOptions& options = {});
void RenderSafetyPlot(const Scene& scene, const std::string& png_path, const SafetyPlotOptions& options = {});

}  // namespace teleopsim::render
