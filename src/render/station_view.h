#pragma once
// The control station's window (`teleopsim drive`, issue 15: a person at the station): what the
// person sees, drawn from teleop::StationDisplay alone (the latest frame delivered, the Smith
// prediction, the SRPT target, the shaped commands, the device's input). Pure OpenCV: no
// window and no device here (the drive command shows the image).
//
//   camera   kChase: chase.mp4's perspective camera (chase_camera.h) behind the latest frame's
//            ego pose; kBirdsEye: top-down, to scale (birdseye_m_per_px), turned so the latest
//            frame's heading points up, its ego CG at the horizontal centre and at
//            kBirdsEyeEgoRow of the view's height (more road ahead than behind), with a scale bar
//            and a north arrow. Both: the network's lanes as asphalt with solid white road
//            edges and dashed lines between lanes of one edge (0.15 m, 3 m on, 6 m off),
//            the frame's road users as boxes (chase) / rectangles (bird's-eye) to scale, the
//            ego in the mode's colour (style.h).
//   smith    the predicted ego (StationDisplay::predicted: at now + tau1) as a translucent
//            ghost (kGhostAlpha of the mode's colour) with a solid outline, its road users
//            (moved to that instant) as dashed outlines (bird's-eye) / wireframes (chase).
//   srpt     the last reference pose sent: a ring on the ground with a heading arrow.
//   layout   the camera's view fills the window above a kHudHeightPx dark HUD panel.
//   HUD      top left: mode, device (UNPLUGGED when disconnected), camera, display fps;
//            top right: the frame's signal (state colour, distance) and yield junction;
//            bottom panel: the frame's age now - capture_time as a number and a bar
//            (0..kDelayBarFullMs, green below kDelayGreenMs, amber below kDelayAmberMs, red
//            beyond), the downlink delay at receipt and the uplink's nominal delay; the
//            frame's speed and the commanded speed [km/h]; the steer gauge (the input in
//            [-1, 1], and the road-wheel angle commanded with the frame's measured one on a
//            +- the car's steer limit (StationDisplay::steer_max_rad, else kSteerGaugeDeg); left is drawn to
//            the left); throttle and brake bars.
//   banner   a fault message across the middle, over everything.
// Before the first frame: a dark view with "no frame yet" and the HUD without frame values.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "common/sim_time.h"
#include "src/render/scene.h"
#include "teleop/human_station.h"

namespace teleopsim::render {

enum class StationCamera { kChase, kBirdsEye };

struct StationViewOptions {
  int width_px = 960, height_px = 600;
  StationCamera camera = StationCamera::kChase;
  std::string mode;  // nodelay, delayed, smith, srpt: caption and ego colour (style.h)
  double ego_length_m = 3.9, ego_width_m = 1.7, cg_to_centre_m = 0.35;
  double birdseye_m_per_px = 0.08;  // bird's-eye scale (ego-centred, heading up)
  std::string banner;               // a fault message drawn large across the view; empty: none
  double display_fps = 0;           // shown in a corner when > 0
};

inline constexpr double kDelayBarFullMs = 500, kDelayGreenMs = 150, kDelayAmberMs = 300;
inline constexpr double kSteerGaugeDeg =
    30;  // the road-wheel row's span without StationDisplay::steer_max_rad
inline constexpr double kBirdsEyeEgoRow = 0.7;  // of the view's height, from its top
inline constexpr int kHudHeightPx = 124;
inline constexpr double kGhostAlpha = 0.45;

// The frame age's colour: green < 150 ms, amber < 300 ms, red beyond.
cv::Scalar DelayColor(double age_ms);

// Where the parts are (the same for every frame of one options set).
struct StationViewLayout {
  cv::Rect view;       // the camera's picture: the window above the HUD
  cv::Rect hud;        // the bottom panel (kHudHeightPx tall)
  cv::Rect delay_bar;  // the age bar: filled from its left over age / kDelayBarFullMs of its width
  cv::Rect steer_input, steer_wheel;  // the steer gauge's two rows (centre = 0, left = +)
  cv::Rect throttle, brake;           // filled from the bottom
};
StationViewLayout LayoutStationView(const StationViewOptions& o);

// The bird's-eye pixel of a world point p [m] with the view placed by the pose (x, y, yaw) of
// the ego CG: u = W/2 - y_e / s, v = kBirdsEyeEgoRow h - x_e / s, with W x h the view's size
// (the window above the HUD), (x_e, y_e) = p in the ego's frame (x_e ahead, y_e left),
// s = birdseye_m_per_px.
Eigen::Vector2d BirdsEyePixel(double x, double y, double yaw, const Eigen::Vector2d& p,
                              const StationViewOptions& o);

// The station's window at wall/sim instant `now` (BGR, width x height).
cv::Mat DrawStationView(const std::vector<LaneShape>& lanes, const teleop::StationDisplay& d, SimTime now,
                        const StationViewOptions& o);

}  // namespace teleopsim::render
