#include "src/render/style.h"

#include <array>
#include <cstdint>

namespace teleopsim::render {

cv::Scalar ModeColor(const std::string& mode) {
  if (mode == "nodelay") return {40, 40, 40};
  if (mode == "delayed") return {0, 140, 255};
  if (mode == "smith") return {30, 30, 215};
  if (mode == "srpt") return {200, 100, 0};
  // Fallback: FNV-1a hash of the name picks from colours far from the four above and from
  // the reference green, so an extra mode is recognisable and stable across images.
  static const std::array<cv::Scalar, 4> kFallback = {
      cv::Scalar{170, 40, 150},   // purple
      cv::Scalar{150, 150, 0},    // teal
      cv::Scalar{30, 90, 140},    // brown
      cv::Scalar{190, 120, 255},  // pink
  };
  std::uint32_t h = 2166136261u;
  for (unsigned char c : mode) h = (h ^ c) * 16777619u;
  return kFallback[h % kFallback.size()];
}

std::string ModeLabel(const std::string& mode) {
  if (mode == "nodelay") return "nodelay (no delay)";
  if (mode == "delayed") return "delayed (uncompensated)";
  if (mode == "smith") return "smith (Smith predictor)";
  if (mode == "srpt") return "srpt (SRPT, NMPC)";
  return mode;
}

}  // namespace teleopsim::render
