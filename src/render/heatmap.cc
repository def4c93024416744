#include "src/render/heatmap.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "src/render/canvas.h"
#include "src/render/plot.h"
#include "src/render/style.h"

namespace teleopsim::render {
namespace {

constexpr int kTitleBandPx = 64, kLeftPx = 190, kRightPx = 230, kBottomPx = 130;
const cv::Scalar kNoValue{215, 215, 215};

struct Rgb {
  double r, g, b;
};

// Piecewise-linear interpolation through anchors at t = 0, 1/(n-1), ..., 1; BGR.
cv::Scalar Interpolate(const std::vector<Rgb>& anchors, double t) {
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
  const double x = t * (anchors.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(x), anchors.size() - 2);
  const double f = x - i;
  const Rgb& a = anchors[i];
  const Rgb& b = anchors[i + 1];
  return cv::Scalar(std::round(a.b + f * (b.b - a.b)), std::round(a.g + f * (b.g - a.g)),
                    std::round(a.r + f * (b.r - a.r)));
}

// Dark text on light cells, white on dark ones.
cv::Scalar TextOn(const cv::Scalar& bgr) {
  const double luma = 0.114 * bgr[0] + 0.587 * bgr[1] + 0.299 * bgr[2];
  return luma < 140 ? palette::kWhite : palette::kText;
}

std::string ValueText(const Heatmap& m, double v) {
  const std::string s = FormatNumber(v, m.decimals);
  return m.signed_values && s[0] != '-' && s.find_first_not_of("0.") != std::string::npos ? "+" + s : s;
}

}  // namespace

cv::Scalar SequentialColor(double t) {
  // Close to matplotlib's viridis (perceptually ordered, readable in grey).
  static const std::vector<Rgb> kAnchors = {
      {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  return Interpolate(kAnchors, t);
}

cv::Scalar DivergingColor(double t) {
  static const std::vector<Rgb> kAnchors = {
      {33, 102, 172}, {146, 197, 222}, {247, 247, 247}, {244, 165, 130}, {178, 24, 43}};
  return Interpolate(kAnchors, 0.5 * (std::clamp(std::isfinite(t) ? t : 0.0, -1.0, 1.0) + 1.0));
}

cv::Mat DrawHeatmap(const Heatmap& m) {
  cv::Mat img(m.height_px, m.width_px, CV_8UC3, palette::kWhite);
  const std::size_t nx = std::max<std::size_t>(1, m.x_values.size());
  const std::size_t ny = std::max<std::size_t>(1, m.y_values.size());
  const cv::Rect plot(kLeftPx, kTitleBandPx + 20, m.width_px - kLeftPx - kRightPx,
                      m.height_px - kTitleBandPx - 20 - kBottomPx);
  auto value = [&](std::size_t row, std::size_t col) {
    const std::size_t k = row * nx + col;
    return k < m.values.size() ? m.values[k] : std::nan("");
  };

  // Colour range: given, else the values' (symmetric about 0 for signed values).
  double lo = 0, hi = 0;
  bool any = false;
  for (double v : m.values) {
    if (!std::isfinite(v)) continue;
    lo = any ? std::min(lo, v) : v;
    hi = any ? std::max(hi, v) : v;
    any = true;
  }
  if (m.range) {
    lo = m.range->first;
    hi = m.range->second;
  } else if (m.signed_values) {
    hi = std::max(std::abs(lo), std::abs(hi));
    lo = -hi;
  }
  if (!(hi > lo)) {
    const double pad = std::max(std::abs(lo) * 0.1, 1e-3);
    lo -= pad;
    hi += pad;
  }
  auto color = [&](double v) {
    if (m.signed_values) return DivergingColor(v / std::max(std::abs(lo), std::abs(hi)));
    return SequentialColor((v - lo) / (hi - lo));
  };

  const double cw = static_cast<double>(plot.width) / nx, ch = static_cast<double>(plot.height) / ny;
  TextStyle cell_text = cw > 110 && ch > 50 ? text::kLabel : text::kSmall;
  for (std::size_t row = 0; row < ny; ++row) {
    for (std::size_t col = 0; col < nx; ++col) {
      // Row 0 at the bottom.
      const int x0 = plot.x + static_cast<int>(std::lround(col * cw));
      const int x1 = plot.x + static_cast<int>(std::lround((col + 1) * cw));
      const int y1 = plot.br().y - static_cast<int>(std::lround(row * ch));
      const int y0 = plot.br().y - static_cast<int>(std::lround((row + 1) * ch));
      const cv::Rect cell(x0, y0, x1 - x0, y1 - y0);
      const double v = value(row, col);
      const cv::Scalar fill = std::isfinite(v) ? color(v) : kNoValue;
      cv::rectangle(img, cell, fill, cv::FILLED, cv::LINE_8);
      cv::rectangle(img, cell, palette::kWhite, 1, cv::LINE_8);
      const std::size_t k = row * nx + col;
      if (k < m.marked.size() && m.marked[k]) {
        const int inset = 2, thick = std::clamp(static_cast<int>(std::min(cw, ch) / 14), 3, 6);
        cv::rectangle(img, {x0 + inset + thick / 2, y0 + inset + thick / 2},
                      {x1 - 1 - inset - thick / 2, y1 - 1 - inset - thick / 2}, palette::kText, thick,
                      cv::LINE_8);
      }
      TextStyle st = cell_text;
      st.color = std::isfinite(v) ? TextOn(fill) : palette::kTextMuted;
      const std::string label = std::isfinite(v) ? ValueText(m, v) : "n/a";
      if (TextSize(label, st).width < cell.width - 6)
        DrawText(img, label, {(x0 + x1) / 2, (y0 + y1) / 2}, st, HAlign::kCenter, VAlign::kMiddle, nullptr,
                 0);
    }
  }
  cv::rectangle(img, plot, palette::kAxis, 1, cv::LINE_8);

  // Axis values and labels.
  for (std::size_t col = 0; col < nx && col < m.x_values.size(); ++col) {
    const int xc = plot.x + static_cast<int>(std::lround((col + 0.5) * cw));
    DrawText(img, m.x_values[col], {xc, plot.br().y + 10}, text::kNormal, HAlign::kCenter, VAlign::kTop,
             nullptr, 0);
  }
  DrawText(img, m.x_label, {plot.x + plot.width / 2, plot.br().y + 56}, text::kLabel, HAlign::kCenter,
           VAlign::kTop, nullptr, 0);
  if (!m.y_label.empty()) {
    for (std::size_t row = 0; row < ny && row < m.y_values.size(); ++row) {
      const int yc = plot.br().y - static_cast<int>(std::lround((row + 0.5) * ch));
      DrawText(img, m.y_values[row], {plot.x - 10, yc}, text::kNormal, HAlign::kRight, VAlign::kMiddle,
               nullptr, 0);
    }
    DrawTextVertical(img, m.y_label, {32, plot.y + plot.height / 2}, text::kLabel);
  }

  // Colour bar with its ticks.
  const cv::Rect bar(plot.br().x + 40, plot.y, 32, plot.height);
  for (int y = 0; y < bar.height; ++y) {
    const double v = hi - (hi - lo) * y / std::max(1, bar.height - 1);
    cv::line(img, {bar.x, bar.y + y}, {bar.br().x - 1, bar.y + y}, color(v), 1, cv::LINE_8);
  }
  cv::rectangle(img, bar, palette::kAxis, 1, cv::LINE_8);
  const Ticks ticks = NiceTicks(lo, hi, 5);
  for (double t : ticks.values) {
    if (t < lo - 1e-12 || t > hi + 1e-12) continue;
    const int y = bar.y + static_cast<int>(std::lround((hi - t) / (hi - lo) * (bar.height - 1)));
    cv::line(img, {bar.br().x, y}, {bar.br().x + 6, y}, palette::kAxis, 1, cv::LINE_8);
    std::string s = FormatNumber(t, ticks.decimals);
    if (m.signed_values && t > 0) s = "+" + s;
    DrawText(img, s, {bar.br().x + 10, y}, text::kSmall, HAlign::kLeft, VAlign::kMiddle, nullptr, 0);
  }
  DrawTextVertical(img, m.colorbar_label, {m.width_px - 28, plot.y + plot.height / 2}, text::kNormal);

  DrawText(img, m.title, {20, kTitleBandPx / 2 + 4}, text::kTitle, HAlign::kLeft, VAlign::kMiddle, nullptr,
           0);
  if (!m.note.empty()) {
    TextStyle muted = text::kSmall;
    muted.color = palette::kTextMuted;
    DrawText(img, m.note, {20, m.height_px - 12}, muted, HAlign::kLeft, VAlign::kBottom, nullptr, 0);
  }
  return img;
}

void RenderHeatmap(const Heatmap& map, const std::string& png_path) { WritePng(DrawHeatmap(map), png_path); }

}  // namespace teleopsim::render
