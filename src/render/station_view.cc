#include "src/render/station_view.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "common/units.h"
#include "src/render/canvas.h"
#include "src/render/chase_camera.h"
#include "src/render/lanes.h"
#include "src/render/style.h"

namespace teleopsim::render {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;
using Polyline = std::vector<Vector2d>;

const cv::Scalar kPanel{28, 28, 28};
constexpr double kPanelAlpha = 0.74;
const cv::Scalar kHudText{245, 245, 245};
const cv::Scalar kHudMuted{175, 175, 175};
const cv::Scalar kTrack{78, 78, 78};
const cv::Scalar kThrottle{80, 185, 60};
const cv::Scalar kBrake{60, 60, 225};
const cv::Scalar kNoFrame{48, 48, 48};
const cv::Scalar kBannerFill{30, 30, 190};
constexpr int kHudHeight = kHudHeightPx, kMargin = 16;

TextStyle Style(double scale, int thickness, const cv::Scalar& color) { return {scale, thickness, color}; }
const TextStyle kHudLabel = Style(0.55, 1, kHudMuted);
const TextStyle kHudSmall = Style(0.6, 1, kHudText);
const TextStyle kHudBig = Style(1.35, 2, kHudText);

cv::Scalar Lighter(const cv::Scalar& c, double w) { return c * (1 - w) + palette::kWhite * w; }

// The four corners of a rectangle (centre, heading, length along it, width across it).
Polyline Corners(double x, double y, double yaw, double length, double width) {
  const Vector2d e(std::cos(yaw), std::sin(yaw)), l(-e.y(), e.x()), c(x, y);
  const double a = 0.5 * length, w = 0.5 * width;
  return {c + a * e + w * l, c - a * e + w * l, c - a * e - w * l, c + a * e - w * l};
}

Vector2d EgoCentre(const teleop::StateFrame& f, const StationViewOptions& o) {
  return {f.x + o.cg_to_centre_m * std::cos(f.yaw), f.y + o.cg_to_centre_m * std::sin(f.yaw)};
}

ChaseOptions ChaseFor(const StationViewOptions& o) {
  ChaseOptions c;
  c.half_width_px = o.width_px;
  c.height_px = o.height_px;
  c.ego_length_m = o.ego_length_m;
  c.ego_width_m = o.ego_width_m;
  c.cg_to_centre_m = o.cg_to_centre_m;
  c.mode = o.mode;
  return c;
}

// 1, 2 or 5 x 10^k metres, the one whose length in pixels is closest to target_px.
double NiceLength(double m_per_px, double target_px) {
  const double want = target_px * m_per_px;
  const double p = std::pow(10.0, std::floor(std::log10(want)));
  double best = p;
  for (double f : {1.0, 2.0, 5.0, 10.0}) {
    if (std::abs(f * p - want) < std::abs(best - want)) best = f * p;
  }
  return best;
}

// ---- bird's-eye -------------------------------------------------------------------------

class BirdsEye {
 public:
  BirdsEye(const teleop::StateFrame& f, const StationViewOptions& o) : f_(f), o_(o) {}
  Vector2d operator()(const Vector2d& p) const { return BirdsEyePixel(f_.x, f_.y, f_.yaw, p, o_); }
  Polyline Map(const Polyline& world) const {
    Polyline out;
    out.reserve(world.size());
    for (const auto& p : world) out.push_back((*this)(p));
    return out;
  }
  double PxPerM() const { return 1.0 / o_.birdseye_m_per_px; }
  // The world radius around the CG that the image can show.
  double RadiusM() const {
    const double w = o_.width_px, h = LayoutStationView(o_).view.height;
    const double row = kBirdsEyeEgoRow * h;
    return std::hypot(0.5 * w, std::max(row, h - row)) * o_.birdseye_m_per_px;
  }

 private:
  const teleop::StateFrame& f_;
  const StationViewOptions& o_;
};

void DrawDashedLoop(cv::Mat& img, Polyline px, const cv::Scalar& color, int thickness) {
  if (px.empty()) return;
  px.push_back(px.front());
  DrawDashedPolyline(img, px, color, thickness, 7, 5);
}

void DrawBirdsEyeStreet(cv::Mat& img, const std::vector<LaneShape>& lanes, const teleop::StateFrame& f,
                        const StationViewOptions& o) {
  const BirdsEye to_px(f, o);
  img.setTo(kChaseGrass);
  const double r = to_px.RadiusM();
  std::vector<const LaneShape*> visible;
  for (const auto& lane : lanes) {
    if (lane.shape.size() < 2) continue;
    Vector2d lo = lane.shape.front(), hi = lo;
    for (const auto& p : lane.shape) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const double pad = r + lane.width_m;
    if (f.x < lo.x() - pad || f.x > hi.x() + pad || f.y < lo.y() - pad || f.y > hi.y() + pad) continue;
    visible.push_back(&lane);
  }
  DrawLanesTopDown(img, visible, to_px, to_px.PxPerM(), 10.0);
  for (const auto& u : f.street.users) {
    const bool ped = u.kind == teleop::RoadUserKind::kPedestrian;
    const cv::Scalar c = ped ? kPedestrianColor : palette::kTraffic;
    const Polyline px = to_px.Map(Corners(u.x, u.y, u.yaw, u.length_m, u.width_m));
    FillPolygon(img, px, c);
    DrawPolygonOutline(img, px, c * 0.55, 1);
    // The front: a darker band over its first fifth, so headings read at a glance.
    if (!ped) {
      const Vector2d e(std::cos(u.yaw), std::sin(u.yaw));
      const Vector2d front(u.x + 0.4 * u.length_m * e.x(), u.y + 0.4 * u.length_m * e.y());
      FillPolygon(img, to_px.Map(Corners(front.x(), front.y(), u.yaw, 0.2 * u.length_m, u.width_m * 0.9)),
                  c * 0.7);
    }
  }
}

// The ego rectangle: filled in the mode's colour, outlined, a windscreen band towards its front.
void DrawBirdsEyeEgo(cv::Mat& img, const BirdsEye& to_px, const teleop::StateFrame& f,
                     const StationViewOptions& o) {
  const cv::Scalar c = ModeColor(o.mode);
  const Vector2d centre = EgoCentre(f, o);
  const Polyline px = to_px.Map(Corners(centre.x(), centre.y(), f.yaw, o.ego_length_m, o.ego_width_m));
  FillPolygon(img, px, c);
  DrawPolygonOutline(img, px, palette::kWhite, 2);
  const Vector2d e(std::cos(f.yaw), std::sin(f.yaw));
  const Vector2d ws = centre + 0.22 * o.ego_length_m * e;
  FillPolygon(img, to_px.Map(Corners(ws.x(), ws.y(), f.yaw, 0.14 * o.ego_length_m, 0.8 * o.ego_width_m)),
              Lighter(c, 0.55));
}

// The predicted ego as a translucent ghost with a solid outline, its road users dashed.
void DrawBirdsEyePrediction(cv::Mat& img, const BirdsEye& to_px, const teleop::StateFrame& p,
                            const StationViewOptions& o) {
  const cv::Scalar c = ModeColor(o.mode);
  for (const auto& u : p.street.users) {
    DrawDashedLoop(img, to_px.Map(Corners(u.x, u.y, u.yaw, u.length_m, u.width_m)), palette::kWhite, 2);
  }
  const Vector2d centre = EgoCentre(p, o);
  const Polyline px = to_px.Map(Corners(centre.x(), centre.y(), p.yaw, o.ego_length_m, o.ego_width_m));
  FillPolygonsBlended(img, {px}, {c}, kGhostAlpha);
  DrawPolygonOutline(img, px, Lighter(c, 0.6), 2);
}

void DrawBirdsEyeTarget(cv::Mat& img, const BirdsEye& to_px, const teleop::PoseCommand& t,
                        const StationViewOptions& o) {
  const cv::Scalar c = ModeColor(o.mode);
  const Vector2d at = to_px({t.x, t.y});
  const double rpx = std::max(6.0, 0.9 * to_px.PxPerM());
  const Vector2d tip = to_px(Vector2d(t.x, t.y) + 3.5 * Vector2d(std::cos(t.yaw), std::sin(t.yaw)));
  cv::circle(img, ToFixed(at), static_cast<int>(std::lround(rpx * (1 << kShift))), palette::kWhite, 5,
             cv::LINE_AA, kShift);
  cv::circle(img, ToFixed(at), static_cast<int>(std::lround(rpx * (1 << kShift))), c, 3, cv::LINE_AA, kShift);
  cv::arrowedLine(img, ToFixed(at), ToFixed(tip), c, 3, cv::LINE_AA, kShift, 0.3);
}

void DrawScaleBar(cv::Mat& img, const StationViewOptions& o, double yaw, int bottom) {
  const double len_m = NiceLength(o.birdseye_m_per_px, 110);
  const int len_px = static_cast<int>(std::lround(len_m / o.birdseye_m_per_px));
  const cv::Rect box(kMargin, bottom - 46, len_px + 96, 38);
  FillRectBlended(img, box, kPanel, kPanelAlpha);
  const int y = box.y + 26, x0 = box.x + 10;
  cv::rectangle(img, cv::Rect(x0, y - 4, len_px, 6), palette::kWhite, cv::FILLED);
  cv::line(img, {x0, y - 10}, {x0, y + 2}, palette::kWhite, 2);
  cv::line(img, {x0 + len_px, y - 10}, {x0 + len_px, y + 2}, palette::kWhite, 2);
  DrawText(img, FormatNumber(len_m, len_m < 1 ? 1 : 0) + " m", {x0 + len_px / 2, y - 8}, kHudSmall,
           HAlign::kCenter, VAlign::kBottom);
  // North: world (0, 1) is (sin yaw, cos yaw) in the ego frame (ahead, left), so on the
  // image (right, down) it points along (-cos yaw, -sin yaw).
  const Vector2d c(box.br().x - 40, box.y + box.height / 2);
  const Vector2d n(-std::cos(yaw), -std::sin(yaw));
  cv::arrowedLine(img, ToFixed(c - 11 * n), ToFixed(c + 11 * n), palette::kWhite, 2, cv::LINE_AA, kShift,
                  0.4);
  DrawText(img, "N", {static_cast<int>(c.x()) + 14, static_cast<int>(c.y())}, kHudSmall, HAlign::kLeft,
           VAlign::kMiddle);
}

// ---- chase ------------------------------------------------------------------------------

StreetBox EgoBox(const teleop::StateFrame& f, const StationViewOptions& o, const cv::Scalar& c) {
  const Vector2d centre = EgoCentre(f, o);
  return {centre.x(), centre.y(), f.yaw, o.ego_length_m, o.ego_width_m, kVehicleHeightM, c};
}

void DrawChasePrediction(cv::Mat& img, const ChaseCamera& cam, const teleop::StateFrame& p,
                         const StationViewOptions& o) {
  for (const auto& b : RoadUserBoxes(p.street)) {
    if ((Vector2d(b.x, b.y) - cam.Position()).norm() > kChaseDrawRangeM) continue;
    DrawStreetBoxWire(img, cam, b, palette::kWhite, 2);
  }
  cv::Mat layer = img.clone();
  const StreetBox ghost = EgoBox(p, o, ModeColor(o.mode));
  DrawStreetBox(layer, cam, ghost);
  cv::addWeighted(layer, kGhostAlpha, img, 1 - kGhostAlpha, 0, img);
  DrawStreetBoxWire(img, cam, ghost, Lighter(ModeColor(o.mode), 0.6), 2);
}

void DrawChaseTarget(cv::Mat& img, const ChaseCamera& cam, const teleop::PoseCommand& t,
                     const StationViewOptions& o) {
  const cv::Scalar c = ModeColor(o.mode);
  std::vector<Vector3d> ring;
  for (int i = 0; i < 32; ++i) {
    const double a = 2 * std::numbers::pi * i / 32;
    ring.emplace_back(t.x + 0.9 * std::cos(a), t.y + 0.9 * std::sin(a), 0.02);
  }
  const auto px = cam.ProjectPolygon(ring);
  if (!px.empty()) {
    DrawPolygonOutline(img, px, palette::kWhite, 5);
    DrawPolygonOutline(img, px, c, 3);
  }
  Vector2d a, b;
  const Vector3d from(t.x, t.y, 0.02), to(t.x + 3.5 * std::cos(t.yaw), t.y + 3.5 * std::sin(t.yaw), 0.02);
  if (cam.ProjectSegment(from, to, &a, &b))
    cv::arrowedLine(img, ToFixed(a), ToFixed(b), c, 3, cv::LINE_AA, kShift, 0.3);
}

// ---- HUD --------------------------------------------------------------------------------

void Panel(cv::Mat& img, const cv::Rect& r) { FillRectBlended(img, r, kPanel, kPanelAlpha); }

// A HUD number: digits kBigCapPx tall from `top_left`; returns the digits' box.
constexpr int kBigCapPx = 30;
cv::Rect BigNumber(cv::Mat& img, const std::string& s, const cv::Point& top_left, const cv::Scalar& color) {
  int baseline = 0;
  const cv::Size sz =
      cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, kHudBig.scale, kHudBig.thickness, &baseline);
  cv::putText(img, s, {top_left.x, top_left.y + kBigCapPx}, cv::FONT_HERSHEY_SIMPLEX, kHudBig.scale, color,
              kHudBig.thickness, cv::LINE_AA);
  return {top_left.x, top_left.y, sz.width, kBigCapPx};
}

// A track with a fill from its centre to value (in [-1, 1], + drawn to the left).
void CentredBar(cv::Mat& img, const cv::Rect& r, double value, const cv::Scalar& fill) {
  cv::rectangle(img, r, kTrack, cv::FILLED);
  const int mid = r.x + r.width / 2;
  const int end = mid - static_cast<int>(std::lround(std::clamp(value, -1.0, 1.0) * 0.5 * r.width));
  if (end != mid)
    cv::rectangle(img, cv::Rect(cv::Point(std::min(mid, end), r.y), cv::Point(std::max(mid, end), r.br().y)),
                  fill, cv::FILLED);
  cv::line(img, {mid, r.y - 4}, {mid, r.br().y + 3}, kHudText, 1);
}

void VerticalBar(cv::Mat& img, const cv::Rect& r, double value, const cv::Scalar& fill,
                 const std::string& label) {
  cv::rectangle(img, r, kTrack, cv::FILLED);
  const int h = static_cast<int>(std::lround(std::clamp(value, 0.0, 1.0) * r.height));
  if (h > 0) cv::rectangle(img, cv::Rect(r.x, r.br().y - h, r.width, h), fill, cv::FILLED);
  DrawText(img, label, {r.x + r.width / 2, r.br().y + 6}, kHudLabel, HAlign::kCenter, VAlign::kTop);
}

std::string LeftRight(double v, const std::string& text) {
  if (std::abs(v) < 1e-9) return text;
  return (v > 0 ? "L " : "R ") + text;
}

void DrawHud(cv::Mat& img, const StationViewLayout& L, const teleop::StationDisplay& d, SimTime now,
             const StationViewOptions& o) {
  cv::rectangle(img, L.hud, kPanel, cv::FILLED);
  cv::rectangle(img, cv::Rect(L.hud.x, L.hud.y, L.hud.width, 3), ModeColor(o.mode), cv::FILLED);
  const int top = L.hud.y;
  // Delay.
  DrawText(img, "FRAME AGE", {L.delay_bar.x, top + 12}, kHudLabel, HAlign::kLeft, VAlign::kTop);
  cv::rectangle(img, L.delay_bar, kTrack, cv::FILLED);
  if (d.latest) {
    const double age_ms = 1e-3 * static_cast<double>(now - d.latest->capture_time);
    const double down_ms = 1e-3 * static_cast<double>(d.latest_received - d.latest->capture_time);
    const cv::Scalar c = DelayColor(age_ms);
    const cv::Rect num = BigNumber(img, FormatNumber(age_ms, 0), {L.delay_bar.x, top + 30}, c);
    DrawText(img, "ms", {num.br().x + 8, num.y + kBigCapPx}, kHudSmall, HAlign::kLeft, VAlign::kBottom,
             nullptr, 0);
    const int fill =
        static_cast<int>(std::lround(std::clamp(age_ms / kDelayBarFullMs, 0.0, 1.0) * L.delay_bar.width));
    if (fill > 0)
      cv::rectangle(img, cv::Rect(L.delay_bar.x, L.delay_bar.y, fill, L.delay_bar.height), c, cv::FILLED);
    DrawText(img,
             "down " + FormatNumber(down_ms, 0) + " ms at receipt   up " +
                 FormatNumber(d.uplink_nominal_ms, 0) + " ms",
             {L.delay_bar.x, L.delay_bar.br().y + 8}, kHudLabel, HAlign::kLeft, VAlign::kTop);
  } else {
    BigNumber(img, "--", {L.delay_bar.x, top + 30}, kHudText);
    DrawText(img, "no frame yet   up " + FormatNumber(d.uplink_nominal_ms, 0) + " ms",
             {L.delay_bar.x, L.delay_bar.br().y + 8}, kHudLabel, HAlign::kLeft, VAlign::kTop);
  }
  for (double ms : {kDelayGreenMs, kDelayAmberMs}) {
    const int x = L.delay_bar.x + static_cast<int>(std::lround(ms / kDelayBarFullMs * L.delay_bar.width));
    cv::line(img, {x, L.delay_bar.y - 3}, {x, L.delay_bar.br().y + 2}, kHudText, 1);
  }
  DrawText(img, FormatNumber(kDelayBarFullMs, 0),
           {L.delay_bar.br().x + 6, L.delay_bar.y + L.delay_bar.height / 2}, kHudLabel, HAlign::kLeft,
           VAlign::kMiddle);
  // Speed.
  const int sx = L.delay_bar.br().x + 58;
  DrawText(img, "SPEED", {sx, top + 12}, kHudLabel, HAlign::kLeft, VAlign::kTop);
  const cv::Rect num =
      BigNumber(img, d.latest ? FormatNumber(MpsToKmh(d.latest->speed), 0) : "--", {sx, top + 30}, kHudText);
  DrawText(img, "km/h", {num.br().x + 8, num.y + kBigCapPx}, kHudSmall, HAlign::kLeft, VAlign::kBottom,
           nullptr, 0);
  DrawText(img, "cmd " + FormatNumber(MpsToKmh(d.speed_cmd_mps), 0) + " km/h", {sx, L.delay_bar.br().y + 8},
           kHudLabel, HAlign::kLeft, VAlign::kTop);
  // Steer.
  const cv::Rect& si = L.steer_input;
  const cv::Rect& sw = L.steer_wheel;
  DrawText(img, "STEER input", {si.x, top + 12}, kHudLabel, HAlign::kLeft, VAlign::kTop);
  DrawText(img, LeftRight(d.input.steer, FormatNumber(100 * std::abs(d.input.steer), 0) + " %"),
           {si.br().x, top + 12}, kHudSmall, HAlign::kRight, VAlign::kTop);
  CentredBar(img, si, d.input.steer, Lighter(ModeColor(o.mode), 0.35));
  const double cmd_deg = RadToDeg(d.steer_cmd_rad);
  // The road-wheel row spans the car's steer limit (kSteerGaugeDeg when the display has none).
  const double gauge_deg = d.steer_max_rad > 0 ? RadToDeg(d.steer_max_rad) : kSteerGaugeDeg;
  DrawText(img, "wheel cmd", {sw.x, sw.y - 20}, kHudLabel, HAlign::kLeft, VAlign::kTop);
  DrawText(img, LeftRight(cmd_deg, FormatNumber(std::abs(cmd_deg), 1) + " deg"), {sw.br().x, sw.y - 20},
           kHudSmall, HAlign::kRight, VAlign::kTop);
  CentredBar(img, sw, cmd_deg / gauge_deg, Lighter(ModeColor(o.mode), 0.35));
  if (d.latest) {  // the car's road-wheel angle as the frame shows it
    const int mid = sw.x + sw.width / 2;
    const int x = mid - static_cast<int>(std::lround(
                            std::clamp(RadToDeg(d.latest->steer) / gauge_deg, -1.0, 1.0) * 0.5 * sw.width));
    const std::vector<cv::Point> tri = {{x, sw.br().y + 1}, {x - 6, sw.br().y + 10}, {x + 6, sw.br().y + 10}};
    cv::fillConvexPoly(img, tri, kHudText, cv::LINE_AA);
    DrawText(img, "car", {x + 9, sw.br().y + 3}, kHudLabel, HAlign::kLeft, VAlign::kTop);
  }
  // Pedals.
  VerticalBar(img, L.throttle, d.input.throttle, kThrottle, "THR");
  VerticalBar(img, L.brake, d.input.brake, kBrake, "BRK");
}

// Top left: mode, device, camera and display rate.
void DrawCaption(cv::Mat& img, const teleop::StationDisplay& d, const StationViewOptions& o) {
  const std::string mode = o.mode.empty() ? std::string("station") : ModeLabel(o.mode);
  std::string cam = o.camera == StationCamera::kChase
                        ? std::string("chase camera")
                        : "bird's-eye " + FormatNumber(o.birdseye_m_per_px, 2) + " m/px";
  if (o.display_fps > 0) cam += "   " + FormatNumber(o.display_fps, 0) + " fps";
  const std::string device = "device: " + (d.input.device.empty() ? std::string("none") : d.input.device);
  const TextStyle title = Style(0.75, 2, kHudText);
  const int w = std::max({TextSize(mode, title).width, TextSize(device, kHudSmall).width + 130,
                          TextSize(cam, kHudLabel).width}) +
                24;
  Panel(img, cv::Rect(kMargin, kMargin, w, 86));
  DrawText(img, mode, {kMargin + 12, kMargin + 10}, title, HAlign::kLeft, VAlign::kTop, nullptr, 0);
  const cv::Rect dev =
      DrawText(img, device, {kMargin + 12, kMargin + 40}, kHudSmall, HAlign::kLeft, VAlign::kTop, nullptr, 0);
  if (!d.input.connected) {
    DrawText(img, "UNPLUGGED", {dev.br().x + 10, kMargin + 40}, Style(0.6, 2, kBrake), HAlign::kLeft,
             VAlign::kTop, nullptr, 0);
  }
  DrawText(img, cam, {kMargin + 12, kMargin + 64}, kHudLabel, HAlign::kLeft, VAlign::kTop, nullptr, 0);
}

// Top right: the frame's signal and yield junction.
void DrawStreetBadge(cv::Mat& img, const teleop::StreetView& s) {
  const std::string sig =
      s.signal ? "signal " + FormatNumber(s.signal->distance_m, 0) + " m" : "no signal ahead";
  std::string yield;
  if (s.yield) {
    const std::size_t n = s.yield->foes.size();
    yield = "yield " + FormatNumber(s.yield->distance_m, 0) + " m, " + std::to_string(n) +
            (n == 1 ? " foe" : " foes");
  }
  const TextStyle st = Style(0.7, 2, kHudText);
  const int w =
      std::max(TextSize(sig, st).width + 56, yield.empty() ? 0 : TextSize(yield, kHudSmall).width + 24);
  const int h = yield.empty() ? 52 : 80;
  const cv::Rect box(img.cols - kMargin - w, kMargin, w, h);
  Panel(img, box);
  const cv::Point dot(box.x + 26, box.y + 26);
  if (s.signal) {
    cv::circle(img, dot, 15, SignalColor(s.signal->state), cv::FILLED, cv::LINE_AA);
  } else {
    cv::circle(img, dot, 15, kTrack, cv::FILLED, cv::LINE_AA);
  }
  cv::circle(img, dot, 15, kHudText, 2, cv::LINE_AA);
  DrawText(img, sig, {dot.x + 24, dot.y}, st, HAlign::kLeft, VAlign::kMiddle, nullptr, 0);
  if (!yield.empty()) {
    DrawText(img, yield, {box.x + 12, box.y + 54}, kHudSmall, HAlign::kLeft, VAlign::kTop, nullptr, 0);
  }
}

void DrawBanner(cv::Mat& img, const std::string& banner, int view_bottom) {
  TextStyle st = Style(1.2, 3, palette::kWhite);
  const int max_w = img.cols - 2 * kMargin - 40;
  std::vector<std::string> lines = {banner};
  if (TextSize(banner, st).width > max_w) {  // two lines at " - ", then smaller if still too wide
    if (const auto cut = banner.find(" - "); cut != std::string::npos)
      lines = {banner.substr(0, cut), banner.substr(cut + 3)};
  }
  for (const auto& l : lines) {
    while (TextSize(l, st).width > max_w && st.scale > 0.5) st.scale -= 0.05;
  }
  const int line_h = TextSize("Ag", st).height + 14;
  const int h = line_h * static_cast<int>(lines.size()) + 36;
  const cv::Rect band(0, view_bottom / 2 - h / 2, img.cols, h);
  FillRectBlended(img, band, kBannerFill, 0.86);
  cv::rectangle(img, cv::Rect(0, band.y, img.cols, 4), palette::kWhite, cv::FILLED);
  cv::rectangle(img, cv::Rect(0, band.br().y - 4, img.cols, 4), palette::kWhite, cv::FILLED);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    DrawText(img, lines[i], {img.cols / 2, band.y + 18 + line_h * static_cast<int>(i) + line_h / 2}, st,
             HAlign::kCenter, VAlign::kMiddle, nullptr, 0);
  }
}

}  // namespace

cv::Scalar DelayColor(double age_ms) {
  if (age_ms < kDelayGreenMs) return {70, 190, 60};
  if (age_ms < kDelayAmberMs) return {0, 185, 255};
  return {50, 50, 235};
}

StationViewLayout LayoutStationView(const StationViewOptions& o) {
  StationViewLayout L;
  L.hud = cv::Rect(0, o.height_px - kHudHeight, o.width_px, kHudHeight);
  L.view = cv::Rect(0, 0, o.width_px, std::max(1, o.height_px - kHudHeight));
  const int top = L.hud.y;
  L.delay_bar = cv::Rect(kMargin + 4, top + 66, 300, 16);
  const int steer_x = L.delay_bar.br().x + 250;
  const int pedals_w = 2 * 24 + 14;
  const int steer_w = std::max(120, o.width_px - steer_x - pedals_w - 2 * kMargin - 24);
  L.steer_input = cv::Rect(steer_x, top + 34, steer_w, 12);
  L.steer_wheel = cv::Rect(steer_x, top + 80, steer_w, 12);
  const int px = o.width_px - kMargin - 4 - pedals_w;
  L.throttle = cv::Rect(px, top + 16, 24, 80);
  L.brake = cv::Rect(px + 38, top + 16, 24, 80);
  return L;
}

Vector2d BirdsEyePixel(double x, double y, double yaw, const Vector2d& p, const StationViewOptions& o) {
  const double dx = p.x() - x, dy = p.y() - y;
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double xe = c * dx + s * dy, ye = -s * dx + c * dy;
  const cv::Rect view = LayoutStationView(o).view;
  return {view.x + 0.5 * view.width - ye / o.birdseye_m_per_px,
          view.y + kBirdsEyeEgoRow * view.height - xe / o.birdseye_m_per_px};
}

cv::Mat DrawStationView(const std::vector<LaneShape>& lanes, const teleop::StationDisplay& d, SimTime now,
                        const StationViewOptions& o) {
  cv::Mat img(o.height_px, o.width_px, CV_8UC3, kNoFrame);
  const StationViewLayout L = LayoutStationView(o);
  cv::Mat view = img(L.view);
  if (d.latest) {
    const teleop::StateFrame& f = *d.latest;
    if (o.camera == StationCamera::kBirdsEye) {
      const BirdsEye to_px(f, o);
      DrawBirdsEyeStreet(view, lanes, f, o);
      if (d.target) DrawBirdsEyeTarget(view, to_px, *d.target, o);
      DrawBirdsEyeEgo(view, to_px, f, o);
      if (d.predicted) DrawBirdsEyePrediction(view, to_px, *d.predicted, o);
      DrawScaleBar(view, o, f.yaw, L.view.height);
    } else {
      const ChaseOptions co = ChaseFor(o);
      const ChaseCamera cam(f.x, f.y, f.yaw, co, view.size());
      DrawChaseStreet(view, cam, lanes, f, co, LaneMarkings::kToScale);
      if (d.target) DrawChaseTarget(view, cam, *d.target, o);
      if (d.predicted) DrawChasePrediction(view, cam, *d.predicted, o);
    }
    DrawStreetBadge(view, f.street);
  } else {
    const int mid = L.view.y + L.view.height / 2;
    DrawText(img, "no frame yet", {o.width_px / 2, mid - 14}, Style(1.3, 2, kHudText), HAlign::kCenter,
             VAlign::kMiddle, nullptr, 0);
    DrawText(img, "waiting for the first frame from the car", {o.width_px / 2, mid + 30}, kHudSmall,
             HAlign::kCenter, VAlign::kMiddle, nullptr, 0);
  }
  DrawCaption(view, d, o);
  DrawHud(img, L, d, now, o);
  if (!o.banner.empty()) DrawBanner(img, o.banner, L.view.y + L.view.height);
  return img;
}

}  // namespace teleopsim::render
