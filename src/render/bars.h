#pragma once
// Grouped bar chart, mode by section (paper Fig. 10: RMS lateral deviation per section and
// mode, blue bars for SRPT). One group per section, one bar per mode in the colour of
// style.h, the value printed above each bar, optional error bars (sweeps: e.g. the 95 %
// confidence half-width). The y axis starts at 0 and covers the largest value + error.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace teleopsim::render {

struct BarGroup {
  std::string section;         // group label under the axis, e.g. "C"
  std::vector<double> values;  // one per mode, in the order of `modes`; NaN = no bar ("n/a")
  std::vector<double> errors;  // empty, or one per mode: error bar half-height (NaN = none)
};

struct BarsOptions {
  int width_px = 1600;
  int height_px = 900;
  std::string y_label = "RMS lateral deviation [m]";
  std::string x_label = "section";
};

cv::Mat DrawRmsBars(const std::vector<std::string>& modes, const std::vector<BarGroup>& groups,
                    const std::string& title, const BarsOptions& options = {});
void RenderRmsBars(const std::vector<std::string>& modes, const std::vector<BarGroup>& groups,
                   const std::string& png_path, const std::string& title, const BarsOptions& options = {});

}  // namespace teleopsim::render
