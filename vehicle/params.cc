// LoadVehicleParams / ValidateVehicleParams: the one place vehicle parameter files are read
// and checked. Keys are flat and spelled like the VehicleParams fields.
#include "vehicle/params.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "common/errors.h"
#include "vehicle/param_file.h"

namespace teleopsim::vehicle {
namespace {

using param_file::kInf;
using param_file::Num;
using ScalarField = param_file::ScalarField<VehicleParams>;

// Each scalar field with the physical lower bound it must exceed (strictly, unless
// allow_equal_lo) and an inclusive upper bound.
const std::vector<ScalarField>& ScalarFields() {
  static const std::vector<ScalarField> fields = {
      {"mass_kg", &VehicleParams::mass_kg, 0, false, kInf},
      {"yaw_inertia_kgm2", &VehicleParams::yaw_inertia_kgm2, 0, false, kInf},
      {"lf_m", &VehicleParams::lf_m, 0, false, kInf},
      {"lr_m", &VehicleParams::lr_m, 0, false, kInf},
      {"aero_drag_n_per_mps2", &VehicleParams::aero_drag_n_per_mps2, 0, true, kInf},
      {"rolling_resistance", &VehicleParams::rolling_resistance, 0, true, 0.5},
      {"length_m", &VehicleParams::length_m, 0, false, kInf},
      {"width_m", &VehicleParams::width_m, 0, false, kInf},
      {"cg_to_front_bumper_m", &VehicleParams::cg_to_front_bumper_m, 0, false, kInf},
      {"steer_max_deg", &VehicleParams::steer_max_deg, 0, false, 89.0},
      {"steer_rate_max_deg_s", &VehicleParams::steer_rate_max_deg_s, 0, false, kInf},
      {"safe_stop_decel_mps2", &VehicleParams::safe_stop_decel_mps2, 0, false, 15.0},
      {"cg_height_m", &VehicleParams::cg_height_m, 0, false, kInf},
      {"track_front_m", &VehicleParams::track_front_m, 0, false, kInf},
      {"track_rear_m", &VehicleParams::track_rear_m, 0, false, kInf},
      {"roll_inertia_kgm2", &VehicleParams::roll_inertia_kgm2, 0, false, kInf},
      {"pitch_inertia_kgm2", &VehicleParams::pitch_inertia_kgm2, 0, false, kInf},
      {"unsprung_mass_front_kg", &VehicleParams::unsprung_mass_front_kg, 0, false, kInf},
      {"unsprung_mass_rear_kg", &VehicleParams::unsprung_mass_rear_kg, 0, false, kInf},
      {"spring_rate_front_n_per_m", &VehicleParams::spring_rate_front_n_per_m, 0, false, kInf},
      {"spring_rate_rear_n_per_m", &VehicleParams::spring_rate_rear_n_per_m, 0, false, kInf},
      {"damper_front_ns_per_m", &VehicleParams::damper_front_ns_per_m, 0, false, kInf},
      {"damper_rear_ns_per_m", &VehicleParams::damper_rear_ns_per_m, 0, false, kInf},
      {"arb_front_nm_per_rad", &VehicleParams::arb_front_nm_per_rad, 0, true, kInf},
      {"arb_rear_nm_per_rad", &VehicleParams::arb_rear_nm_per_rad, 0, true, kInf},
      {"tyre_vertical_stiffness_n_per_m", &VehicleParams::tyre_vertical_stiffness_n_per_m, 0, false, kInf},
      {"tyre_vertical_damping_ns_per_m", &VehicleParams::tyre_vertical_damping_ns_per_m, 0, true, kInf},
      {"tyre_unloaded_radius_m", &VehicleParams::tyre_unloaded_radius_m, 0, false, kInf},
      {"tyre_rolling_radius_m", &VehicleParams::tyre_rolling_radius_m, 0, false, kInf},
      {"wheel_inertia_kgm2", &VehicleParams::wheel_inertia_kgm2, 0, false, kInf},
      {"tyre_nominal_load_n", &VehicleParams::tyre_nominal_load_n, 0, false, kInf},
      {"tyre_cornering_stiffness_pky1", &VehicleParams::tyre_cornering_stiffness_pky1, 0, false, kInf},
      {"tyre_cornering_stiffness_pky2", &VehicleParams::tyre_cornering_stiffness_pky2, 0, false, kInf},
      {"tyre_slip_stiffness_per_load", &VehicleParams::tyre_slip_stiffness_per_load, 0, false, kInf},
      {"tyre_shape_lateral", &VehicleParams::tyre_shape_lateral, 0, false, 2.0},
      {"tyre_shape_longitudinal", &VehicleParams::tyre_shape_longitudinal, 0, false, 2.0},
      // E <= 1 keeps the Magic Formula monotone up to its peak (Pacejka 2012, sec. 4.3.2).
      {"tyre_curvature_lateral", &VehicleParams::tyre_curvature_lateral, -10, true, 1.0},
      {"tyre_curvature_longitudinal", &VehicleParams::tyre_curvature_longitudinal, -10, true, 1.0},
      {"tyre_combined_bx_alpha", &VehicleParams::tyre_combined_bx_alpha, 0, true, kInf},
      {"tyre_combined_by_kappa", &VehicleParams::tyre_combined_by_kappa, 0, true, kInf},
      {"tyre_relaxation_lateral_m", &VehicleParams::tyre_relaxation_lateral_m, 0, false, kInf},
      {"tyre_relaxation_longitudinal_m", &VehicleParams::tyre_relaxation_longitudinal_m, 0, false, kInf},
      {"tyre_low_speed_mps", &VehicleParams::tyre_low_speed_mps, 0, false, kInf},
      {"tyre_low_speed_damping_long_ns_per_m", &VehicleParams::tyre_low_speed_damping_long_ns_per_m, 0, true,
       kInf},
      {"tyre_low_speed_damping_lat_ns_per_m", &VehicleParams::tyre_low_speed_damping_lat_ns_per_m, 0, true,
       kInf},
      {"air_density_kgpm3", &VehicleParams::air_density_kgpm3, 0, false, kInf},
      {"side_area_m2", &VehicleParams::side_area_m2, 0, true, kInf},
      {"cp_ahead_of_cg_m", &VehicleParams::cp_ahead_of_cg_m, -kInf, false, kInf},
      {"max_drive_torque_nm", &VehicleParams::max_drive_torque_nm, 0, true, kInf},
      {"max_drive_power_w", &VehicleParams::max_drive_power_w, 0, true, kInf},
      {"max_brake_torque_nm", &VehicleParams::max_brake_torque_nm, 0, true, kInf},
      {"brake_bias_front", &VehicleParams::brake_bias_front, 0, true, 1.0},
      {"cruise_kp_per_s", &VehicleParams::cruise_kp_per_s, 0, true, kInf},
      {"cruise_ki_per_s2", &VehicleParams::cruise_ki_per_s2, 0, true, kInf},
      {"cruise_tracking_time_s", &VehicleParams::cruise_tracking_time_s, 0, false, kInf},
      {"cruise_max_accel_mps2", &VehicleParams::cruise_max_accel_mps2, 0, false, kInf},
      {"cruise_max_decel_mps2", &VehicleParams::cruise_max_decel_mps2, 0, false, kInf},
      {"steer_servo_gain_per_s", &VehicleParams::steer_servo_gain_per_s, 0, false, kInf},
      {"tcs_slip_threshold", &VehicleParams::tcs_slip_threshold, 0, false, 1.0},
      {"tcs_slip_band", &VehicleParams::tcs_slip_band, 0, false, 1.0},
      {"abs_slip_threshold", &VehicleParams::abs_slip_threshold, 0, false, 1.0},
      {"abs_release_time_s", &VehicleParams::abs_release_time_s, 0, false, kInf},
      {"abs_apply_time_s", &VehicleParams::abs_apply_time_s, 0, false, kInf},
      {"abs_min_speed_mps", &VehicleParams::abs_min_speed_mps, 0, true, kInf},
  };
  return fields;
}

constexpr const char* kTableDeg = "side_force_table_deg";
constexpr const char* kTableCoeff = "side_force_table_coeff";

std::vector<double> ReadList(const YAML::Node& node, const std::string& file, const std::string& key) {
  if (!node.IsSequence()) throw InputError(file, key, "must be a list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < node.size(); ++i) {
    try {
      out.push_back(node[i].as<double>());
    } catch (const YAML::Exception&) {
      throw InputError(file, key + "[" + std::to_string(i) + "]", "must be a number");
    }
  }
  return out;
}

}  // namespace

void ValidateVehicleParams(const VehicleParams& p, const std::string& file) {
  param_file::CheckFields(p, ScalarFields(), file);
  // Cross-field physics.
  const double unsprung = 2 * (p.unsprung_mass_front_kg + p.unsprung_mass_rear_kg);
  if (unsprung >= 0.5 * p.mass_kg) {
    throw InputError(file, "unsprung_mass_front_kg",
                     "four unsprung masses (" + Num(unsprung) + " kg) must be < half of mass_kg");
  }
  if (p.tyre_rolling_radius_m > p.tyre_unloaded_radius_m) {
    throw InputError(file, "tyre_rolling_radius_m", "must be <= tyre_unloaded_radius_m");
  }
  if (p.cg_height_m <= p.tyre_unloaded_radius_m * 0.5) {
    throw InputError(file, "cg_height_m", "must be above half the wheel radius");
  }
  const auto& deg = p.side_force_table_deg;
  const auto& cs = p.side_force_table_coeff;
  if (deg.size() < 2) throw InputError(file, kTableDeg, "needs at least 2 entries");
  if (deg.size() != cs.size()) {
    throw InputError(file, kTableCoeff, "must have as many entries as " + std::string(kTableDeg));
  }
  if (deg.front() != 0.0 || deg.back() != 180.0) {
    throw InputError(file, kTableDeg, "must run from 0 to 180 deg");
  }
  for (std::size_t i = 0; i < deg.size(); ++i) {
    if (!std::isfinite(deg[i]) || !std::isfinite(cs[i])) {
      throw InputError(file, std::string(kTableDeg) + "[" + std::to_string(i) + "]", "not finite");
    }
    if (i > 0 && deg[i] <= deg[i - 1]) {
      throw InputError(file, std::string(kTableDeg) + "[" + std::to_string(i) + "]",
                       "angles must increase strictly");
    }
    if (cs[i] < 0.0) {
      throw InputError(file, std::string(kTableCoeff) + "[" + std::to_string(i) + "]",
                       "side-force coefficient must be >= 0 (its sign follows the wind)");
    }
  }
  if (cs.front() != 0.0 || cs.back() != 0.0) {
    throw InputError(file, kTableCoeff, "must be 0 at 0 and 180 deg (no side force head/tail wind)");
  }
}

VehicleParams LoadVehicleParams(const std::string& path) {
  const YAML::Node root = param_file::LoadMapping(path, "vehicle parameter file");

  VehicleParams p;
  std::set<std::string> known = {"name", kTableDeg, kTableCoeff};
  for (const ScalarField& f : ScalarFields()) known.insert(f.key);
  param_file::CheckKeys(root, known, path);
  if (root["name"]) {
    try {
      p.name = root["name"].as<std::string>();
    } catch (const YAML::Exception&) {
      throw InputError(path, "name", "must be a string");
    }
  }
  for (const ScalarField& f : ScalarFields()) p.*(f.member) = param_file::ReadNumber(root, f.key, path);
  if (!root[kTableDeg]) throw InputError(path, kTableDeg, "missing");
  if (!root[kTableCoeff]) throw InputError(path, kTableCoeff, "missing");
  p.side_force_table_deg = ReadList(root[kTableDeg], path, kTableDeg);
  p.side_force_table_coeff = ReadList(root[kTableCoeff], path, kTableCoeff);
  ValidateVehicleParams(p, path);
  return p;
}

std::string DefaultParamsPath(const std::string& source_dir) {
  return source_dir + "/vehicle/params/small_fwd_car.yaml";
}

}  // namespace teleopsim::vehicle
