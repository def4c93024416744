#pragma once
// The stability map's chart (`teleopsim map stability`, docs/results.md "The stability
// map"): critical mean downlink delay against speed, one line per mode in its colour. A
// found critical delay is a dot at the bracket's midpoint with a vertical bar over the bracket
// [drivable, not drivable]; a mode that fails already at the range's lowest delay is an open
// triangle pointing down at that delay, one that still drives at the highest an open triangle
// pointing up at it (outside the range: no number). The paper's operating point (its speed
// and mean delay) is a black star, labelled.
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

namespace teleopsim::render {

struct StabilityPoint {
  double speed_kmh = 0;
  enum class Kind { kFound, kBelowRange, kAboveRange, kIncomplete } kind = Kind::kFound;
  double value_ms = 0;          // the critical mean delay (kFound) or the range end
  double lo_ms = 0, hi_ms = 0;  // the bracket (kFound), mean delays
};

struct StabilitySeries {
  std::string mode;
  std::vector<StabilityPoint> points;  // by speed
};

struct StabilityChart {
  std::string title;
  std::vector<StabilitySeries> series;
  double range_lo_ms = 0, range_hi_ms = 1;  // mean delays of the search range
  std::optional<double> operating_speed_kmh, operating_delay_ms;
  std::string operating_label;
  std::string footnote;
  int width_px = 1400, height_px = 900;
};

cv::Mat DrawStabilityChart(const StabilityChart& chart);

}  // namespace teleopsim::render
