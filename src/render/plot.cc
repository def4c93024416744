#include "src/render/plot.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "src/render/canvas.h"

namespace teleopsim::render {

Ticks NiceTicks(double lo, double hi, int target) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    lo = 0;
    hi = 1;
  }
  if (lo > hi) std::swap(lo, hi);
  if (hi - lo < 1e-12) {
    const double w = std::abs(lo) > 1e-12 ? std::abs(lo) / 10 : 1.0;
    lo -= w;
    hi += w;
  }
  target = std::max(target, 1);
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / mag;  // in [1, 10)
  double mult = 10;
  if (norm <= 1.0 + 1e-9) {
    mult = 1;
  } else if (norm <= 2.0 + 1e-9) {
    mult = 2;
  } else if (norm <= 5.0 + 1e-9) {
    mult = 5;
  }
  Ticks t;
  t.step = mult * mag;
  // Small tolerance so a bound that is already a multiple of the step is not widened.
  const double eps = 1e-9 * t.step;
  t.lo = std::floor((lo + eps) / t.step) * t.step;
  t.hi = std::ceil((hi - eps) / t.step) * t.step;
  t.decimals = std::max(0, static_cast<int>(-std::floor(std::log10(t.step) + 1e-9)));
  const int n = static_cast<int>(std::lround((t.hi - t.lo) / t.step));
  for (int i = 0; i <= n; ++i) t.values.push_back(t.lo + i * t.step);
  return t;
}

void DrawGrid(cv::Mat& img, const PlotFrame& f, const Ticks* x, const Ticks* y) {
  if (x != nullptr) {
    for (double xv : x->values) {
      const int u = static_cast<int>(std::lround(f.U(xv)));
      if (u <= f.rect.x || u >= f.rect.x + f.rect.width - 1) continue;
      cv::line(img, {u, f.rect.y}, {u, f.rect.y + f.rect.height - 1}, palette::kGrid, 1, cv::LINE_8);
    }
  }
  if (y != nullptr) {
    for (double yv : y->values) {
      const int v = static_cast<int>(std::lround(f.V(yv)));
      if (v <= f.rect.y || v >= f.rect.y + f.rect.height - 1) continue;
      cv::line(img, {f.rect.x, v}, {f.rect.x + f.rect.width - 1, v}, palette::kGrid, 1, cv::LINE_8);
    }
  }
}

void DrawAxes(cv::Mat& img, const PlotFrame& f, const Ticks& x, const Ticks& y, bool x_numbers) {
  cv::rectangle(img, f.rect, palette::kAxis, 1, cv::LINE_8);
  constexpr int kTickPx = 6;
  const int bottom = f.rect.y + f.rect.height - 1;
  for (double xv : x.values) {
    const int u = static_cast<int>(std::lround(f.U(xv)));
    cv::line(img, {u, bottom}, {u, bottom + kTickPx}, palette::kAxis, 1, cv::LINE_8);
    if (x_numbers) {
      DrawText(img, FormatNumber(xv, x.decimals), {u, bottom + kTickPx + 4}, text::kSmall, HAlign::kCenter,
               VAlign::kTop, nullptr, 0);
    }
  }
  for (double yv : y.values) {
    const int v = static_cast<int>(std::lround(f.V(yv)));
    cv::line(img, {f.rect.x - kTickPx, v}, {f.rect.x, v}, palette::kAxis, 1, cv::LINE_8);
    DrawText(img, FormatNumber(yv, y.decimals), {f.rect.x - kTickPx - 5, v}, text::kSmall, HAlign::kRight,
             VAlign::kMiddle, nullptr, 0);
  }
}

void DrawLegendRow(cv::Mat& img, const std::vector<LegendEntry>& entries, int right, int y) {
  constexpr int kSwatchPx = 34, kGapPx = 10, kSpacingPx = 28;
  int width = 0;
  for (const auto& e : entries)
    width += kSwatchPx + kGapPx + TextSize(e.label, text::kNormal).width + kSpacingPx;
  int x = right - width + kSpacingPx;
  for (const auto& e : entries) {
    if (e.box) {
      cv::rectangle(img, cv::Rect(x, y - 8, kSwatchPx, 16), e.color, cv::FILLED);
    } else {
      cv::line(img, {x, y}, {x + kSwatchPx, y}, e.color, 4, cv::LINE_AA);
    }
    x += kSwatchPx + kGapPx;
    const cv::Rect r =
        DrawText(img, e.label, {x, y}, text::kNormal, HAlign::kLeft, VAlign::kMiddle, nullptr, 0);
    x += r.width + kSpacingPx;
  }
}

std::vector<Eigen::Vector2d> ColumnMinMax(const std::vector<double>& x, const std::vector<double>& y,
                                          double scale, const PlotFrame& f) {
  std::vector<Eigen::Vector2d> out;
  const std::size_t n = std::min(x.size(), y.size());
  out.reserve(std::min<std::size_t>(n, 2 * static_cast<std::size_t>(f.rect.width) + 8));
  long column = std::numeric_limits<long>::min();
  std::size_t imin = 0, imax = 0;
  bool open = false;
  auto emit = [&] {
    if (!open) return;
    std::size_t idx[2] = {std::min(imin, imax), std::max(imin, imax)};
    std::size_t prev = static_cast<std::size_t>(-1);
    for (std::size_t i : idx) {
      if (i == prev) continue;
      out.emplace_back(f.U(x[i]), f.V(y[i] * scale));
      prev = i;
    }
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) continue;
    const long c = static_cast<long>(std::floor(f.U(x[i])));
    if (!open || c != column) {
      emit();
      column = c;
      imin = imax = i;
      open = true;
      continue;
    }
    if (y[i] < y[imin]) imin = i;
    if (y[i] > y[imax]) imax = i;
  }
  emit();
  return out;
}

void DrawTitleAndModeLegend(cv::Mat& img, const std::string& title, const std::vector<std::string>& modes,
                            int legend_right, int title_band_px, int legend_band_px) {
  DrawText(img, title, {20, title_band_px / 2 + 4}, text::kTitle, HAlign::kLeft, VAlign::kMiddle, nullptr, 0);
  std::vector<LegendEntry> legend;
  for (const auto& m : modes) legend.push_back({ModeLabel(m), ModeColor(m)});
  if (legend.empty()) legend.push_back({"no modes recorded", palette::kGrid});
  DrawLegendRow(img, legend, legend_right, title_band_px + legend_band_px / 2);
}

}  // namespace teleopsim::render
