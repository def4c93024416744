#pragma once
// VehicleParams: every number of one vehicle, loaded from one YAML file per vehicle
// (vehicle/params/*.yaml, units in comments, source for each value) and validated in one
// place: LoadVehicleParams throws InputError naming the file and the field.
#include <string>

namespace teleopsim::vehicle {

struct VehicleParams {
  std::string name = "small_fwd_car";
  // Paper (Table I and Section III) values; the rest from public data, cited in the YAML.
  double mass_kg = 1180.0;          // total mass
  double yaw_inertia_kgm2 = 2066.0;
  double lf_m = 1.515, lr_m = 1.504;
  double aero_drag_n_per_mps2 = 0.4;  // C_Aero in F = C_Aero V^2
  double rolling_resistance = 0.025;
  // Geometry for SUMO and collision footprints.
  double length_m = 3.9, width_m = 1.7;
  double cg_to_front_bumper_m = 2.3;  // distance CG -> front bumper along the heading
  // Steering actuator at the road wheel (paper Section II-C).
  double steer_max_deg = 25.0, steer_rate_max_deg_s = 10.0;
  // Safe-stop deceleration for brake_to_stop [m/s^2].
  double safe_stop_decel_mps2 = 3.0;
  // ... remaining 14-dof parameters (suspension, tyres, inertias, cruise gains) are added by
  // the plant implementation; every one of them is read and validated by LoadVehicleParams.
};

// Throws teleopsim::InputError(path, "field.name", "what is wrong").
VehicleParams LoadVehicleParams(const std::string& path);

}  // namespace teleopsim::vehicle
