#pragma once
// The look shared by every image: one colour per control mode (the same in overlays,
// signals and bar charts), the map palette, and the text sizes. Colours are OpenCV BGR.
//
// | mode     | colour      | RGB            |
// |----------|-------------|----------------|
// | nodelay  | dark grey   | (40, 40, 40)   |
// | delayed  | orange      | (255, 140, 0)  |
// | smith    | red         | (215, 30, 30)  |
// | srpt     | blue        | (0, 100, 200)  |  (paper Fig. 10: blue bars for SRPT)
// | reference| green, dashed in overlays | (20, 150, 40) |
// Any other mode name gets a colour from a fixed fallback palette chosen by a hash of the
// name, so it too is the same in every image.
#include <opencv2/core.hpp>
#include <string>

namespace teleopsim::render {

cv::Scalar ModeColor(const std::string& mode);
// Human-readable legend label: "srpt" -> "SRPT (NMPC)"; unknown names are returned as is.
std::string ModeLabel(const std::string& mode);

namespace palette {
inline const cv::Scalar kReference{40, 150, 20};
inline const cv::Scalar kBackground{238, 242, 240};  // pale grey-green ground
inline const cv::Scalar kAsphalt{172, 172, 172};
inline const cv::Scalar kAsphaltEdge{120, 120, 120};
inline const cv::Scalar kMarking{255, 255, 255};
inline const cv::Scalar kTraffic{150, 90, 120};        // muted violet
inline const cv::Scalar kFrictionFill{250, 215, 160};  // light blue ("ice")
inline const cv::Scalar kFrictionEdge{190, 120, 40};
inline const cv::Scalar kWindFill{200, 220, 170};  // light teal
inline const cv::Scalar kWind{130, 110, 0};        // dark teal arrows
inline const cv::Scalar kEvent{0, 215, 255};       // yellow marker
inline const cv::Scalar kText{30, 30, 30};
inline const cv::Scalar kTextMuted{100, 100, 100};
inline const cv::Scalar kWhite{255, 255, 255};
inline const cv::Scalar kPlotBackground{255, 255, 255};
inline const cv::Scalar kGrid{225, 225, 225};
inline const cv::Scalar kAxis{60, 60, 60};
inline const cv::Scalar kSectionBand{226, 240, 250};     // section shading in plots, two
inline const cv::Scalar kSectionBandAlt{238, 238, 238};  // alternating shades (sand, grey)
}  // namespace palette

// FONT_HERSHEY_SIMPLEX sizes. Cap height is about 22 px x scale, so the smallest text used
// (kSmall) is 14 px tall, the minimum the rendering brief asks for.
struct TextStyle {
  double scale = 0.7;
  int thickness = 1;
  cv::Scalar color = palette::kText;
};
namespace text {
inline const TextStyle kSmall{0.65, 1, palette::kText};
inline const TextStyle kNormal{0.75, 1, palette::kText};
inline const TextStyle kLabel{0.8, 2, palette::kText};
inline const TextStyle kTitle{1.05, 2, palette::kText};
}  // namespace text

}  // namespace teleopsim::render
