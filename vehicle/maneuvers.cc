// Manoeuvre definitions and metrics: see maneuvers.h.
#include "vehicle/maneuvers.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>

#include "common/errors.h"
#include "common/units.h"
#include "vehicle/actuators.h"
#include "vehicle/car.h"
#include "vehicle/single_track.h"

namespace teleopsim::vehicle {
namespace {

constexpr double kDt = 1e-3;      // plant step [s]
constexpr int kSampleEvery = 10;  // series at 100 Hz
constexpr double kG = 9.81;
constexpr double kStoppedMps = 1e-3;              // coast-down stop threshold
constexpr const char* kCmdLine = "command line";  // InputError "file" for CLI options

// A vehicle the manoeuvres can drive: the 14-dof Car, or the single-track model behind the
// same steer actuator and command semantics.
class ManeuverVehicle {
 public:
  virtual ~ManeuverVehicle() = default;
  virtual bool Step(const CarCommand& cmd, const Environment& env) = 0;
  virtual CarState State() const = 0;
  virtual double AeroSideForce() const { return 0.0; }
};

class Car14 final : public ManeuverVehicle {
 public:
  Car14(const VehicleParams& p, double v) : car_(p, 0, 0, 0, v) {}
  bool Step(const CarCommand& cmd, const Environment& env) override { return car_.Step(kDt, cmd, env); }
  CarState State() const override { return car_.State(); }
  double AeroSideForce() const override { return car_.outputs().aero_fy; }
  const Car& car() const { return car_; }

 private:
  Car car_;
};

// The paper's 9-state model, eq. (statesDot), with inputs from the same SteerActuator and a
// longitudinal law matching CarCommand: cruise a = a_ff + kp (v_ref - V) (the model's V' = a
// has no resistances, so P action holds the speed), coast a = -(f_r m g + C_Aero V^2)/m,
// brake_to_stop a = -safe_stop_decel. V is kept >= 0 (the model cannot reverse).
class SingleTrack final : public ManeuverVehicle {
 public:
  SingleTrack(const VehicleParams& p, double v) : p_(p), steer_(p) {
    st_ = SingleTrackParams::Paper();  // C_alpha, lambda from the paper's Table I
    st_.m = p.mass_kg;
    st_.Iz = p.yaw_inertia_kgm2;
    st_.lf = p.lf_m;
    st_.lr = p.lr_m;
    st_.c_aero = p.aero_drag_n_per_mps2;
    st_.f_roll = p.rolling_resistance;
    st_.brake_bias = p.brake_bias_front;
    for (double& xi : x_) xi = 0.0;
    x_[kSpeed] = v;
  }
  bool Step(const CarCommand& cmd, const Environment& env) override {
    const double mu = env.Friction(x_[kPosX], x_[kPosY]);
    double u[kStInputSize];
    u[kSteerRate] = cmd.steer_mode == CarCommand::SteerMode::kAngle
                        ? steer_.StepAngle(kDt, cmd.steer_angle_rad)
                        : steer_.StepRate(kDt, cmd.steer_rate_radps);
    const double v = x_[kSpeed];
    double a;
    if (cmd.brake_to_stop) {
      a = v > 0.0 ? -p_.safe_stop_decel_mps2 : 0.0;
    } else if (cmd.longitudinal_mode == CarCommand::LongitudinalMode::kTorque) {
      const double f = (cmd.drive_torque_nm - cmd.brake_torque_nm) / p_.tyre_rolling_radius_m;
      a = v > 0.0 || f > 0.0
              ? (f - p_.rolling_resistance * p_.mass_kg * kG - p_.aero_drag_n_per_mps2 * v * v) / p_.mass_kg
              : 0.0;
    } else {
      a = std::clamp(cmd.accel_ff_mps2 + p_.cruise_kp_per_s * (cmd.speed_ref_mps - v),
                     -p_.cruise_max_decel_mps2, p_.cruise_max_accel_mps2);
    }
    u[kAccel] = a;
    double next[kSt9Size];
    SingleTrack9Rk4Step<double>(st_, mu, x_, u, kDt, next);
    // Delta is the actuator's (identical up to round-off); V floored at 0.
    next[kDelta] = steer_.angle();
    next[kSpeed] = std::max(0.0, next[kSpeed]);
    for (int i = 0; i < kSt9Size; ++i) x_[i] = next[i];
    double xd[kSt9Size];
    SingleTrack9Derivative<double>(st_, mu, x_, u, xd);
    ay_ = x_[kSpeed] * (xd[kBeta] + x_[kYawRate]);
    ax_ = a;
    for (double xi : x_) {
      if (!std::isfinite(xi)) return false;
    }
    return true;
  }
  CarState State() const override {
    CarState s;
    s.x = x_[kPosX];
    s.y = x_[kPosY];
    s.yaw = x_[kYaw];
    s.vx = x_[kSpeed] * std::cos(x_[kBeta]);
    s.vy = x_[kSpeed] * std::sin(x_[kBeta]);
    s.yaw_rate = x_[kYawRate];
    s.ax = ax_;
    s.ay = ay_;
    s.steer = steer_.angle();
    s.steer_rate = steer_.rate();
    return s;
  }

 private:
  VehicleParams p_;
  SingleTrackParams st_;
  SteerActuator steer_;
  double x_[kSt9Size];
  double ax_ = 0.0, ay_ = 0.0;
};

// Wind from the left of a car heading east (+x): air moving towards -y, at full strength for
// x in [x0, x1], raised-cosine ramps of width `edge` outside.
class GustEnvironment final : public Environment {
 public:
  GustEnvironment(double mu, double wind_mps, double x0, double x1, double edge)
      : mu_(mu), w_(wind_mps), x0_(x0), x1_(x1), edge_(edge) {}
  double Friction(double, double) const override { return mu_; }
  Eigen::Vector2d Wind(double x, double) const override {
    double s = 0.0;
    if (x >= x0_ && x <= x1_) {
      s = 1.0;
    } else if (x > x0_ - edge_ && x < x0_) {
      s = 0.5 * (1.0 - std::cos(std::numbers::pi * (x - (x0_ - edge_)) / edge_));
    } else if (x > x1_ && x < x1_ + edge_) {
      s = 0.5 * (1.0 + std::cos(std::numbers::pi * (x - x1_) / edge_));
    }
    return Eigen::Vector2d(0.0, -w_ * s);
  }

 private:
  double mu_, w_, x0_, x1_, edge_;
};

std::unique_ptr<ManeuverVehicle> MakeVehicle(const ManeuverOptions& o, double v) {
  if (o.model == ManeuverModel::k14Dof) return std::make_unique<Car14>(o.params, v);
  return std::make_unique<SingleTrack>(o.params, v);
}

// Runs the vehicle for n steps with the command produced by cmd_at(step, state), recording
// the series. Returns false (and marks the result non-finite) on a non-finite state.
template <class CmdFn, class Env>
bool Drive(ManeuverVehicle& veh, const Env& env, int n, double t0, CmdFn cmd_at, ManeuverResult* res) {
  for (int k = 0; k < n; ++k) {
    const CarCommand cmd = cmd_at(k, veh.State());
    if (!veh.Step(cmd, env)) {
      res->finite = false;
      return false;
    }
    if ((k + 1) % kSampleEvery == 0) {
      const CarState s = veh.State();
      res->series.push_back(
          {t0 + (k + 1) * kDt, s.x, s.y, s.yaw, s.vx, s.vy, s.yaw_rate, s.ax, s.ay, s.steer, s.speed()});
    }
  }
  return true;
}

double MeanOver(const std::vector<ManeuverSample>& s, double t_from, double t_to,
                double ManeuverSample::*field) {
  double sum = 0.0;
  int n = 0;
  for (const ManeuverSample& r : s) {
    if (r.t_s >= t_from && r.t_s <= t_to) {
      sum += r.*field;
      ++n;
    }
  }
  return n > 0 ? sum / n : std::nan("");
}

// Linear bicycle steer for a_y at speed v (neutral estimate L a_y / V^2).
double NeutralSteer(const VehicleParams& p, double v, double ay) { return (p.lf_m + p.lr_m) * ay / (v * v); }

void StepSteer(const ManeuverOptions& o, double v, ManeuverResult* res) {
  auto veh = MakeVehicle(o, v);
  const UniformEnvironment env(o.mu);
  const double delta =
      o.steer_deg > 0 ? DegToRad(o.steer_deg) : NeutralSteer(o.params, v, 4.0);  // ISO: 4 m/s^2
  constexpr double kT0 = 2.0, kHold = 6.0;
  const int n = static_cast<int>((kT0 + kHold) / kDt);
  // Full-rate (1 ms) records for the timing metrics; the series is at 10 ms.
  std::vector<double> r_k, d_k;
  r_k.reserve(n);
  d_k.reserve(n);
  Drive(
      *veh, env, n, 0.0,
      [&](int k, const CarState& s) {
        r_k.push_back(s.yaw_rate);  // state at t = k dt
        d_k.push_back(s.steer);
        CarCommand c;
        c.speed_ref_mps = v;
        c.steer_angle_rad = k * kDt >= kT0 ? delta : 0.0;
        return c;
      },
      res);
  const double t_end = kT0 + kHold;
  const double r_ss = MeanOver(res->series, t_end - 1.0, t_end, &ManeuverSample::yaw_rate_radps);
  const double d_ss = MeanOver(res->series, t_end - 1.0, t_end, &ManeuverSample::steer_rad);
  double t50 = NAN, t90 = NAN, r_peak = 0.0, t_peak = NAN;
  for (std::size_t k = 0; k < r_k.size(); ++k) {
    const double t = k * kDt;
    if (std::isnan(t50) && d_k[k] >= 0.5 * d_ss) t50 = t;
    if (std::isnan(t90) && r_k[k] >= 0.9 * r_ss) t90 = t;
    if (r_k[k] > r_peak) {
      r_peak = r_k[k];
      t_peak = t;
    }
  }
  // Degrees by division (x / kRadPerDeg) in this file: RadToDeg(x) may differ in the last bit.
  res->metrics["steer_deg"] = d_ss / kRadPerDeg;
  res->metrics["yaw_rate_ss_radps"] = r_ss;
  res->metrics["yaw_rate_gain_per_s"] = r_ss / d_ss;
  res->metrics["lateral_accel_ss_mps2"] = MeanOver(res->series, t_end - 1.0, t_end, &ManeuverSample::ay_mps2);
  res->metrics["response_time_s"] = t90 - t50;
  res->metrics["peak_response_time_s"] = t_peak - t50;
  res->metrics["yaw_rate_overshoot"] = r_peak / r_ss - 1.0;
}

void SteadyCircle(const ManeuverOptions& o, double v_max, ManeuverResult* res) {
  const double kRadius = o.circle_radius_m;  // ISO 4138: >= 30 m; 40 m default
  constexpr double kLevel = 12.0;            // s per speed level
  constexpr double kLinearAy = 4.0;          // fit range [m/s^2]
  const VehicleParams& p = o.params;
  const double L = p.lf_m + p.lr_m;
  const UniformEnvironment env(o.mu);
  // Lateral-acceleration levels 0.5, 1.0, ... up to 0.8 mu g or v_max^2 / R.
  std::vector<double> levels;
  for (double ay = 0.5; ay <= std::min(0.8 * o.mu * kG, v_max * v_max / kRadius) + 1e-9; ay += 0.5) {
    levels.push_back(ay);
  }
  if (levels.size() < 3) {
    throw InputError(kCmdLine, "--speed-kmh",
                     "steady-circle needs at least 3 lateral-acceleration levels (0.5 m/s^2 apart, "
                     "up to V^2/R and 0.8 mu g); raise the speed or mu, or lower the radius");
  }
  const double v0 = std::sqrt(levels.front() * kRadius);
  auto veh = MakeVehicle(o, v0);
  // Curvature loop: delta = L/R + integral, integral' = ki (1/R - r/V) [rad/s per 1/m]; the
  // plant gain d(r/V)/d delta ~ 1/L, so ki = 2 L gives a 0.5 s closed-loop time constant.
  const double ki = 2.0 * L;
  double integral = 0.0;
  std::vector<double> fit_ay, fit_delta;
  double t0 = 0.0;
  for (const double ay_level : levels) {
    const double v = std::sqrt(ay_level * kRadius);
    const int n = static_cast<int>(kLevel / kDt);
    if (!Drive(
            *veh, env, n, t0,
            [&](int, const CarState& s) {
              const double vs = std::max(s.speed(), 1.0);
              integral += kDt * ki * (1.0 / kRadius - s.yaw_rate / vs);
              CarCommand c;
              c.speed_ref_mps = v;
              c.steer_angle_rad = L / kRadius + integral;
              return c;
            },
            res)) {
      return;
    }
    t0 += kLevel;
    const double ay = MeanOver(res->series, t0 - 3.0, t0, &ManeuverSample::ay_mps2);
    const double delta = MeanOver(res->series, t0 - 3.0, t0, &ManeuverSample::steer_rad);
    res->tables["level_speed_kmh"].push_back(MpsToKmh(v));
    res->tables["level_lateral_accel_mps2"].push_back(ay);
    res->tables["level_steer_deg"].push_back(delta / kRadPerDeg);
    if (ay <= kLinearAy) {
      fit_ay.push_back(ay);
      fit_delta.push_back(delta);
    }
  }
  // Least squares delta = a + K a_y.
  const double n = static_cast<double>(fit_ay.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < fit_ay.size(); ++i) {
    sx += fit_ay[i];
    sy += fit_delta[i];
    sxx += fit_ay[i] * fit_ay[i];
    sxy += fit_ay[i] * fit_delta[i];
  }
  const double K = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  res->metrics["understeer_gradient_rad_per_mps2"] = K;
  res->metrics["understeer_gradient_deg_per_g"] = K / kRadPerDeg * kG;
  res->metrics["steer_intercept_rad"] = (sy - K * sx) / n;  // ~ L / R (Ackermann)
  res->metrics["ackermann_steer_rad"] = L / kRadius;
  res->metrics["radius_m"] = kRadius;
  res->metrics["max_lateral_accel_mps2"] = levels.back();
}

void SineDwell(const ManeuverOptions& o, double v, ManeuverResult* res) {
  constexpr double kFreq = 0.7, kDwell = 0.5, kT0 = 1.0;
  const double amp = DegToRad(o.steer_deg > 0 ? o.steer_deg : 2.0);
  const double t_quarter3 = 0.75 / kFreq;
  const double t_end_steer = 1.0 / kFreq + kDwell;  // relative to kT0
  auto steer_at = [&](double t) {
    if (t < 0.0) return 0.0;
    if (t < t_quarter3) return amp * std::sin(2 * std::numbers::pi * kFreq * t);
    if (t < t_quarter3 + kDwell) return -amp;
    if (t < t_end_steer) return amp * std::sin(2 * std::numbers::pi * kFreq * (t - kDwell));
    return 0.0;
  };
  auto veh = MakeVehicle(o, v);
  const UniformEnvironment env(o.mu);
  const double t_total = kT0 + t_end_steer + 3.0;
  Drive(
      *veh, env, static_cast<int>(t_total / kDt), 0.0,
      [&](int k, const CarState&) {
        CarCommand c;
        c.speed_ref_mps = v;
        c.steer_angle_rad = steer_at(k * kDt - kT0);
        return c;
      },
      res);
  double r_peak = 0.0, ay_peak = 0.0, r_1 = NAN, r_175 = NAN, y_107 = NAN;
  const double t_cos = kT0 + t_end_steer;  // completion of steer
  for (const ManeuverSample& s : res->series) {
    // FMVSS 126 uses the second (largest after the dwell) yaw-rate peak; take the max |r|.
    r_peak = std::max(r_peak, std::abs(s.yaw_rate_radps));
    ay_peak = std::max(ay_peak, std::abs(s.ay_mps2));
    if (std::isnan(r_1) && s.t_s >= t_cos + 1.0) r_1 = std::abs(s.yaw_rate_radps);
    if (std::isnan(r_175) && s.t_s >= t_cos + 1.75) r_175 = std::abs(s.yaw_rate_radps);
    if (std::isnan(y_107) && s.t_s >= kT0 + 1.07) y_107 = s.y_m;
  }
  res->metrics["steer_amplitude_deg"] = amp / kRadPerDeg;
  res->metrics["max_yaw_rate_radps"] = r_peak;
  res->metrics["max_lateral_accel_mps2"] = ay_peak;
  res->metrics["yaw_rate_ratio_1s"] = r_peak > 0 ? r_1 / r_peak : 0.0;
  res->metrics["yaw_rate_ratio_1p75s"] = r_peak > 0 ? r_175 / r_peak : 0.0;
  res->metrics["lateral_displacement_1p07s_m"] = y_107;
}

void CoastDown(const ManeuverOptions& o, double v0, ManeuverResult* res) {
  auto veh = MakeVehicle(o, v0);
  const UniformEnvironment env(o.mu);
  CarCommand c;
  c.longitudinal_mode = CarCommand::LongitudinalMode::kTorque;
  constexpr double kMaxS = 300.0;
  double t_stop = NAN, x_stop = NAN;
  const int n = static_cast<int>(kMaxS / kDt);
  for (int k = 0; k < n; ++k) {
    if (!Drive(
            *veh, env, 1, k * kDt, [&](int, const CarState&) { return c; }, res))
      return;
    if (veh->State().vx < kStoppedMps) {
      t_stop = (k + 1) * kDt;
      x_stop = veh->State().x;
      break;
    }
  }
  const VehicleParams& p = o.params;
  const double F = p.rolling_resistance * p.mass_kg * kG, cA = p.aero_drag_n_per_mps2;
  double m_eff = p.mass_kg;
  if (o.model == ManeuverModel::k14Dof) {
    const double r = p.tyre_rolling_radius_m;
    m_eff += 4.0 * p.wheel_inertia_kgm2 / (r * r);
  }
  res->metrics["stop_time_s"] = t_stop;
  res->metrics["stop_distance_m"] = x_stop;
  if (cA > 0.0 && F > 0.0) {
    res->metrics["closed_form_stop_time_s"] = m_eff / std::sqrt(F * cA) * std::atan(v0 * std::sqrt(cA / F));
    res->metrics["closed_form_stop_distance_m"] = m_eff / (2 * cA) * std::log(1 + cA * v0 * v0 / F);
  }
  res->metrics["effective_mass_kg"] = m_eff;
}

void Standstill(const ManeuverOptions& o, ManeuverResult* res) {
  auto veh = MakeVehicle(o, 0.0);
  const UniformEnvironment env(o.mu);
  CarCommand c;
  c.longitudinal_mode = CarCommand::LongitudinalMode::kTorque;  // no brake: the tyres hold it
  double max_drift = 0.0, max_speed = 0.0;
  for (int k = 0; k < 10000; ++k) {
    if (!Drive(
            *veh, env, 1, k * kDt, [&](int, const CarState&) { return c; }, res))
      return;
    const CarState s = veh->State();
    max_drift = std::max(max_drift, std::hypot(s.x, s.y));
    max_speed = std::max(max_speed, s.speed());
  }
  res->metrics["max_drift_m"] = max_drift;
  res->metrics["max_speed_mps"] = max_speed;
  res->metrics["duration_s"] = 10.0;
}

void Crosswind(const ManeuverOptions& o, double v, ManeuverResult* res) {
  if (o.model != ManeuverModel::k14Dof) {
    throw InputError(kCmdLine, "--model",
                     "crosswind needs the 14dof model (the single-track model has no wind input)");
  }
  constexpr double kWindMps = KmhToMps(100.0), kX0 = 10.0, kLength = 20.0, kEdge = 2.0;
  const GustEnvironment env(o.mu, kWindMps, kX0, kX0 + kLength, kEdge);
  Car14 veh(o.params, v);
  double max_side = 0.0, max_drift = 0.0, max_r = 0.0, t_enter = NAN;
  const int n = static_cast<int>(((kX0 + kLength + 2 * kEdge) / v + 5.0) / kDt);
  CarCommand c;
  c.speed_ref_mps = v;
  c.steer_angle_rad = 0.0;
  for (int k = 0; k < n; ++k) {
    if (!Drive(
            veh, env, 1, k * kDt, [&](int, const CarState&) { return c; }, res))
      return;
    const CarState s = veh.State();
    if (std::isnan(t_enter) && s.x >= kX0 - kEdge) t_enter = (k + 1) * kDt;
    if (!std::isnan(t_enter) && (k + 1) * kDt <= t_enter + 5.0) {
      max_drift = std::max(max_drift, std::abs(s.y));
    }
    max_side = std::max(max_side, std::abs(veh.AeroSideForce()));
    max_r = std::max(max_r, std::abs(s.yaw_rate));
  }
  res->metrics["wind_kmh"] = MpsToKmh(kWindMps);
  res->metrics["gust_length_m"] = kLength;
  res->metrics["max_lateral_drift_m"] = max_drift;
  res->metrics["max_aero_side_force_n"] = max_side;
  res->metrics["max_yaw_rate_radps"] = max_r;
  res->metrics["final_heading_deg"] = veh.State().yaw / kRadPerDeg;
}

}  // namespace

ManeuverType ParseManeuverType(const std::string& name) {
  static const std::map<std::string, ManeuverType> kNames = {
      {"step-steer", ManeuverType::kStepSteer},  {"steady-circle", ManeuverType::kSteadyCircle},
      {"sine-dwell", ManeuverType::kSineDwell},  {"coast-down", ManeuverType::kCoastDown},
      {"standstill", ManeuverType::kStandstill}, {"crosswind", ManeuverType::kCrosswind}};
  const auto it = kNames.find(name);
  if (it == kNames.end()) {
    throw InputError(kCmdLine, "--type",
                     "unknown manoeuvre '" + name +
                         "' (step-steer, steady-circle, sine-dwell, coast-down, standstill, "
                         "crosswind)");
  }
  return it->second;
}

ManeuverModel ParseManeuverModel(const std::string& name) {
  if (name == "14dof") return ManeuverModel::k14Dof;
  if (name == "single-track") return ManeuverModel::kSingleTrack;
  throw InputError(kCmdLine, "--model", "unknown model '" + name + "' (14dof, single-track)");
}

std::string ManeuverTypeName(ManeuverType t) {
  switch (t) {
    case ManeuverType::kStepSteer:
      return "step-steer";
    case ManeuverType::kSteadyCircle:
      return "steady-circle";
    case ManeuverType::kSineDwell:
      return "sine-dwell";
    case ManeuverType::kCoastDown:
      return "coast-down";
    case ManeuverType::kStandstill:
      return "standstill";
    case ManeuverType::kCrosswind:
      return "crosswind";
  }
  return "?";
}

std::string ManeuverModelName(ManeuverModel m) {
  return m == ManeuverModel::k14Dof ? "14dof" : "single-track";
}

ManeuverResult RunManeuver(const ManeuverOptions& o) {
  ValidateVehicleParams(o.params, "--params");
  if (!(o.mu > 0.0 && o.mu <= 2.0)) throw InputError(kCmdLine, "--mu", "must be in (0, 2]");
  double speed_kmh = o.speed_kmh;
  if (speed_kmh < 0.0) {
    switch (o.type) {
      case ManeuverType::kStepSteer:
      case ManeuverType::kSineDwell:
      case ManeuverType::kSteadyCircle:
        speed_kmh = 80.0;
        break;  // ISO 7401 / FMVSS 126
      case ManeuverType::kCoastDown:
      case ManeuverType::kCrosswind:
        speed_kmh = 20.0;
        break;  // the paper's cruise speed
      case ManeuverType::kStandstill:
        speed_kmh = 0.0;
        break;
    }
  }
  if (!std::isfinite(speed_kmh) || speed_kmh > 250.0) {
    throw InputError(kCmdLine, "--speed-kmh", "must be in [0, 250]");
  }
  if (o.type != ManeuverType::kStandstill && speed_kmh < 5.0) {
    throw InputError(kCmdLine, "--speed-kmh", "must be >= 5 km/h for " + ManeuverTypeName(o.type));
  }
  if (!(o.circle_radius_m >= 10.0 && o.circle_radius_m <= 1000.0)) {
    throw InputError(kCmdLine, "--radius-m", "must be in [10, 1000] m");
  }
  if (o.steer_deg > o.params.steer_max_deg) {
    throw InputError(kCmdLine, "--steer-deg", "exceeds steer_max_deg of the vehicle");
  }
  ManeuverResult res;
  res.type = ManeuverTypeName(o.type);
  res.model = ManeuverModelName(o.model);
  res.speed_kmh = o.type == ManeuverType::kStandstill ? 0.0 : speed_kmh;
  res.mu = o.mu;
  const double v = KmhToMps(speed_kmh);
  switch (o.type) {
    case ManeuverType::kStepSteer:
      StepSteer(o, v, &res);
      break;
    case ManeuverType::kSteadyCircle:
      SteadyCircle(o, v, &res);
      break;
    case ManeuverType::kSineDwell:
      SineDwell(o, v, &res);
      break;
    case ManeuverType::kCoastDown:
      CoastDown(o, v, &res);
      break;
    case ManeuverType::kStandstill:
      Standstill(o, &res);
      break;
    case ManeuverType::kCrosswind:
      Crosswind(o, v, &res);
      break;
  }
  return res;
}

void WriteManeuverResult(const ManeuverResult& r, const std::string& vehicle_name, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir, "--out", "cannot create directory: " + ec.message());
  {
    const std::string path = dir + "/maneuver.csv";
    std::ofstream csv(path);
    if (!csv) throw InputError(path, "--out", "cannot write");
    csv << "t_s,x_m,y_m,yaw_rad,vx_mps,vy_mps,yaw_rate_radps,ax_mps2,ay_mps2,steer_rad,speed_mps\n";
    csv.precision(9);
    for (const ManeuverSample& s : r.series) {
      csv << s.t_s << ',' << s.x_m << ',' << s.y_m << ',' << s.yaw_rad << ',' << s.vx_mps << ',' << s.vy_mps
          << ',' << s.yaw_rate_radps << ',' << s.ax_mps2 << ',' << s.ay_mps2 << ',' << s.steer_rad << ','
          << s.speed_mps << '\n';
    }
  }
  nlohmann::json j;
  j["type"] = r.type;
  j["model"] = r.model;
  j["speed_kmh"] = r.speed_kmh;
  j["mu"] = r.mu;
  j["finite"] = r.finite;
  j["vehicle"] = vehicle_name;
  for (const auto& [key, value] : r.metrics) {
    if (std::isfinite(value)) {
      j[key] = value;
    } else {
      j[key] = nullptr;  // not reached (e.g. no stop within the time limit)
    }
  }
  for (const auto& [key, values] : r.tables) j[key] = values;
  const std::string path = dir + "/maneuver.json";
  std::ofstream out(path);
  if (!out) throw InputError(path, "--out", "cannot write");
  out << j.dump(2) << '\n';
}

}  // namespace teleopsim::vehicle
