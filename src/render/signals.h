#pragma once
// Signals against distance (paper Fig. 9): five stacked panels sharing the distance axis,
// every mode in its colour (style.h), the sections shaded and labelled:
//   (a) cross-track error = ModeTrace::lateral_m [m]
//   (b) steer             = steer_rad x 180/pi [deg]
//   (c) steer rate        = steer_rate_radps x 180/pi [deg/s], with +-Scene::steer_rate_limit_radps
//                           dashed when > 0 (the 10 deg/s actuator limit)
//   (d) speed             = speed_mps x 3.6 [km/h]
//   (e) lateral accel.    = ay_mps2 [m/s^2]
// x: distance along the reference ModeTrace::s_m [m], over [0, reference length] (or the
// recorded s range when there is no reference). Each panel's y range covers every mode's
// finite samples (no clipping of an unstable mode), widened to whole tick steps. Dense
// traces are reduced to the min and max per pixel column, so peaks survive.
#include <opencv2/core.hpp>
#include <string>

#include "src/render/scene.h"

namespace teleopsim::render {

struct SignalsOptions {
  int width_px = 1600;
  int panel_height_px = 280;
};

// Height of the image for these options (fixed layout: title, legend, 5 panels, x axis).
int SignalsHeight(const SignalsOptions& options);

cv::Mat DrawSignals(const Scene& scene, const SignalsOptions& options = {});
void RenderSignals(const Scene& scene, const std::string& png_path, const SignalsOptions& options = {});

}  // namespace teleopsim::render
