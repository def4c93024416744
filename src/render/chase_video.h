#pragma once
// chase.mp4 (`teleopsim run --video`): the street as it was and as the operator had it, side
// by side, one frame per view sample (10 fps = the 0.1 s view period: real time).
//
//   left   the true street at t: a perspective camera behind and above the ego's CG (heading
//          along the ego's yaw), the network's lanes (the overlays' LaneShape geometry) as
//          asphalt with their edges, every road user of the truth frame as a box (vehicles
//          1.5 m, pedestrians 1.8 m tall), the ego as a box in its mode's colour, and the next
//          signal's state as a coloured dot with its distance (red, amber, green; grey: off).
//   right  the operator's view: the same drawing from the latest station frame, its ego pose
//          placing the camera, its road users and its signal, with the frame's age
//          t - capture_time written on it ("no frame yet" before the first one arrives).
// Camera: ChaseOptions::behind_m behind the CG, height_m above the ground, pitched down to
// look at the ground look_ahead_m ahead of the CG, horizontal field of view hfov_deg; the
// ground is clipped at near_m in front of the camera. Drawn far to near (painter's order).
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "src/render/scene.h"
#include "teleop/messages.h"

namespace teleopsim::render {

// One instant (src/sim/loop.h ViewSample, as plain render input).
struct ViewFrame {
  double t_s = 0;
  teleop::StateFrame truth;                   // captured at t
  std::optional<teleop::StateFrame> station;  // the latest frame the station had at t
  double cmd_speed_mps = 0;
};

struct ChaseOptions {
  int half_width_px = 640, height_px = 480;  // each half; the video is 2 x half_width wide
  double fps = 10;                           // frames per second (one per view sample)
  double behind_m = 10, height_m = 5, look_ahead_m = 20, hfov_deg = 75, near_m = 0.5;
  double ego_length_m = 3.9, ego_width_m = 1.7;
  double cg_to_centre_m = 0.35;  // ego CG -> footprint centre along the heading [m]
  std::string mode;              // ego colour and caption
};

// One video frame (2 x half_width_px by height_px, BGR).
cv::Mat DrawChaseFrame(const std::vector<LaneShape>& lanes, const ViewFrame& frame,
                       const ChaseOptions& options);
// Writes every frame to an mp4 (fourcc mp4v) at options.fps; throws InputError(path) when the
// writer cannot open the file.
void WriteChaseVideo(const std::vector<LaneShape>& lanes, const std::vector<ViewFrame>& frames,
                     const ChaseOptions& options, const std::string& path);

}  // namespace teleopsim::render
