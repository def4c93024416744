#include "src/render/canvas.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/errors.h"

namespace teleopsim::render {
namespace {

constexpr double kFixedScale = 1 << kShift;
// Far outside any image but well inside int range once multiplied by kFixedScale; OpenCV
// clips lines to the image itself.
constexpr double kCoordLimitPx = 1.0e6;

std::vector<cv::Point> ToFixedDecimated(const std::vector<Eigen::Vector2d>& uv) {
  std::vector<cv::Point> out;
  out.reserve(uv.size());
  constexpr double kMinStepPx2 = 0.25;  // (0.5 px)^2
  Eigen::Vector2d last(std::numeric_limits<double>::quiet_NaN(), 0);
  for (std::size_t i = 0; i < uv.size(); ++i) {
    const Eigen::Vector2d& p = uv[i];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) continue;
    const bool is_last = (i + 1 == uv.size());
    if (!out.empty() && !is_last && (p - last).squaredNorm() < kMinStepPx2) continue;
    out.push_back(ToFixed(p));
    last = p;
  }
  return out;
}

}  // namespace

cv::Point ToFixed(const Eigen::Vector2d& uv) {
  const double u = std::clamp(uv.x(), -kCoordLimitPx, kCoordLimitPx);
  const double v = std::clamp(uv.y(), -kCoordLimitPx, kCoordLimitPx);
  return {static_cast<int>(std::lround(u * kFixedScale)), static_cast<int>(std::lround(v * kFixedScale))};
}

void DrawPolyline(cv::Mat& img, const std::vector<Eigen::Vector2d>& uv, const cv::Scalar& color,
                  int thickness) {
  const std::vector<cv::Point> pts = ToFixedDecimated(uv);
  if (pts.size() < 2) return;
  cv::polylines(img, pts, false, color, thickness, cv::LINE_AA, kShift);
}

void DrawDashedPolyline(cv::Mat& img, const std::vector<Eigen::Vector2d>& uv, const cv::Scalar& color,
                        int thickness, double on_px, double off_px) {
  if (uv.size() < 2 || on_px <= 0) return;
  const double period = on_px + std::max(off_px, 0.0);
  std::vector<std::vector<cv::Point>> dashes;
  std::vector<Eigen::Vector2d> current;
  double phase = 0;  // arc length within the current period [px]
  auto flush = [&] {
    if (current.size() >= 2) {
      std::vector<cv::Point> d;
      d.reserve(current.size());
      for (const auto& p : current) d.push_back(ToFixed(p));
      dashes.push_back(std::move(d));
    }
    current.clear();
  };
  for (std::size_t i = 0; i + 1 < uv.size(); ++i) {
    const Eigen::Vector2d a = uv[i], b = uv[i + 1];
    if (!a.allFinite() || !b.allFinite()) {
      flush();
      continue;
    }
    const double len = (b - a).norm();
    double t = 0;  // distance covered along this segment
    while (t < len) {
      const bool on = phase < on_px;
      const double to_switch = (on ? on_px : period) - phase;
      const double step = std::min(to_switch, len - t);
      if (on) {
        if (current.empty()) current.push_back(a + (b - a) * (t / len));
        current.push_back(a + (b - a) * ((t + step) / len));
      }
      t += step;
      phase += step;
      if (phase >= on_px && on) flush();
      if (phase >= period) phase -= period;
    }
  }
  flush();
  if (!dashes.empty()) cv::polylines(img, dashes, false, color, thickness, cv::LINE_AA, kShift);
}

void FillPolygon(cv::Mat& img, const std::vector<Eigen::Vector2d>& uv, const cv::Scalar& color) {
  std::vector<cv::Point> pts;
  pts.reserve(uv.size());
  for (const auto& p : uv) {
    if (p.allFinite()) pts.push_back(ToFixed(p));
  }
  if (pts.size() < 3) return;
  const cv::Point* data[] = {pts.data()};
  const int n[] = {static_cast<int>(pts.size())};
  cv::fillPoly(img, data, n, 1, color, cv::LINE_AA, kShift);
}

void DrawPolygonOutline(cv::Mat& img, const std::vector<Eigen::Vector2d>& uv, const cv::Scalar& color,
                        int thickness) {
  std::vector<cv::Point> pts;
  for (const auto& p : uv) {
    if (p.allFinite()) pts.push_back(ToFixed(p));
  }
  if (pts.size() < 2) return;
  cv::polylines(img, pts, true, color, thickness, cv::LINE_AA, kShift);
}

cv::Size TextSize(const std::string& s, const TextStyle& style) {
  int baseline = 0;
  const cv::Size sz = cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, style.scale, style.thickness, &baseline);
  return {sz.width, sz.height + baseline};
}

cv::Rect DrawText(cv::Mat& img, const std::string& s, const cv::Point& anchor, const TextStyle& style,
                  HAlign h, VAlign v, const cv::Scalar* box_fill, int pad_px) {
  int baseline = 0;
  const cv::Size sz = cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, style.scale, style.thickness, &baseline);
  const int total_h = sz.height + baseline;
  int x = anchor.x;
  if (h == HAlign::kCenter) x -= sz.width / 2;
  if (h == HAlign::kRight) x -= sz.width;
  int top = anchor.y;  // top of the text box
  if (v == VAlign::kMiddle) top -= total_h / 2;
  if (v == VAlign::kBottom) top -= total_h;
  const cv::Rect box(x - pad_px, top - pad_px, sz.width + 2 * pad_px, total_h + 2 * pad_px);
  if (box_fill != nullptr) {
    cv::rectangle(img, box, *box_fill, cv::FILLED);
  }
  cv::putText(img, s, {x, top + sz.height}, cv::FONT_HERSHEY_SIMPLEX, style.scale, style.color,
              style.thickness, cv::LINE_AA);
  return box;
}

void DrawTextVertical(cv::Mat& img, const std::string& s, const cv::Point& center, const TextStyle& style) {
  int baseline = 0;
  const cv::Size sz = cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, style.scale, style.thickness, &baseline);
  const int pad = 2;
  // Coverage mask of the text, turned, then used as per-pixel alpha for the text colour, so
  // the anti-aliased edges blend with whatever is underneath.
  cv::Mat mask(sz.height + baseline + 2 * pad, sz.width + 2 * pad, CV_8UC1, cv::Scalar(0));
  cv::putText(mask, s, {pad, pad + sz.height}, cv::FONT_HERSHEY_SIMPLEX, style.scale, cv::Scalar(255),
              style.thickness, cv::LINE_AA);
  cv::Mat turned;
  cv::rotate(mask, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  const cv::Rect dst_rect(center.x - turned.cols / 2, center.y - turned.rows / 2, turned.cols, turned.rows);
  const cv::Rect clipped = dst_rect & cv::Rect(0, 0, img.cols, img.rows);
  for (int r = clipped.y; r < clipped.y + clipped.height; ++r) {
    auto* row = img.ptr<cv::Vec3b>(r);
    const auto* m = turned.ptr<std::uint8_t>(r - dst_rect.y);
    for (int c = clipped.x; c < clipped.x + clipped.width; ++c) {
      const double a = m[c - dst_rect.x] / 255.0;
      if (a <= 0) continue;
      for (int k = 0; k < 3; ++k) {
        row[c][k] = cv::saturate_cast<std::uint8_t>((1 - a) * row[c][k] + a * style.color[k]);
      }
    }
  }
}

void FillPolygonsBlended(cv::Mat& img, const std::vector<std::vector<Eigen::Vector2d>>& polygons,
                         const std::vector<cv::Scalar>& colors, double alpha) {
  double u0 = std::numeric_limits<double>::infinity(), v0 = u0, u1 = -u0, v1 = -u0;
  for (const auto& poly : polygons) {
    for (const auto& p : poly) {
      if (!p.allFinite()) continue;
      u0 = std::min(u0, p.x());
      v0 = std::min(v0, p.y());
      u1 = std::max(u1, p.x());
      v1 = std::max(v1, p.y());
    }
  }
  if (!(u0 <= u1)) return;
  const cv::Rect image(0, 0, img.cols, img.rows);
  const auto lo = [](double x) { return static_cast<int>(std::clamp(std::floor(x) - 2, -1e7, 1e7)); };
  const auto hi = [](double x) { return static_cast<int>(std::clamp(std::ceil(x) + 3, -1e7, 1e7)); };
  const cv::Rect box = cv::Rect(cv::Point(lo(u0), lo(v0)), cv::Point(hi(u1), hi(v1))) & image;
  if (box.area() == 0) return;
  cv::Mat roi = img(box);
  cv::Mat layer = roi.clone();
  const Eigen::Vector2d shift(box.x, box.y);
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    std::vector<Eigen::Vector2d> local;
    local.reserve(polygons[i].size());
    for (const auto& p : polygons[i]) local.push_back(p - shift);
    FillPolygon(layer, local, colors[std::min(i, colors.size() - 1)]);
  }
  cv::addWeighted(layer, alpha, roi, 1.0 - alpha, 0.0, roi);
}

void FillRectBlended(cv::Mat& img, const cv::Rect& rect, const cv::Scalar& color, double alpha) {
  const cv::Rect box = rect & cv::Rect(0, 0, img.cols, img.rows);
  if (box.area() == 0) return;
  cv::Mat roi = img(box);
  cv::addWeighted(cv::Mat(roi.size(), roi.type(), color), alpha, roi, 1.0 - alpha, 0.0, roi);
}

void WritePng(const cv::Mat& img, const std::string& path) {
  bool ok = false;
  std::string reason = "cannot write the PNG (does the directory exist and is it writable?)";
  try {
    ok = cv::imwrite(path, img, {cv::IMWRITE_PNG_COMPRESSION, 1});
  } catch (const cv::Exception& e) {
    reason = e.what();
  }
  if (!ok) throw InputError(path, "", reason);
}

std::string FormatNumber(double v, int decimals) {
  decimals = std::clamp(decimals, 0, 6);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  // "-0", "-0.00" -> "0", "0.00"
  if (s.size() > 1 && s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

}  // namespace teleopsim::render
