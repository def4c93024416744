#pragma once
// ReferencePath: an arc-length parameterised planar curve with heading and curvature, and
// the Frenet projection of any point onto it. Pure geometry (Eigen only): the scenario layer
// builds it from SUMO lane shapes; the Stanley operator, the pose selector and the metrics
// all read it. It lives in teleop/ (not src/) because the operator models need it and
// teleop/ may not depend on src/ (docs/architecture.md).
//
// Samples are spaced at most `spacing` apart; between samples position is interpolated
// linearly and heading/curvature linearly in s. Lateral deviation is positive to the left of
// the direction of travel.
#include <Eigen/Core>
#include <functional>
#include <limits>
#include <vector>

namespace teleopsim::teleop {

struct PathSample {
  double s = 0, x = 0, y = 0, heading = 0, curvature = 0;
};

struct PathProjection {
  double s = 0;          // distance along the reference D [m]
  double lateral = 0;    // signed lateral deviation [m], + left
  double heading = 0;    // path heading at s [rad]
  double curvature = 0;  // [1/m]
  std::size_t segment = 0;
};

class ReferencePath {
 public:
  ReferencePath() = default;
  // Resamples the polyline (consecutive duplicates removed) every <= spacing metres.
  // smoothing_m > 0 applies a moving-average of that arc-length window to the points first
  // (kills the kinks of SUMO lane shapes at junctions so curvature is usable).
  static ReferencePath FromPolyline(const std::vector<Eigen::Vector2d>& points, double spacing = 0.25,
                                    double smoothing_m = 0.0);
  // Takes samples as they are (position, heading and curvature from an analytic curve, e.g.
  // the cubic B-spline of SmoothInTube, teleop/reference_smoothing.h) instead of finite
  // differences. Checks: at least two samples, all finite, s[0] = 0 and s strictly increasing.
  static ReferencePath FromSamples(std::vector<PathSample> samples);
  // Shifts every sample laterally by offset(s) (left positive), e.g. a double lane change.
  ReferencePath WithLateralOffset(const std::function<double(double)>& offset) const;

  double Length() const;
  bool Empty() const { return samples_.empty(); }
  const std::vector<PathSample>& Samples() const { return samples_; }
  PathSample At(double s) const;  // clamped to [0, Length()]

  // Closest point. With s_hint finite the search is restricted to [s_hint - window,
  // s_hint + window], so a path that passes near itself is not mis-projected.
  PathProjection Project(const Eigen::Vector2d& p, double s_hint = std::numeric_limits<double>::quiet_NaN(),
                         double window = 30.0) const;

 private:
  std::vector<PathSample> samples_;
};

}  // namespace teleopsim::teleop
