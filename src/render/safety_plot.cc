#include "src/render/safety_plot.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "common/units.h"
#include "src/render/canvas.h"
#include "src/render/plot.h"
#include "src/render/style.h"

namespace teleopsim::render {
namespace {

constexpr int kTitleBandPx = 56, kLegendBandPx = 40, kPanelGapPx = 40, kBottomPx = 84;
constexpr int kLeftPx = 150, kRightPx = 40;
constexpr int kNumPanels = 3;

// The runs of consecutive samples where both x and y have a value, each as its own series.
std::vector<std::pair<std::vector<double>, std::vector<double>>> FiniteRuns(const std::vector<double>& x,
                                                                            const std::vector<double>& y,
                                                                            double clip_hi) {
  std::vector<std::pair<std::vector<double>, std::vector<double>>> runs;
  const std::size_t n = std::min(x.size(), y.size());
  bool open = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
      open = false;
      continue;
    }
    if (!open) runs.emplace_back();
    open = true;
    runs.back().first.push_back(x[i]);
    runs.back().second.push_back(std::min(y[i], clip_hi));
  }
  return runs;
}

void DrawSeries(cv::Mat& roi, const PlotFrame& local, const std::vector<double>& t,
                const std::vector<double>& y, double scale, double clip_hi, const cv::Scalar& color,
                bool dashed) {
  for (const auto& [xs, ys] : FiniteRuns(t, y, clip_hi / scale)) {
    const auto px = ColumnMinMax(xs, ys, scale, local);
    if (px.size() == 1) {  // a lone sample: a dot, not nothing
      cv::circle(roi, ToFixed(px.front()), 2 << kShift, color, cv::FILLED, cv::LINE_AA, kShift);
    } else if (dashed) {
      DrawDashedPolyline(roi, px, color, 2, 10, 7);
    } else {
      DrawPolyline(roi, px, color, 2);
    }
  }
}

}  // namespace

int SafetyPlotHeight(const SafetyPlotOptions& o) {
  return kTitleBandPx + kLegendBandPx + kNumPanels * (o.panel_height_px + kPanelGapPx) + kBottomPx;
}

cv::Mat DrawSafetyPlot(const Scene& scene, const SafetyPlotOptions& o) {
  const int width = o.width_px, height = SafetyPlotHeight(o);
  cv::Mat img(height, width, CV_8UC3, palette::kWhite);
  const double inf = std::numeric_limits<double>::infinity();

  double t_hi = 0;
  for (const auto& m : scene.modes)
    for (double t : m.t_s)
      if (std::isfinite(t)) t_hi = std::max(t_hi, t);
  if (!(t_hi > 0)) t_hi = 1;
  Ticks x_ticks = NiceTicks(0, t_hi, 12);
  std::erase_if(x_ticks.values, [&](double v) { return v < -1e-9 || v > t_hi + 1e-9; });

  // y ranges: (a) both speeds, (b) [0, largest gap], (c) [0, clip].
  double v_lo = inf, v_hi = -inf, gap_hi = 0;
  bool any_gap = false, any_ttc = false;
  for (const auto& m : scene.modes) {
    for (const auto* ys : {&m.speed_mps, &m.cmd_speed_mps}) {
      for (double v : *ys) {
        if (!std::isfinite(v)) continue;
        v_lo = std::min(v_lo, v * kKmhPerMps);
        v_hi = std::max(v_hi, v * kKmhPerMps);
      }
    }
    for (double g : m.gap_m)
      if (std::isfinite(g)) gap_hi = std::max(gap_hi, g), any_gap = true;
    for (double c : m.ttc_s) any_ttc |= std::isfinite(c);
  }
  if (!(v_lo <= v_hi)) v_lo = 0, v_hi = 1;
  v_lo = std::min(v_lo, 0.0);  // speeds read from standstill
  if (!(gap_hi > 0)) gap_hi = 1;

  struct Panel {
    const char* heading;
    const char* y_label;
    double lo, hi;
    std::string note;  // beside the heading, muted
  };
  const Panel panels[kNumPanels] = {
      {"(a) speed", "speed [km/h]", v_lo, v_hi + 0.04 * (v_hi - v_lo), "(dashed: commanded speed)"},
      {"(b) gap to the leader (bumper to bumper)", "gap [m]", 0, gap_hi * 1.04,
       any_gap ? "(no line: no leader)" : "(no leader in any mode)"},
      {"(c) time to collision, while closing", "TTC [s]", 0, o.ttc_clip_s,
       "(clipped at " + FormatNumber(o.ttc_clip_s, 0) + " s; dashed: " + FormatNumber(o.ttc_warn_s, 1) +
           " s" + (any_ttc ? ")" : "; never closing on a leader)")},
  };

  const int plot_w = width - kLeftPx - kRightPx;
  int top = kTitleBandPx + kLegendBandPx + kPanelGapPx;
  for (int p = 0; p < kNumPanels; ++p) {
    const Panel& spec = panels[p];
    const Ticks y_ticks = NiceTicks(spec.lo, spec.hi, 4);
    const PlotFrame f{cv::Rect(kLeftPx, top, plot_w, o.panel_height_px), 0, t_hi, y_ticks.lo, y_ticks.hi};
    cv::rectangle(img, f.rect, palette::kPlotBackground, cv::FILLED);
    DrawGrid(img, f, &x_ticks, &y_ticks);
    cv::Mat roi = img(f.rect);
    PlotFrame local = f;
    local.rect = cv::Rect(0, 0, f.rect.width, f.rect.height);
    if (p == 2) {
      const double v = local.V(o.ttc_warn_s);
      DrawDashedPolyline(roi, {Eigen::Vector2d(0, v), Eigen::Vector2d(local.rect.width - 1, v)},
                         palette::kTextMuted, 2, 12, 8);
    }
    for (const auto& m : scene.modes) {
      const cv::Scalar c = ModeColor(m.mode);
      if (p == 0) {
        DrawSeries(roi, local, m.t_s, m.cmd_speed_mps, kKmhPerMps, inf, c, true);
        DrawSeries(roi, local, m.t_s, m.speed_mps, kKmhPerMps, inf, c, false);
      } else if (p == 1) {
        DrawSeries(roi, local, m.t_s, m.gap_m, 1.0, inf, c, false);
      } else {
        DrawSeries(roi, local, m.t_s, m.ttc_s, 1.0, o.ttc_clip_s, c, false);
      }
    }
    DrawAxes(img, f, x_ticks, y_ticks, p == kNumPanels - 1);
    TextStyle heading = text::kNormal;
    heading.thickness = 2;
    const cv::Rect hb = DrawText(img, spec.heading, {f.rect.x, f.rect.y - 6}, heading, HAlign::kLeft,
                                 VAlign::kBottom, nullptr, 0);
    TextStyle muted = text::kSmall;
    muted.color = palette::kTextMuted;
    DrawText(img, spec.note, {hb.br().x + 12, hb.br().y}, muted, HAlign::kLeft, VAlign::kBottom, nullptr, 0);
    DrawTextVertical(img, spec.y_label, {30, f.rect.y + f.rect.height / 2}, text::kNormal);
    top += o.panel_height_px + kPanelGapPx;
  }
  DrawText(img, "time [s]", {kLeftPx + plot_w / 2, height - 14}, text::kLabel, HAlign::kCenter,
           VAlign::kBottom, nullptr, 0);
  const std::string title =
      scene.title.empty() ? std::string("Safety against time") : scene.title + " - safety against time";
  std::vector<std::string> modes;
  for (const auto& m : scene.modes) modes.push_back(m.mode);
  DrawTitleAndModeLegend(img, title, modes, width - kRightPx, kTitleBandPx, kLegendBandPx);
  return img;
}

void RenderSafetyPlot(const Scene& scene, const std::string& png_path, const SafetyPlotOptions& o) {
  WritePng(DrawSafetyPlot(scene, o), png_path);
}

}  // namespace teleopsim::render
