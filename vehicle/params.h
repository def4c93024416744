#pragma once
// VehicleParams: every number of one vehicle, loaded from one YAML file per vehicle
// (vehicle/params/*.yaml, units in comments, source for each value) and validated in one
// place: LoadVehicleParams throws InputError naming the file and the field.
//
// Each YAML key is spelled exactly like the field below (flat mapping), so an error message
// such as "small_fwd_car.yaml: mass_kg: must be > 0" names the key to fix. The defaults here
// equal vehicle/params/small_fwd_car.yaml; that file is the one place the values are
// justified (source per value), except the paper's Table I values, which come from
// vehicle/paper_table1.h (tests/vehicle/params_test.cc checks the file's "Table I" lines
// against it). Tests that need a car without a file use the defaults.
#include <string>
#include <vector>

#include "vehicle/paper_table1.h"

namespace teleopsim::vehicle {

struct VehicleParams {
  std::string name = "small_fwd_car";
  // Paper (Table I and Section III) values; the rest from public data, cited in the YAML.
  double mass_kg = paper_table1::kMassKg;  // total mass
  double yaw_inertia_kgm2 = paper_table1::kYawInertiaKgm2;
  double lf_m = paper_table1::kLfM, lr_m = paper_table1::kLrM;
  double aero_drag_n_per_mps2 = paper_table1::kAeroDragNPerMps2;  // C_Aero in F = C_Aero V^2
  double rolling_resistance = paper_table1::kRollingResistance;
  // Geometry for SUMO and collision footprints.
  double length_m = 3.9, width_m = 1.7;
  double cg_to_front_bumper_m = 2.3;  // distance CG -> front bumper along the heading
  // Steering actuator at the road wheel (paper Section II-C).
  double steer_max_deg = 25.0, steer_rate_max_deg_s = 10.0;
  // Safe-stop deceleration for brake_to_stop [m/s^2].
  double safe_stop_decel_mps2 = 3.0;

  // ---- 14-dof plant (added by the plant implementation; see small_fwd_car.yaml) ----
  // Body.
  double cg_height_m = 0.54;  // whole-car CG above ground at rest
  double track_front_m = 1.46, track_rear_m = 1.44;
  double roll_inertia_kgm2 = 420.0;    // sprung mass about its CG, x axis
  double pitch_inertia_kgm2 = 1850.0;  // sprung mass about its CG, y axis
  // Unsprung masses, one corner each [kg].
  double unsprung_mass_front_kg = 38.0, unsprung_mass_rear_kg = 33.0;
  // Suspension at the wheel (wheel rates) [N/m], dampers [N s/m], anti-roll bars [N m/rad].
  double spring_rate_front_n_per_m = 21000.0, spring_rate_rear_n_per_m = 18000.0;
  double damper_front_ns_per_m = 1900.0, damper_rear_ns_per_m = 1600.0;
  double arb_front_nm_per_rad = 9000.0, arb_rear_nm_per_rad = 2000.0;
  // Tyre vertical, wheel spin.
  double tyre_vertical_stiffness_n_per_m = 220000.0;
  double tyre_vertical_damping_ns_per_m = 150.0;
  double tyre_unloaded_radius_m = 0.300;
  double tyre_rolling_radius_m = 0.295;  // effective rolling radius R_e
  double wheel_inertia_kgm2 = 1.0;       // spin inertia per wheel (incl. driveline share)
  // Magic Formula (Pacejka), road friction mu from the Environment scales the peak D = mu Fz.
  double tyre_nominal_load_n = 4000.0;                              // Fz0
  double tyre_cornering_stiffness_pky1 = 17.0;                      // C_alpha_max = pky1 * Fz0 [N/rad]
  double tyre_cornering_stiffness_pky2 = 1.8;                       // load at the max, in units of Fz0
  double tyre_slip_stiffness_per_load = 20.0;                       // C_kappa = value * Fz [N per unit slip]
  double tyre_shape_lateral = 1.3, tyre_shape_longitudinal = 1.65;  // C_y, C_x
  double tyre_curvature_lateral = -0.6, tyre_curvature_longitudinal = -0.5;  // E_y, E_x
  double tyre_combined_bx_alpha = 10.0;  // cosine weighting G_xa = 1/sqrt(1+(B tan a)^2)
  double tyre_combined_by_kappa = 8.0;   // G_yk = 1/sqrt(1+(B kappa)^2)
  double tyre_relaxation_lateral_m = paper_table1::kRelaxationLengthM;  // sigma_alpha (paper lambda)
  double tyre_relaxation_longitudinal_m = 0.15;                         // sigma_kappa
  double tyre_low_speed_mps = 2.0;  // damping fades out from 0 to this speed
  double tyre_low_speed_damping_long_ns_per_m = 3000.0;
  double tyre_low_speed_damping_lat_ns_per_m = 6000.0;
  // Aerodynamics: drag C_Aero V_rel^2 along the relative air velocity; side force
  // 0.5 rho A_side C_s(beta_w) V_rel^2 with the table below; acting at cp_ahead_of_cg_m.
  double air_density_kgpm3 = 1.225;
  double side_area_m2 = 4.5;
  double cp_ahead_of_cg_m = 0.35;
  std::vector<double> side_force_table_deg = {0, 10, 20, 30, 45, 60, 90, 120, 150, 180};
  std::vector<double> side_force_table_coeff = {0, 0.25, 0.45, 0.60, 0.75, 0.85, 0.90, 0.80, 0.45, 0};
  // Powertrain and brakes (front-wheel drive, open differential).
  double max_drive_torque_nm = 1800.0;  // at the front axle, sum of both wheels
  double max_drive_power_w = 55000.0;
  double max_brake_torque_nm = 4500.0;                      // sum of four wheels
  double brake_bias_front = paper_table1::kBrakeBiasFront;  // paper gamma
  // PI cruise control (paper Section III): a = a_ff + kp e + integral, anti-windup by
  // back-calculation (tracking) with time constant cruise_tracking_time_s.
  double cruise_kp_per_s = 0.8;
  double cruise_ki_per_s2 = 0.15;
  double cruise_tracking_time_s = 1.0;
  double cruise_max_accel_mps2 = 2.5;
  double cruise_max_decel_mps2 = 6.0;
  // Steering servo: delta_dot = clamp(gain (target - delta), +-rate_max).
  double steer_servo_gain_per_s = 20.0;
  // Slip control (standard equipment: ABS, traction control), on the wheels' kinematic slip
  // ratio. TCS: engine torque factor clamp(1 - (slip - threshold) / band, 0, 1) by the
  // worse front wheel. ABS, per wheel above abs_min_speed_mps: a brake-pressure factor that
  // falls to 0 in abs_release_time_s while |slip| > threshold and rises to 1 in
  // abs_apply_time_s otherwise (release/re-apply cycling, as a real ABS modulator does).
  double tcs_slip_threshold = 0.05, tcs_slip_band = 0.15;
  double abs_slip_threshold = 0.05;
  double abs_release_time_s = 0.05, abs_apply_time_s = 0.2;
  double abs_min_speed_mps = 2.0;
};

// Throws teleopsim::InputError(path, "field.name", "what is wrong").
VehicleParams LoadVehicleParams(const std::string& path);

// Checks every field of p (positivity, ranges, table shape); throws InputError(file, field,
// ...) on the first bad one. LoadVehicleParams calls it; callers that build params in code
// (tests, sweeps) may call it too.
void ValidateVehicleParams(const VehicleParams& p, const std::string& file = "");

// Path of the shipped default parameter file (vehicle/params/small_fwd_car.yaml), given the
// source tree root.
std::string DefaultParamsPath(const std::string& source_dir);

}  // namespace teleopsim::vehicle
