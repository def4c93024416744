#pragma once
// The perspective chase camera and the street drawn through it: shared by chase.mp4
// (chase_video.h, both halves) and the control station's window (station_view.h, its chase
// camera). The camera sits ChaseOptions::behind_m behind a pose and height_m above the
// ground, looks along the pose's heading, pitched down to the ground look_ahead_m ahead of the
// pose, horizontal field of view hfov_deg; polygons are clipped at near_m in front of it.
//
// DrawChaseStreet paints, far to near: sky above the horizon, grass, the lanes as asphalt,
// their markings, then every road user of the frame and the ego as boxes (vehicles 1.5 m,
// pedestrians 1.8 m tall). Markings:
//   kOutline  every non-internal lane outlined in white, 1 px (chase.mp4's look);
//   kToScale  as the overlays (overlay.h): solid white road edges (the outer borders of an
//             edge's lanes) and dashed lines between lanes of one edge, 0.15 m wide, 3 m on,
//             6 m off, projected as ground polygons so they narrow with distance.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "src/render/chase_video.h"
#include "src/render/scene.h"
#include "teleop/messages.h"

namespace teleopsim::render {

class ChaseCamera {
 public:
  // The camera behind the pose (x, y, yaw) for an image of `size`.
  ChaseCamera(double x, double y, double yaw, const ChaseOptions& o, const cv::Size& size);
  Eigen::Vector3d ToCamera(const Eigen::Vector3d& p) const;  // (right, up, forward) [m]
  Eigen::Vector2d Project(const Eigen::Vector3d& pc) const;  // camera coordinates -> pixel
  double HorizonV() const { return horizon_v_; }             // image row of the horizon
  Eigen::Vector2d Position() const { return c_.head<2>(); }  // ground position [m]
  double NearM() const { return near_m_; }
  // A world polygon clipped to z >= near in camera coordinates, projected; empty if hidden.
  std::vector<Eigen::Vector2d> ProjectPolygon(const std::vector<Eigen::Vector3d>& world) const;
  // A world segment clipped the same way; false when wholly behind the near plane.
  bool ProjectSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, Eigen::Vector2d* pa,
                      Eigen::Vector2d* pb) const;

 private:
  Eigen::Vector3d c_, f_, r_, u_;
  double near_m_ = 0.5, cx_ = 0, cy_ = 0, fpx_ = 1, horizon_v_ = 0;
};

// A box standing on the ground: footprint centre, heading, size [m] and colour.
struct StreetBox {
  double x, y, yaw, length, width, height;
  cv::Scalar color;
};
inline constexpr double kVehicleHeightM = 1.5, kPedestrianHeightM = 1.8;
inline constexpr double kChaseDrawRangeM = 160;  // lanes and users farther from the camera are not drawn
inline const cv::Scalar kChaseSky{235, 215, 190};
inline const cv::Scalar kChaseGrass{170, 200, 170};
inline const cv::Scalar kPedestrianColor{60, 120, 230};

// The box's faces towards the camera (shaded to 0.8), then its top, filled and outlined.
void DrawStreetBox(cv::Mat& img, const ChaseCamera& cam, const StreetBox& b);
// The box's twelve edges only (a wireframe), anti-aliased.
void DrawStreetBoxWire(cv::Mat& img, const ChaseCamera& cam, const StreetBox& b, const cv::Scalar& color,
                       int thickness);
// The road users of a frame as boxes (vehicles violet, pedestrians orange).
std::vector<StreetBox> RoadUserBoxes(const teleop::StreetView& street);

// The signal state's colour: red (r, R, u), amber (y, Y), green (g, G), grey otherwise.
cv::Scalar SignalColor(char state);

enum class LaneMarkings { kOutline, kToScale };
// Sky, grass, lanes and boxes as `frame` shows them, the camera behind its ego CG pose; the
// ego as a box in o.mode's colour, its centre cg_to_centre_m ahead of the CG.
void DrawChaseStreet(cv::Mat& img, const ChaseCamera& cam, const std::vector<LaneShape>& lanes,
                     const teleop::StateFrame& frame, const ChaseOptions& o, LaneMarkings markings);
// chase.mp4's signal badge: a dot in the state's colour 34 px in from the top right corner and
// "signal 45 m" beside it, or "no signal ahead".
void DrawSignalBadge(cv::Mat& img, const teleop::StreetView& street);

}  // namespace teleopsim::render
