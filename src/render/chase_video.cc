#include "src/render/chase_video.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "common/errors.h"
#include "common/sim_time.h"
#include "common/units.h"
#include "src/render/canvas.h"
#include "src/render/style.h"

namespace teleopsim::render {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

const cv::Scalar kSky{235, 215, 190};
const cv::Scalar kGrass{170, 200, 170};
const cv::Scalar kUser{150, 90, 120};  // palette::kTraffic
constexpr double kVehicleHeightM = 1.5, kPedestrianHeightM = 1.8;
constexpr double kDrawRangeM = 160;  // lanes and users farther from the camera are not drawn

// A camera behind the pose, looking along its heading, pitched down (see the header).
class Camera {
 public:
  Camera(double x, double y, double yaw, const ChaseOptions& o, const cv::Size& size) : o_(o) {
    const Vector3d e(std::cos(yaw), std::sin(yaw), 0);
    c_ = Vector3d(x, y, 0) - o.behind_m * e + Vector3d(0, 0, o.height_m);
    const double pitch = std::atan2(o.height_m, o.behind_m + o.look_ahead_m);
    f_ = std::cos(pitch) * e - std::sin(pitch) * Vector3d::UnitZ();
    r_ = Vector3d(std::sin(yaw), -std::cos(yaw), 0);
    u_ = r_.cross(f_);
    cx_ = 0.5 * size.width;
    cy_ = 0.5 * size.height;
    fpx_ = cx_ / std::tan(0.5 * DegToRad(o.hfov_deg));
    horizon_v_ = cy_ - fpx_ * std::tan(pitch);
  }
  Vector3d ToCamera(const Vector3d& p) const {
    const Vector3d d = p - c_;
    return {d.dot(r_), d.dot(u_), d.dot(f_)};
  }
  Vector2d Project(const Vector3d& pc) const {
    return {cx_ + fpx_ * pc.x() / pc.z(), cy_ - fpx_ * pc.y() / pc.z()};
  }
  double HorizonV() const { return horizon_v_; }
  Vector2d Position() const { return c_.head<2>(); }

  // Polygon (world) clipped to z >= near in camera coordinates, projected; empty if hidden.
  std::vector<Vector2d> ProjectPolygon(const std::vector<Vector3d>& world) const {
    std::vector<Vector3d> in;
    in.reserve(world.size());
    for (const auto& p : world) in.push_back(ToCamera(p));
    std::vector<Vector3d> out;
    const double near = o_.near_m;
    for (std::size_t i = 0; i < in.size(); ++i) {  // Sutherland-Hodgman against one plane
      const Vector3d& a = in[i];
      const Vector3d& b = in[(i + 1) % in.size()];
      const bool ain = a.z() >= near, bin = b.z() >= near;
      if (ain) out.push_back(a);
      if (ain != bin) out.push_back(a + (b - a) * ((near - a.z()) / (b.z() - a.z())));
    }
    std::vector<Vector2d> px;
    px.reserve(out.size());
    for (const auto& p : out) px.push_back(Project(p));
    return px.size() >= 3 ? px : std::vector<Vector2d>{};
  }

 private:
  const ChaseOptions& o_;
  Vector3d c_, f_, r_, u_;
  double cx_ = 0, cy_ = 0, fpx_ = 1, horizon_v_ = 0;
};

// Left (d > 0) / right offset of a polyline, by the average of neighbouring segment normals.
std::vector<Vector2d> Offset(const std::vector<Vector2d>& p, double d) {
  std::vector<Vector2d> out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vector2d a = p[i > 0 ? i - 1 : i], b = p[i + 1 < p.size() ? i + 1 : i];
    Vector2d t = b - a;
    if (t.norm() < 1e-9) continue;
    t.normalize();
    out.push_back(p[i] + d * Vector2d(-t.y(), t.x()));
  }
  return out;
}

double DistanceToPolyline(const std::vector<Vector2d>& p, const Vector2d& q) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const Vector2d d = p[i + 1] - p[i];
    const double len2 = d.squaredNorm();
    const double u = len2 > 0 ? std::clamp((q - p[i]).dot(d) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (p[i] + u * d - q).norm());
  }
  return best;
}

struct Box {
  double x, y, yaw, length, width, height;
  cv::Scalar color;
};

// A box as its visible faces (sides facing the camera, then the top), filled and outlined.
void DrawBox(cv::Mat& img, const Camera& cam, const Box& b) {
  const Vector2d e(std::cos(b.yaw), std::sin(b.yaw)), l(-e.y(), e.x());
  const Vector2d c(b.x, b.y);
  const double a = 0.5 * b.length, w = 0.5 * b.width;
  const Vector2d q[4] = {c + a * e + w * l, c - a * e + w * l, c - a * e - w * l, c + a * e - w * l};
  const auto at = [](const Vector2d& p, double z) { return Vector3d(p.x(), p.y(), z); };
  for (int i = 0; i < 4; ++i) {
    const Vector2d& p0 = q[i];
    const Vector2d& p1 = q[(i + 1) % 4];
    const Vector2d mid = 0.5 * (p0 + p1);
    const Vector2d outward = mid - c;
    if (outward.dot(cam.Position() - mid) <= 0) continue;  // faces away from the camera
    const auto px = cam.ProjectPolygon({at(p0, 0), at(p1, 0), at(p1, b.height), at(p0, b.height)});
    if (px.empty()) continue;
    FillPolygon(img, px, b.color * 0.8);
    DrawPolygonOutline(img, px, b.color * 0.5, 1);
  }
  const auto top =
      cam.ProjectPolygon({at(q[0], b.height), at(q[1], b.height), at(q[2], b.height), at(q[3], b.height)});
  if (!top.empty()) {
    FillPolygon(img, top, b.color);
    DrawPolygonOutline(img, top, b.color * 0.5, 1);
  }
}

cv::Scalar SignalColor(char s) {
  switch (s) {
    case 'r':
    case 'R':
    case 'u':
      return {40, 40, 220};
    case 'y':
    case 'Y':
      return {0, 190, 255};
    case 'g':
    case 'G':
      return {60, 170, 40};
    default:
      return {150, 150, 150};
  }
}

// One half: the street as `frame` shows it, the camera behind its ego pose.
void DrawStreet(cv::Mat& img, const std::vector<LaneShape>& lanes, const teleop::StateFrame& frame,
                const ChaseOptions& o) {
  const Camera cam(frame.x, frame.y, frame.yaw, o, img.size());
  const int hv = std::clamp(static_cast<int>(std::lround(cam.HorizonV())), 0, img.rows);
  img.setTo(kGrass);
  if (hv > 0) img(cv::Rect(0, 0, img.cols, hv)).setTo(kSky);
  const Vector2d eye = cam.Position();
  for (const auto& lane : lanes) {
    if (lane.shape.size() < 2) continue;
    if (DistanceToPolyline(lane.shape, eye) > kDrawRangeM) continue;  // segments: long lanes have few points
    std::vector<Vector2d> left = Offset(lane.shape, 0.5 * lane.width_m);
    const std::vector<Vector2d> right = Offset(lane.shape, -0.5 * lane.width_m);
    left.insert(left.end(), right.rbegin(), right.rend());
    std::vector<Vector3d> poly;
    for (const auto& p : left) poly.emplace_back(p.x(), p.y(), 0);
    const auto px = cam.ProjectPolygon(poly);
    if (px.empty()) continue;
    FillPolygon(img, px, palette::kAsphalt);
    if (!lane.internal) DrawPolygonOutline(img, px, palette::kMarking, 1);
  }
  std::vector<Box> boxes;
  for (const auto& u : frame.street.users) {
    const bool ped = u.kind == teleop::RoadUserKind::kPedestrian;
    boxes.push_back({u.x, u.y, u.yaw, u.length_m, u.width_m, ped ? kPedestrianHeightM : kVehicleHeightM,
                     ped ? cv::Scalar(60, 120, 230) : kUser});
  }
  const Vector2d e(std::cos(frame.yaw), std::sin(frame.yaw));
  boxes.push_back({frame.x + o.cg_to_centre_m * e.x(), frame.y + o.cg_to_centre_m * e.y(), frame.yaw,
                   o.ego_length_m, o.ego_width_m, kVehicleHeightM, ModeColor(o.mode)});
  std::erase_if(boxes, [&](const Box& b) { return (Vector2d(b.x, b.y) - eye).norm() > kDrawRangeM; });
  std::sort(boxes.begin(), boxes.end(), [&](const Box& a, const Box& b) {
    return (Vector2d(a.x, a.y) - eye).squaredNorm() > (Vector2d(b.x, b.y) - eye).squaredNorm();
  });
  for (const auto& b : boxes) DrawBox(img, cam, b);
  // The next signal: a coloured dot and its distance, top right.
  const cv::Point dot(img.cols - 34, 34);
  if (frame.street.signal) {
    cv::circle(img, dot, 16, SignalColor(frame.street.signal->state), cv::FILLED, cv::LINE_AA);
    cv::circle(img, dot, 16, palette::kText, 2, cv::LINE_AA);
    DrawText(img, "signal " + FormatNumber(frame.street.signal->distance_m, 0) + " m", {dot.x - 24, dot.y},
             text::kSmall, HAlign::kRight, VAlign::kMiddle, &palette::kWhite, 3);
  } else {
    DrawText(img, "no signal ahead", {img.cols - 12, dot.y}, text::kSmall, HAlign::kRight, VAlign::kMiddle,
             &palette::kWhite, 3);
  }
}

}  // namespace

cv::Mat DrawChaseFrame(const std::vector<LaneShape>& lanes, const ViewFrame& f, const ChaseOptions& o) {
  cv::Mat img(o.height_px, 2 * o.half_width_px, CV_8UC3, palette::kWhite);
  cv::Mat left = img(cv::Rect(0, 0, o.half_width_px, o.height_px));
  cv::Mat right = img(cv::Rect(o.half_width_px, 0, o.half_width_px, o.height_px));
  DrawStreet(left, lanes, f.truth, o);
  const std::string mode = o.mode.empty() ? std::string() : o.mode + ", ";
  DrawText(left,
           mode + "true street  t = " + FormatNumber(f.t_s, 1) + " s  " +
               FormatNumber(MpsToKmh(f.truth.speed), 1) + " km/h (cmd " +
               FormatNumber(MpsToKmh(f.cmd_speed_mps), 1) + ")",
           {10, o.height_px - 12}, text::kSmall, HAlign::kLeft, VAlign::kBottom, &palette::kWhite, 3);
  if (f.station) {
    DrawStreet(right, lanes, *f.station, o);
    const double age_ms = 1e3 * (f.t_s - ToSeconds(f.station->capture_time));
    DrawText(right,
             "operator's view  frame age " + FormatNumber(age_ms, 0) + " ms  " +
                 FormatNumber(MpsToKmh(f.station->speed), 1) + " km/h",
             {10, o.height_px - 12}, text::kSmall, HAlign::kLeft, VAlign::kBottom, &palette::kWhite, 3);
  } else {
    right.setTo(cv::Scalar(60, 60, 60));
    TextStyle st = text::kLabel;
    st.color = palette::kWhite;
    DrawText(right, "operator's view: no frame yet", {o.half_width_px / 2, o.height_px / 2}, st,
             HAlign::kCenter, VAlign::kMiddle, nullptr, 0);
  }
  cv::line(img, {o.half_width_px, 0}, {o.half_width_px, o.height_px - 1}, palette::kText, 2);
  return img;
}

void WriteChaseVideo(const std::vector<LaneShape>& lanes, const std::vector<ViewFrame>& frames,
                     const ChaseOptions& o, const std::string& path) {
  const cv::Size size(2 * o.half_width_px, o.height_px);
  cv::VideoWriter writer(path, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), o.fps, size);
  if (!writer.isOpened()) throw InputError(path, "", "cannot write video (OpenCV VideoWriter, mp4v)");
  for (const auto& f : frames) writer.write(DrawChaseFrame(lanes, f, o));
  writer.release();
}

}  // namespace teleopsim::render
