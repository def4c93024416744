#pragma once
// Environment seen by the plant at each contact patch and at the body: road friction
// mu(x, y) and the wind velocity (x, y) in the world frame. The scenario layer (src/)
// implements these from friction patches and wind zones; tests use UniformEnvironment.
#include <Eigen/Core>

namespace teleopsim::vehicle {

class Environment {
 public:
  virtual ~Environment() = default;
  // Road friction coefficient at world point (x, y) [-]; the tyre scales its peak by it.
  virtual double Friction(double x, double y) const = 0;
  // Velocity of the air mass at (x, y) in the world frame [m/s] (x east, y north).
  // A wind "from the north-west at 100 km/h" is a vector pointing south-east of 27.8 m/s.
  virtual Eigen::Vector2d Wind(double x, double y) const = 0;
};

class UniformEnvironment final : public Environment {
 public:
  explicit UniformEnvironment(double mu = 1.0, Eigen::Vector2d wind = Eigen::Vector2d::Zero())
      : mu_(mu), wind_(wind) {}
  double Friction(double, double) const override { return mu_; }
  Eigen::Vector2d Wind(double, double) const override { return wind_; }

 private:
  double mu_;
  Eigen::Vector2d wind_;
};

}  // namespace teleopsim::vehicle
