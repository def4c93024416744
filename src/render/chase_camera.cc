#include "src/render/chase_camera.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <tuple>

#include "common/units.h"
#include "src/render/canvas.h"
#include "src/render/lanes.h"
#include "src/render/style.h"

namespace teleopsim::render {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

const cv::Scalar kUser{150, 90, 120};  // palette::kTraffic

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

// The pieces of a polyline that a dash pattern draws (on_m drawn, off_m skipped, from its
// first point); off_m <= 0: the whole line as pieces of at most on_m, so each piece's ground
// polygon stays short and near-plane clipping stays local.
std::vector<std::vector<Vector2d>> Pieces(const std::vector<Vector2d>& p, double on_m, double off_m) {
  std::vector<std::vector<Vector2d>> out;
  std::vector<Vector2d> cur;
  const double period = on_m + std::max(off_m, 0.0);
  double phase = 0;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const Vector2d a = p[i], b = p[i + 1];
    const double len = (b - a).norm();
    double t = 0;
    while (t < len) {
      const bool on = phase < on_m;
      const double step = std::min((on ? on_m : period) - phase, len - t);
      if (on) {
        if (cur.empty()) cur.push_back(a + (b - a) * (t / len));
        cur.push_back(a + (b - a) * ((t + step) / len));
      }
      t += step;
      phase += step;
      if (on && phase >= on_m) {
        if (cur.size() >= 2) out.push_back(cur);
        cur.clear();
        if (off_m <= 0) cur.push_back(a + (b - a) * (t / len));  // solid: the next piece starts here
      }
      if (phase >= period) phase -= period;
    }
  }
  if (cur.size() >= 2) out.push_back(cur);
  return out;
}

// One marking line (the polyline, kMarkingWidthM wide) as ground polygons through the camera.
void DrawGroundMarking(cv::Mat& img, const ChaseCamera& cam, const std::vector<Vector2d>& line, bool dashed) {
  const Vector2d eye = cam.Position();
  const auto pieces = dashed ? Pieces(line, kMarkingDashM, kMarkingGapM) : Pieces(line, 10.0, 0.0);
  for (const auto& piece : pieces) {
    if ((piece.front() - eye).norm() > kChaseDrawRangeM && (piece.back() - eye).norm() > kChaseDrawRangeM)
      continue;
    std::vector<Vector2d> l = Offset(piece, 0.5 * kMarkingWidthM);
    const std::vector<Vector2d> r = Offset(piece, -0.5 * kMarkingWidthM);
    l.insert(l.end(), r.rbegin(), r.rend());
    std::vector<Vector3d> poly;
    poly.reserve(l.size());
    for (const auto& q : l) poly.emplace_back(q.x(), q.y(), 0);
    const auto px = cam.ProjectPolygon(poly);
    if (!px.empty()) FillPolygon(img, px, palette::kMarking);
  }
}

}  // namespace

ChaseCamera::ChaseCamera(double x, double y, double yaw, const ChaseOptions& o, const cv::Size& size)
    : near_m_(o.near_m) {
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

Vector3d ChaseCamera::ToCamera(const Vector3d& p) const {
  const Vector3d d = p - c_;
  return {d.dot(r_), d.dot(u_), d.dot(f_)};
}

Vector2d ChaseCamera::Project(const Vector3d& pc) const {
  return {cx_ + fpx_ * pc.x() / pc.z(), cy_ - fpx_ * pc.y() / pc.z()};
}

std::vector<Vector2d> ChaseCamera::ProjectPolygon(const std::vector<Vector3d>& world) const {
  std::vector<Vector3d> in;
  in.reserve(world.size());
  for (const auto& p : world) in.push_back(ToCamera(p));
  std::vector<Vector3d> out;
  const double near = near_m_;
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

bool ChaseCamera::ProjectSegment(const Vector3d& a, const Vector3d& b, Vector2d* pa, Vector2d* pb) const {
  Vector3d ca = ToCamera(a), cb = ToCamera(b);
  if (ca.z() < near_m_ && cb.z() < near_m_) return false;
  if (ca.z() < near_m_) ca = ca + (cb - ca) * ((near_m_ - ca.z()) / (cb.z() - ca.z()));
  if (cb.z() < near_m_) cb = cb + (ca - cb) * ((near_m_ - cb.z()) / (ca.z() - cb.z()));
  *pa = Project(ca);
  *pb = Project(cb);
  return true;
}

void DrawStreetBox(cv::Mat& img, const ChaseCamera& cam, const StreetBox& b) {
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

void DrawStreetBoxWire(cv::Mat& img, const ChaseCamera& cam, const StreetBox& b, const cv::Scalar& color,
                       int thickness) {
  const Vector2d e(std::cos(b.yaw), std::sin(b.yaw)), l(-e.y(), e.x());
  const Vector2d c(b.x, b.y);
  const double a = 0.5 * b.length, w = 0.5 * b.width;
  const Vector2d q[4] = {c + a * e + w * l, c - a * e + w * l, c - a * e - w * l, c + a * e - w * l};
  const auto edge = [&](const Vector3d& p0, const Vector3d& p1) {
    Vector2d u0, u1;
    if (cam.ProjectSegment(p0, p1, &u0, &u1)) DrawPolyline(img, {u0, u1}, color, thickness);
  };
  for (int i = 0; i < 4; ++i) {
    const Vector2d& p0 = q[i];
    const Vector2d& p1 = q[(i + 1) % 4];
    edge({p0.x(), p0.y(), 0}, {p1.x(), p1.y(), 0});
    edge({p0.x(), p0.y(), b.height}, {p1.x(), p1.y(), b.height});
    edge({p0.x(), p0.y(), 0}, {p0.x(), p0.y(), b.height});
  }
}

std::vector<StreetBox> RoadUserBoxes(const teleop::StreetView& street) {
  std::vector<StreetBox> boxes;
  boxes.reserve(street.users.size() + 1);
  for (const auto& u : street.users) {
    const bool ped = u.kind == teleop::RoadUserKind::kPedestrian;
    boxes.push_back({u.x, u.y, u.yaw, u.length_m, u.width_m, ped ? kPedestrianHeightM : kVehicleHeightM,
                     ped ? kPedestrianColor : kUser});
  }
  return boxes;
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

void DrawChaseStreet(cv::Mat& img, const ChaseCamera& cam, const std::vector<LaneShape>& lanes,
                     const teleop::StateFrame& frame, const ChaseOptions& o, LaneMarkings markings) {
  const int hv = std::clamp(static_cast<int>(std::lround(cam.HorizonV())), 0, img.rows);
  img.setTo(kChaseGrass);
  if (hv > 0) img(cv::Rect(0, 0, img.cols, hv)).setTo(kChaseSky);
  const Vector2d eye = cam.Position();
  std::vector<const LaneShape*> visible;
  for (const auto& lane : lanes) {
    if (lane.shape.size() < 2) continue;
    if (DistanceToPolyline(lane.shape, eye) > kChaseDrawRangeM)
      continue;  // segments: long lanes have few points
    std::vector<Vector2d> left = Offset(lane.shape, 0.5 * lane.width_m);
    const std::vector<Vector2d> right = Offset(lane.shape, -0.5 * lane.width_m);
    left.insert(left.end(), right.rbegin(), right.rend());
    std::vector<Vector3d> poly;
    for (const auto& p : left) poly.emplace_back(p.x(), p.y(), 0);
    const auto px = cam.ProjectPolygon(poly);
    if (px.empty()) continue;
    FillPolygon(img, px, palette::kAsphalt);
    if (markings == LaneMarkings::kOutline && !lane.internal)
      DrawPolygonOutline(img, px, palette::kMarking, 1);
    visible.push_back(&lane);
  }
  if (markings == LaneMarkings::kToScale) {
    const auto index_range = LaneIndexRanges(visible);
    for (const LaneShape* lane : visible) {
      if (lane->internal) continue;
      int lo = lane->index, hi = lane->index;
      if (auto it = index_range.find(lane->edge_id); !lane->edge_id.empty() && it != index_range.end()) {
        std::tie(lo, hi) = it->second;
      }
      if (lane->index == lo) DrawGroundMarking(img, cam, Offset(lane->shape, -0.5 * lane->width_m), false);
      DrawGroundMarking(img, cam, Offset(lane->shape, 0.5 * lane->width_m), lane->index != hi);
    }
  }
  std::vector<StreetBox> boxes = RoadUserBoxes(frame.street);
  const Vector2d e(std::cos(frame.yaw), std::sin(frame.yaw));
  boxes.push_back({frame.x + o.cg_to_centre_m * e.x(), frame.y + o.cg_to_centre_m * e.y(), frame.yaw,
                   o.ego_length_m, o.ego_width_m, kVehicleHeightM, ModeColor(o.mode)});
  std::erase_if(boxes,
                [&](const StreetBox& b) { return (Vector2d(b.x, b.y) - eye).norm() > kChaseDrawRangeM; });
  std::sort(boxes.begin(), boxes.end(), [&](const StreetBox& a, const StreetBox& b) {
    return (Vector2d(a.x, a.y) - eye).squaredNorm() > (Vector2d(b.x, b.y) - eye).squaredNorm();
  });
  for (const auto& b : boxes) DrawStreetBox(img, cam, b);
}

void DrawSignalBadge(cv::Mat& img, const teleop::StreetView& street) {
  const cv::Point dot(img.cols - 34, 34);
  if (street.signal) {
    cv::circle(img, dot, 16, SignalColor(street.signal->state), cv::FILLED, cv::LINE_AA);
    cv::circle(img, dot, 16, palette::kText, 2, cv::LINE_AA);
    DrawText(img, "signal " + FormatNumber(street.signal->distance_m, 0) + " m", {dot.x - 24, dot.y},
             text::kSmall, HAlign::kRight, VAlign::kMiddle, &palette::kWhite, 3);
  } else {
    DrawText(img, "no signal ahead", {img.cols - 12, dot.y}, text::kSmall, HAlign::kRight, VAlign::kMiddle,
             &palette::kWhite, 3);
  }
}

}  // namespace teleopsim::render
