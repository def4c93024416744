#pragma once
// Drawing primitives on top of OpenCV shared by the overlays and the plots: anti-aliased
// sub-pixel polylines (solid and dashed), filled polygons, aligned and rotated text, alpha
// layers, and the PNG writer. Coordinates are image pixels as doubles (pixel centres at
// integers); they are passed to OpenCV in fixed point with kShift fractional bits.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "src/render/style.h"

namespace teleopsim::render {

inline constexpr int kShift = 4;  // OpenCV fixed-point fractional bits (1/16 px)

cv::Point ToFixed(const Eigen::Vector2d& uv);

// Solid polyline; consecutive points closer than 0.5 px are merged (cheap decimation of
// dense trajectories without visible change).
void DrawPolyline(cv::Mat& img, const std::vector<Eigen::Vector2d>& uv, const cv::Scalar& color,
                  int thickness);
// Dashed polyline: on_px drawn, off_px skipped, measured along the line in pixels from its
// first point (so a dash is centred at arc length on_px / 2 + k (on_px + off_px)).
void DrawDashedPolyline(cv::Mat& img, const std::vector<Eigen::Vector2d>& uv, const cv::Scalar& color,
                        int thickness, double on_px, double off_px);
void FillPolygon(cv::Mat& img, const std::vector<Eigen::Vector2d>& uv, const cv::Scalar& color);
void DrawPolygonOutline(cv::Mat& img, const std::vector<Eigen::Vector2d>& uv, const cv::Scalar& color,
                        int thickness);

enum class HAlign { kLeft, kCenter, kRight };
enum class VAlign { kTop, kMiddle, kBottom };  // of the text box (cap height + descent)

// Text size as drawn: width, and height from the top of capitals to the bottom of descenders.
cv::Size TextSize(const std::string& s, const TextStyle& style);
// Draws s aligned at anchor; with box_fill the text sits on a filled rectangle padded by
// pad_px. Returns the rectangle the text (and box) occupies.
cv::Rect DrawText(cv::Mat& img, const std::string& s, const cv::Point& anchor, const TextStyle& style,
                  HAlign h = HAlign::kLeft, VAlign v = VAlign::kBottom, const cv::Scalar* box_fill = nullptr,
                  int pad_px = 4);
// Text turned 90 degrees counter-clockwise (reads bottom to top), centred at `center`.
void DrawTextVertical(cv::Mat& img, const std::string& s, const cv::Point& center, const TextStyle& style);

// Semi-transparent fills: img = alpha * colour + (1 - alpha) * img inside the polygons
// (anti-aliased edges), overlapping polygons of one call blended once. Only the bounding box
// of the polygons is copied and blended, so small overlays on big images stay cheap.
void FillPolygonsBlended(cv::Mat& img, const std::vector<std::vector<Eigen::Vector2d>>& polygons,
                         const std::vector<cv::Scalar>& colors, double alpha);
void FillRectBlended(cv::Mat& img, const cv::Rect& rect, const cv::Scalar& color, double alpha);

// Writes a PNG; throws teleopsim::InputError(path, "", reason) when it cannot.
void WritePng(const cv::Mat& img, const std::string& path);

// "1.5", "20", "0.05": a number with the given decimals, no "-0".
std::string FormatNumber(double v, int decimals);

}  // namespace teleopsim::render
