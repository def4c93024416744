#include "src/render/signals.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <opencv2/imgproc.hpp>

#include "common/units.h"
#include "src/render/canvas.h"
#include "src/render/plot.h"
#include "src/render/style.h"

namespace teleopsim::render {
namespace {

constexpr int kTitleBandPx = 56, kLegendBandPx = 40, kPanelGapPx = 40, kBottomPx = 84;
constexpr int kLeftPx = 150, kRightPx = 40;

struct PanelSpec {
  const char* heading;  // above the panel
  const char* y_label;  // vertical, left
  const std::vector<double> ModeTrace::*series;
  double scale;          // SI -> displayed unit
  bool signed_quantity;  // draw the zero line
};

const PanelSpec kPanels[] = {
    {"(a) cross-track error", "lateral [m]", &ModeTrace::lateral_m, 1.0, true},
    {"(b) steer angle (road wheel)", "steer [deg]", &ModeTrace::steer_rad, kDegPerRad, true},
    {"(c) steer rate", "rate [deg/s]", &ModeTrace::steer_rate_radps, kDegPerRad, true},
    {"(d) speed", "speed [km/h]", &ModeTrace::speed_mps, kKmhPerMps, false},
    {"(e) lateral acceleration", "a_y [m/s^2]", &ModeTrace::ay_mps2, 1.0, true},
};
constexpr int kNumPanels = sizeof(kPanels) / sizeof(kPanels[0]);

}  // namespace

int SignalsHeight(const SignalsOptions& o) {
  return kTitleBandPx + kLegendBandPx + kNumPanels * (o.panel_height_px + kPanelGapPx) + kBottomPx;
}

cv::Mat DrawSignals(const Scene& scene, const SignalsOptions& o) {
  const int width = o.width_px, height = SignalsHeight(o);
  cv::Mat img(height, width, CV_8UC3, palette::kWhite);

  // Distance axis.
  double x_lo = 0, x_hi = scene.reference.Empty() ? 0 : scene.reference.Length();
  if (scene.reference.Empty()) {
    x_lo = std::numeric_limits<double>::infinity();
    x_hi = -x_lo;
    for (const auto& m : scene.modes) {
      for (double s : m.s_m) {
        if (std::isfinite(s)) {
          x_lo = std::min(x_lo, s);
          x_hi = std::max(x_hi, s);
        }
      }
    }
    if (!(x_lo < x_hi)) {
      x_lo = 0;
      x_hi = 100;  // nothing recorded: an empty 100 m axis
    }
  }
  if (!(x_hi > x_lo)) x_hi = x_lo + 1;
  Ticks x_ticks = NiceTicks(x_lo, x_hi, 12);
  std::erase_if(x_ticks.values, [&](double v) { return v < x_lo - 1e-9 || v > x_hi + 1e-9; });

  const int plot_w = width - kLeftPx - kRightPx;
  int top = kTitleBandPx + kLegendBandPx + kPanelGapPx;
  const double limit_deg = RadToDeg(scene.steer_rate_limit_radps);

  for (int p = 0; p < kNumPanels; ++p) {
    const PanelSpec& spec = kPanels[p];
    // y range over every mode's finite samples.
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& m : scene.modes) {
      const auto& ys = m.*spec.series;
      const std::size_t n = std::min(ys.size(), m.s_m.size());
      for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(ys[i])) continue;
        lo = std::min(lo, ys[i] * spec.scale);
        hi = std::max(hi, ys[i] * spec.scale);
      }
    }
    if (spec.series == &ModeTrace::steer_rate_radps && limit_deg > 0) {
      lo = std::min(lo, -limit_deg * 1.1);
      hi = std::max(hi, limit_deg * 1.1);
    }
    if (!(lo <= hi)) {
      lo = spec.signed_quantity ? -1 : 0;
      hi = 1;
    }
    if (spec.signed_quantity) {  // keep zero in view: deviations read against it
      lo = std::min(lo, 0.0);
      hi = std::max(hi, 0.0);
    }
    const double pad = 0.04 * (hi - lo);  // lines never run along the frame
    lo -= pad;
    hi += pad;
    const Ticks y_ticks = NiceTicks(lo, hi, 4);
    PlotFrame f{cv::Rect(kLeftPx, top, plot_w, o.panel_height_px), x_lo, x_hi, y_ticks.lo, y_ticks.hi};

    // Section shading, then grid, then data.
    cv::rectangle(img, f.rect, palette::kPlotBackground, cv::FILLED);
    for (std::size_t k = 0; k < scene.sections.size(); ++k) {
      const auto& sec = scene.sections[k];
      const int u0 = std::clamp(static_cast<int>(std::lround(f.U(sec.start_m))), f.rect.x, f.rect.br().x - 1);
      const int u1 = std::clamp(static_cast<int>(std::lround(f.U(sec.end_m))), f.rect.x, f.rect.br().x - 1);
      if (u1 <= u0) continue;
      // Alternating shades so adjacent sections stay apart.
      const cv::Scalar band = k % 2 == 0 ? palette::kSectionBand : palette::kSectionBandAlt;
      cv::rectangle(img, cv::Rect(u0, f.rect.y, u1 - u0, f.rect.height), band, cv::FILLED);
    }
    DrawGrid(img, f, &x_ticks, &y_ticks);
    // Section letters inside the top of every panel, centred on their band, under the data.
    for (const auto& sec : scene.sections) {
      const double mid = 0.5 * (sec.start_m + sec.end_m);
      if (mid < x_lo || mid > x_hi) continue;
      TextStyle st = text::kNormal;
      st.thickness = 2;
      st.color = palette::kTextMuted;
      DrawText(img, sec.id, {static_cast<int>(std::lround(f.U(mid))), f.rect.y + 6}, st, HAlign::kCenter,
               VAlign::kTop, nullptr, 0);
    }
    if (spec.signed_quantity && y_ticks.lo < 0 && y_ticks.hi > 0) {
      const int v0 = static_cast<int>(std::lround(f.V(0)));
      cv::line(img, {f.rect.x, v0}, {f.rect.br().x - 1, v0}, palette::kTextMuted, 1);
    }
    cv::Mat roi = img(f.rect);  // drawing here clips to the panel
    PlotFrame local = f;
    local.rect = cv::Rect(0, 0, f.rect.width, f.rect.height);
    if (spec.series == &ModeTrace::steer_rate_radps && limit_deg > 0) {
      for (double sgn : {-1.0, 1.0}) {
        const double v = local.V(sgn * limit_deg);
        DrawDashedPolyline(roi, {Eigen::Vector2d(0, v), Eigen::Vector2d(local.rect.width - 1, v)},
                           palette::kTextMuted, 2, 12, 8);
      }
    }
    for (const auto& m : scene.modes) {
      DrawPolyline(roi, ColumnMinMax(m.s_m, m.*spec.series, spec.scale, local), ModeColor(m.mode), 2);
    }
    DrawAxes(img, f, x_ticks, y_ticks, p == kNumPanels - 1);
    TextStyle heading = text::kNormal;
    heading.thickness = 2;
    const cv::Rect hb = DrawText(img, spec.heading, {f.rect.x, f.rect.y - 6}, heading, HAlign::kLeft,
                                 VAlign::kBottom, nullptr, 0);
    if (spec.series == &ModeTrace::steer_rate_radps && limit_deg > 0) {
      TextStyle muted = text::kSmall;
      muted.color = palette::kTextMuted;
      DrawText(img, "(dashed: actuator limit +-" + FormatNumber(limit_deg, 0) + " deg/s)",
               {hb.br().x + 12, hb.br().y}, muted, HAlign::kLeft, VAlign::kBottom, nullptr, 0);
    }
    DrawTextVertical(img, spec.y_label, {30, f.rect.y + f.rect.height / 2}, text::kNormal);
    top += o.panel_height_px + kPanelGapPx;
  }
  DrawText(img, "distance along the reference [m]", {kLeftPx + plot_w / 2, height - 14}, text::kLabel,
           HAlign::kCenter, VAlign::kBottom, nullptr, 0);

  // Title and legend.
  const std::string title = scene.title.empty() ? std::string("Signals against distance")
                                                : scene.title + " - signals against distance";
  std::vector<std::string> modes;
  for (const auto& m : scene.modes) modes.push_back(m.mode);
  DrawTitleAndModeLegend(img, title, modes, width - kRightPx, kTitleBandPx, kLegendBandPx);
  return img;
}

void RenderSignals(const Scene& scene, const std::string& png_path, const SignalsOptions& o) {
  WritePng(DrawSignals(scene, o), png_path);
}

}  // namespace teleopsim::render
