#include "src/render/stability_plot.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "src/render/canvas.h"
#include "src/render/plot.h"
#include "src/render/style.h"

namespace teleopsim::render {
namespace {

constexpr int kTitleBandPx = 56, kLegendBandPx = 40, kTopGapPx = 24, kBottomPx = 110;
constexpr int kLeftPx = 130, kRightPx = 40;

cv::Point Px(const PlotFrame& f, double x, double y) {
  return {static_cast<int>(std::lround(f.U(x))), static_cast<int>(std::lround(f.V(y)))};
}

void Triangle(cv::Mat& img, cv::Point c, bool up, const cv::Scalar& color) {
  const int s = 11;
  std::vector<cv::Point> p =
      up ? std::vector<cv::Point>{{c.x, c.y - s}, {c.x - s, c.y + s / 2}, {c.x + s, c.y + s / 2}}
         : std::vector<cv::Point>{{c.x, c.y + s}, {c.x - s, c.y - s / 2}, {c.x + s, c.y - s / 2}};
  cv::polylines(img, p, true, color, 3, cv::LINE_AA);
}

void Star(cv::Mat& img, cv::Point c, const cv::Scalar& color) {
  std::vector<cv::Point> p;
  for (int k = 0; k < 10; ++k) {
    const double r = k % 2 == 0 ? 16.0 : 6.5;
    const double a = -M_PI / 2 + k * M_PI / 5;
    p.emplace_back(static_cast<int>(std::lround(c.x + r * std::cos(a))),
                   static_cast<int>(std::lround(c.y + r * std::sin(a))));
  }
  cv::fillPoly(img, std::vector<std::vector<cv::Point>>{p}, color, cv::LINE_AA);
}

}  // namespace

cv::Mat DrawStabilityChart(const StabilityChart& ch) {
  cv::Mat img(ch.height_px, ch.width_px, CV_8UC3, palette::kWhite);
  const cv::Rect plot(kLeftPx, kTitleBandPx + kLegendBandPx + kTopGapPx, ch.width_px - kLeftPx - kRightPx,
                      ch.height_px - kTitleBandPx - kLegendBandPx - kTopGapPx - kBottomPx);
  double x_lo = 1e300, x_hi = -1e300;
  for (const auto& s : ch.series)
    for (const auto& p : s.points) {
      x_lo = std::min(x_lo, p.speed_kmh);
      x_hi = std::max(x_hi, p.speed_kmh);
    }
  if (ch.operating_speed_kmh) {
    x_lo = std::min(x_lo, *ch.operating_speed_kmh);
    x_hi = std::max(x_hi, *ch.operating_speed_kmh);
  }
  if (!(x_hi >= x_lo)) x_lo = 0, x_hi = 1;
  const double pad = std::max(1.0, 0.06 * (x_hi - x_lo));
  const Ticks xt = NiceTicks(x_lo - pad, x_hi + pad, 8);
  const Ticks yt = NiceTicks(0.0, ch.range_hi_ms * 1.04, 6);
  const PlotFrame f{plot, xt.lo, xt.hi, yt.lo, yt.hi};
  cv::rectangle(img, plot, palette::kPlotBackground, cv::FILLED);
  DrawGrid(img, f, &xt, &yt);
  DrawAxes(img, f, xt, yt, true);
  // The search range's ends, dashed.
  for (double y : {ch.range_lo_ms, ch.range_hi_ms}) {
    const int v = static_cast<int>(std::lround(f.V(y)));
    for (int u = plot.x; u < plot.br().x; u += 16)
      cv::line(img, {u, v}, {std::min(u + 8, plot.br().x - 1), v}, palette::kTextMuted, 1, cv::LINE_AA);
  }
  std::vector<LegendEntry> legend;
  for (const auto& s : ch.series) {
    const cv::Scalar color = ModeColor(s.mode);
    legend.push_back({ModeLabel(s.mode), color, false});
    std::vector<cv::Point> line;
    for (const auto& p : s.points) {
      const double y = p.kind == StabilityPoint::Kind::kFound        ? p.value_ms
                       : p.kind == StabilityPoint::Kind::kBelowRange ? ch.range_lo_ms
                                                                     : ch.range_hi_ms;
      if (p.kind == StabilityPoint::Kind::kIncomplete) continue;
      line.push_back(Px(f, p.speed_kmh, y));
    }
    if (line.size() >= 2) cv::polylines(img, line, false, color, 2, cv::LINE_AA);
    for (const auto& p : s.points) {
      switch (p.kind) {
        case StabilityPoint::Kind::kFound: {
          const cv::Point c = Px(f, p.speed_kmh, p.value_ms);
          const cv::Point a = Px(f, p.speed_kmh, p.lo_ms), b = Px(f, p.speed_kmh, p.hi_ms);
          cv::line(img, a, b, color, 3, cv::LINE_AA);
          cv::line(img, {a.x - 7, a.y}, {a.x + 7, a.y}, color, 2, cv::LINE_AA);
          cv::line(img, {b.x - 7, b.y}, {b.x + 7, b.y}, color, 2, cv::LINE_AA);
          cv::circle(img, c, 7, color, cv::FILLED, cv::LINE_AA);
          break;
        }
        case StabilityPoint::Kind::kBelowRange:
          Triangle(img, Px(f, p.speed_kmh, ch.range_lo_ms), false, color);
          break;
        case StabilityPoint::Kind::kAboveRange:
          Triangle(img, Px(f, p.speed_kmh, ch.range_hi_ms), true, color);
          break;
        case StabilityPoint::Kind::kIncomplete:
          break;
      }
    }
  }
  if (ch.operating_speed_kmh && ch.operating_delay_ms) {
    const cv::Point c = Px(f, *ch.operating_speed_kmh, *ch.operating_delay_ms);
    Star(img, c, palette::kText);
    DrawText(img, ch.operating_label, {c.x + 20, c.y}, text::kSmall, HAlign::kLeft, VAlign::kMiddle, nullptr,
             0);
  }
  DrawTextVertical(img, "critical mean downlink delay [ms]", {30, plot.y + plot.height / 2}, text::kLabel);
  DrawText(img, "speed [km/h]", {plot.x + plot.width / 2, plot.br().y + 48}, text::kLabel, HAlign::kCenter,
           VAlign::kTop, nullptr, 0);
  TextStyle muted = text::kSmall;
  muted.color = palette::kTextMuted;
  DrawText(img, ch.footnote, {20, ch.height_px - 14}, muted, HAlign::kLeft, VAlign::kBottom, nullptr, 0);
  DrawText(img, ch.title, {20, kTitleBandPx / 2 + 4}, text::kTitle, HAlign::kLeft, VAlign::kMiddle, nullptr,
           0);
  DrawLegendRow(img, legend, ch.width_px - kRightPx, kTitleBandPx + kLegendBandPx / 2);
  return img;
}

}  // namespace teleopsim::render
