#include "src/render/bars.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "src/render/canvas.h"
#include "src/render/plot.h"
#include "src/render/style.h"

namespace teleopsim::render {
namespace {

constexpr int kTitleBandPx = 56, kLegendBandPx = 40, kTopGapPx = 30, kBottomPx = 124;
constexpr int kLeftPx = 130, kRightPx = 40;

double At(const std::vector<double>& v, std::size_t i) {
  return i < v.size() ? v[i] : std::numeric_limits<double>::quiet_NaN();
}

// Two significant figures for small values, whole numbers for large ones.
std::string ValueLabel(double v) {
  const double a = std::abs(v);
  const int decimals = a < 0.1 ? 3 : a < 1 ? 2 : a < 10 ? 1 : 0;
  return FormatNumber(v, decimals);
}

}  // namespace

cv::Mat DrawRmsBars(const std::vector<std::string>& modes, const std::vector<BarGroup>& groups,
                    const std::string& title, const BarsOptions& o) {
  cv::Mat img(o.height_px, o.width_px, CV_8UC3, palette::kWhite);
  const cv::Rect plot(kLeftPx, kTitleBandPx + kLegendBandPx + kTopGapPx, o.width_px - kLeftPx - kRightPx,
                      o.height_px - kTitleBandPx - kLegendBandPx - kTopGapPx - kBottomPx);

  double lo = 0, hi = 0;
  for (const auto& g : groups) {
    for (std::size_t i = 0; i < modes.size(); ++i) {
      const double v = At(g.values, i), e = At(g.errors, i);
      if (!std::isfinite(v)) continue;
      const double err = std::isfinite(e) ? std::abs(e) : 0.0;
      hi = std::max(hi, v + err);
      lo = std::min(lo, v - err);
    }
  }
  if (!(hi > lo)) hi = lo + 1;
  // Head room for the value labels.
  const Ticks y_ticks = NiceTicks(lo, hi + 0.08 * (hi - lo), 5);
  const PlotFrame f{plot, 0, 1, y_ticks.lo, y_ticks.hi};
  cv::rectangle(img, plot, palette::kPlotBackground, cv::FILLED);
  DrawGrid(img, f, nullptr, &y_ticks);
  const Ticks no_x{0, 1, 1, 0, {}};
  DrawAxes(img, f, no_x, y_ticks, false);

  const double group_w = groups.empty() ? plot.width : static_cast<double>(plot.width) / groups.size();
  const double inner_w = 0.8 * group_w;
  const double bar_w = modes.empty() ? inner_w : inner_w / modes.size();
  const int v_zero = static_cast<int>(std::lround(f.V(0.0)));
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const double g_left = plot.x + g * group_w;
    if (g > 0) {
      const int u = static_cast<int>(std::lround(g_left));
      cv::line(img, {u, plot.y + 1}, {u, plot.br().y - 2}, palette::kGrid, 1);
    }
    for (std::size_t i = 0; i < modes.size(); ++i) {
      const double v = At(groups[g].values, i), e = At(groups[g].errors, i);
      const int x0 = static_cast<int>(std::lround(g_left + 0.1 * group_w + (i + 0.08) * bar_w));
      const int x1 = static_cast<int>(std::lround(g_left + 0.1 * group_w + (i + 0.92) * bar_w));
      const int xc = (x0 + x1) / 2;
      if (!std::isfinite(v)) {
        TextStyle muted = text::kSmall;
        muted.color = palette::kTextMuted;
        DrawTextVertical(img, "n/a", {xc, v_zero - 24}, muted);
        continue;
      }
      const int v_top = static_cast<int>(std::lround(f.V(v)));
      const cv::Scalar color = ModeColor(modes[i]);
      cv::rectangle(img, cv::Point(x0, std::min(v_top, v_zero)), cv::Point(x1 - 1, std::max(v_top, v_zero)),
                    color, cv::FILLED, cv::LINE_8);
      int label_bottom = std::min(v_top, v_zero) - 6;
      if (std::isfinite(e) && e != 0) {
        const int ve0 = static_cast<int>(std::lround(f.V(v - std::abs(e))));
        const int ve1 = static_cast<int>(std::lround(f.V(v + std::abs(e))));
        const int cap = std::max(3, (x1 - x0) / 5);
        cv::line(img, {xc, ve0}, {xc, ve1}, palette::kText, 2, cv::LINE_AA);
        cv::line(img, {xc - cap, ve0}, {xc + cap, ve0}, palette::kText, 2, cv::LINE_AA);
        cv::line(img, {xc - cap, ve1}, {xc + cap, ve1}, palette::kText, 2, cv::LINE_AA);
        label_bottom = std::min(label_bottom, ve1 - 6);
      }
      const std::string label = ValueLabel(v);
      const cv::Size sz = TextSize(label, text::kSmall);
      if (sz.width <= x1 - x0 + 6) {
        DrawText(img, label, {xc, label_bottom}, text::kSmall, HAlign::kCenter, VAlign::kBottom, nullptr, 0);
      } else {  // narrow bars: the label turned upright above the bar
        DrawTextVertical(img, label, {xc, label_bottom - sz.width / 2}, text::kSmall);
      }
    }
    // Group label, split over two lines when wider than the group.
    const std::string& name = groups[g].section;
    const int gc = static_cast<int>(std::lround(g_left + 0.5 * group_w));
    const int label_y = plot.br().y + 12;
    if (TextSize(name, text::kLabel).width <= group_w - 8 || name.find(' ') == std::string::npos) {
      DrawText(img, name, {gc, label_y}, text::kLabel, HAlign::kCenter, VAlign::kTop, nullptr, 0);
    } else {
      std::size_t cut = name.find(' ');
      for (std::size_t p = name.find(' '); p != std::string::npos; p = name.find(' ', p + 1)) {
        if (std::abs(static_cast<double>(p) - name.size() / 2.0) <
            std::abs(static_cast<double>(cut) - name.size() / 2.0))
          cut = p;
      }
      DrawText(img, name.substr(0, cut), {gc, label_y}, text::kLabel, HAlign::kCenter, VAlign::kTop, nullptr,
               0);
      DrawText(img, name.substr(cut + 1), {gc, label_y + 28}, text::kLabel, HAlign::kCenter, VAlign::kTop,
               nullptr, 0);
    }
  }
  if (groups.empty()) {
    TextStyle muted = text::kLabel;
    muted.color = palette::kTextMuted;
    DrawText(img, "no sections", {plot.x + plot.width / 2, plot.y + plot.height / 2}, muted, HAlign::kCenter,
             VAlign::kMiddle, nullptr, 0);
  }

  DrawTextVertical(img, o.y_label, {30, plot.y + plot.height / 2}, text::kLabel);
  DrawText(img, o.x_label, {plot.x + plot.width / 2, o.height_px - 12}, text::kLabel, HAlign::kCenter,
           VAlign::kBottom, nullptr, 0);
  DrawText(img, title, {20, kTitleBandPx / 2 + 4}, text::kTitle, HAlign::kLeft, VAlign::kMiddle, nullptr, 0);
  std::vector<LegendEntry> legend;
  for (const auto& m : modes) legend.push_back({ModeLabel(m), ModeColor(m), true});
  DrawLegendRow(img, legend, o.width_px - kRightPx, kTitleBandPx + kLegendBandPx / 2);
  return img;
}

void RenderRmsBars(const std::vector<std::string>& modes, const std::vector<BarGroup>& groups,
                   const std::string& png_path, const std::string& title, const BarsOptions& o) {
  WritePng(DrawRmsBars(modes, groups, title, o), png_path);
}

}  // namespace teleopsim::render
