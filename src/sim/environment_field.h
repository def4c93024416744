#pragma once
// ScenarioEnvironment: the scenario's friction patches and wind zones as a
// vehicle::Environment. Each patch or zone is pre-computed at load into a weight raster
// w(x, y) in [0, 1] (0.25 m cells, bilinear lookup), so the per-wheel, per-RK-stage lookup
// in the plant costs a few multiplications instead of a path projection.
//   mu(x, y)   = base_mu, then for each patch i in order: mu += w_i (mu_i - mu)
//   wind(x, y) = sum_i w_i v_i
// A band patch has w = ramp(s) * ramp(lateral) around the lane centre line, a polygon
// w = ramp(signed distance to its boundary); each ramp is linear over blend_m centred on
// the edge, so friction is continuous ("blended at patch edges", issue 2).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "src/sim/scenario.h"
#include "teleop/path.h"
#include "vehicle/environment.h"

namespace teleopsim::sim {

class WeightRaster {
 public:
  WeightRaster() = default;
  // Samples weight(x, y) on cells of `cell` metres covering box.
  template <class F>
  static WeightRaster Build(const Eigen::AlignedBox2d& box, double cell, F&& weight);
  double Sample(double x, double y) const;
  const Eigen::AlignedBox2d& box() const { return box_; }

 private:
  Eigen::AlignedBox2d box_;
  double cell_ = 0.25;
  int nx_ = 0, ny_ = 0;
  std::vector<float> w_;
};

class ScenarioEnvironment final : public vehicle::Environment {
 public:
  ScenarioEnvironment(const Scenario& sc, const teleop::ReferencePath& centre_line);
  double Friction(double x, double y) const override;
  Eigen::Vector2d Wind(double x, double y) const override;

  // Outlines for rendering: the polygon, or the band's outline along the centre line.
  struct Outline {
    std::vector<Eigen::Vector2d> polygon;
    double mu = 0;
    Eigen::Vector2d wind = Eigen::Vector2d::Zero();
  };
  const std::vector<Outline>& FrictionOutlines() const { return friction_outlines_; }
  const std::vector<Outline>& WindOutlines() const { return wind_outlines_; }

 private:
  double base_mu_;
  std::vector<std::pair<WeightRaster, double>> friction_;
  std::vector<std::pair<WeightRaster, Eigen::Vector2d>> wind_;
  std::vector<Outline> friction_outlines_, wind_outlines_;
};

}  // namespace teleopsim::sim
