# Small front-wheel-drive passenger car for the 14-dof plant (vehicle/plant14.h).
# Every value: [unit]  source. "paper" = the paper (docs/architecture.md; Table I, Section
# III); the Table I values are also in vehicle/paper_table1.h, and
# tests/vehicle/params_test.cc checks that every line citing "Table I" here agrees with it.
# "note" = docs/vehicle.md, "Parameter ranges" (ranges gathered from the CommonRoad Ford
# Escort 1226 kg FWD data set, the Chrono sedan and the MathWorks 14DOF defaults);
# "Pacejka" = H. B. Pacejka, Tire and Vehicle Dynamics, 3rd ed., 2012;
# "Hucho" = W.-H. Hucho, Aerodynamics of Road Vehicles, 4th ed., SAE 1998.
# Where a value is chosen inside a range, the reason is given. Keys are flat and spelled
# like the VehicleParams fields (vehicle/params.h); all keys are required.
name: small_fwd_car

# --- paper, Table I ---
mass_kg: 1180.0                # [kg] paper Table I
yaw_inertia_kgm2: 2066.0       # [kg m^2] paper Table I
lf_m: 1.515                    # [m] CG -> front axle, paper Table I
lr_m: 1.504                    # [m] CG -> rear axle, paper Table I
aero_drag_n_per_mps2: 0.4      # [N/(m/s)^2] C_Aero, paper Table I (= Cd A 0.653 m^2 at 1.225 kg/m^3)
rolling_resistance: 0.025      # [-] f_V, paper Table I
brake_bias_front: 0.6          # [-] gamma, share of brake torque on the front axle, paper Table I

# --- footprint (SUMO, collisions) ---
length_m: 3.9                  # [m] small hatchback (Ford Escort-class 4.0 m, Fiesta 3.9 m), note
width_m: 1.7                   # [m] same class
cg_to_front_bumper_m: 2.3      # [m] lf 1.515 + front overhang ~0.8 m (same class)

# --- steering actuator, paper Section II-C ---
steer_max_deg: 25.0            # [deg] road-wheel angle limit, paper
steer_rate_max_deg_s: 10.0     # [deg/s] road-wheel rate limit, paper
steer_servo_gain_per_s: 20.0   # [1/s] position-servo gain: 20 rad/s = 3.2 Hz small-signal bandwidth (EPS position loops 2-5 Hz); larger errors are rate-limited
safe_stop_decel_mps2: 3.0      # [m/s^2] comfortable emergency stop (0.3 g)

# --- body ---
cg_height_m: 0.54              # [m] note: 0.52-0.56 m
track_front_m: 1.46            # [m] note: 1.39-1.47 m
track_rear_m: 1.44             # [m] note: 1.39-1.47 m
roll_inertia_kgm2: 420.0       # [kg m^2] sprung, about CG; note: Ixx 330-500
pitch_inertia_kgm2: 1850.0     # [kg m^2] sprung, about CG; note: Iyy 1800-1950
unsprung_mass_front_kg: 38.0   # [kg] per corner; note: 30-45 (front carries the drive shafts, brakes)
unsprung_mass_rear_kg: 33.0    # [kg] per corner; note: 30-45

# --- suspension (rates at the wheel) ---
spring_rate_front_n_per_m: 21000.0  # [N/m] note: 20-25 kN/m; ride 1.4 Hz front with tyre in series
spring_rate_rear_n_per_m: 18000.0   # [N/m] note range, softer rear as usual for FWD hatchbacks (ride 1.3 Hz)
damper_front_ns_per_m: 1900.0       # [N s/m] note: 1.5-2.5 kN s/m; body damping ratio ~0.4
damper_rear_ns_per_m: 1600.0        # [N s/m] note: 1.5-2.5 kN s/m
arb_front_nm_per_rad: 9000.0        # [N m/rad] anti-roll bar; with the springs total roll stiffness 52 kN m/rad, 60 % front (note: 45-60 kN m/rad, ~60 % front)
arb_rear_nm_per_rad: 2000.0         # [N m/rad] see above

# --- tyre vertical, wheel ---
tyre_vertical_stiffness_n_per_m: 220000.0  # [N/m] note: 190-260 kN/m
tyre_vertical_damping_ns_per_m: 150.0      # [N s/m] small structural damping (MathWorks 14DOF default order of magnitude, note)
tyre_unloaded_radius_m: 0.300              # [m] note: ~0.30-0.31 (175/65 R14: 0.29-0.30 m)
tyre_rolling_radius_m: 0.295               # [m] effective radius ~ R0 - deflection/3 (Pacejka sec. 9.2), deflection ~13 mm
wheel_inertia_kgm2: 1.0                    # [kg m^2] per wheel; note: 0.9-1.2 (and its coast-down figures use 1.0)

# --- Magic Formula (Pacejka sec. 4.3); road friction mu scales the peak D = mu Fz ---
tyre_nominal_load_n: 4000.0           # [N] Fz0, Pacejka's reference passenger-car tyre load
tyre_cornering_stiffness_pky1: 17.0   # [1/rad] C_alpha = pky1 Fz0 sin(2 atan(Fz/(pky2 Fz0))): 47 kN/rad per tyre at the static 2.9 kN (Pacejka MF-Tyre PKY1 ~15-21)
tyre_cornering_stiffness_pky2: 1.8    # [-] load of max cornering stiffness / Fz0 (Pacejka PKY2 ~1.5-2)
tyre_slip_stiffness_per_load: 20.0    # [-] C_kappa / Fz (Pacejka: ~20 for passenger tyres)
tyre_shape_lateral: 1.3               # [-] C_y, note and Pacejka
tyre_shape_longitudinal: 1.65         # [-] C_x, note and Pacejka
tyre_curvature_lateral: -0.6          # [-] E_y, Pacejka typical -1..0 (gentle fall-off past the peak)
tyre_curvature_longitudinal: -0.5     # [-] E_x, Pacejka typical -1..0
tyre_combined_bx_alpha: 10.0          # [-] combined-slip weighting of Fx by slip angle (Pacejka eq. 4.E54 rBx1 ~ 8-13, C = 1)
tyre_combined_by_kappa: 8.0           # [-] combined-slip weighting of Fy by slip ratio (Pacejka rBy1 ~ 6-10, C = 1)
tyre_relaxation_lateral_m: 0.3        # [m] sigma_alpha, paper lambda (Table I); note: ~0.3 m
tyre_relaxation_longitudinal_m: 0.15  # [m] sigma_kappa, Pacejka sec. 7.2: roughly half the lateral one
tyre_low_speed_mps: 2.0               # [m/s] low-speed damping fades out over 0..2 m/s (Pacejka sec. 8.6, MF-Tyre VXLOW idea); note: blend 1-3 m/s
tyre_low_speed_damping_long_ns_per_m: 3000.0  # [N s/m] ~0.75 of critical for wheel inertia on the longitudinal tyre spring C_kappa/sigma_kappa (docs/vehicle.md)
tyre_low_speed_damping_lat_ns_per_m: 6000.0   # [N s/m] ~0.5 of critical for a corner mass on C_alpha/sigma_alpha (docs/vehicle.md)

# --- aerodynamics ---
air_density_kgpm3: 1.225     # [kg/m^3] ISA sea level
side_area_m2: 4.5            # [m^2] 3.9 m x 1.45 m body side, ~80 % filled; note: 4-5 m^2
cp_ahead_of_cg_m: 0.35       # [m] side-force centre of pressure ahead of the CG (Hucho ch. 4: CP near the front axle quarter for hatchbacks; chosen small)
# Side-force coefficient on side_area_m2 vs relative wind angle (0 = head wind); Hucho
# ch. 4 curve shape (linear to ~30 deg, flat near 90 deg); note: 0.8-1.0 near 80-90 deg.
side_force_table_deg:   [0, 10,   20,   30,   45,   60,   90,   120,  150,  180]   # [deg]
side_force_table_coeff: [0, 0.25, 0.45, 0.60, 0.75, 0.85, 0.90, 0.80, 0.45, 0]     # [-]

# --- powertrain, brakes ---
max_drive_torque_nm: 1800.0  # [N m] at the front wheels in 1st gear: ~130 N m engine x ~14 overall ratio (1.2-1.4 l class)
max_drive_power_w: 55000.0   # [W] 1.2-1.4 l petrol, 75 hp class
max_brake_torque_nm: 4500.0  # [N m] all four wheels; > mu m g R_e = 3.4 kN m, so the tyres, not the brakes, limit a full stop

# --- PI cruise control (paper Section III: PI with tracking anti-windup and feed-forward) ---
cruise_kp_per_s: 0.8         # [1/s] accel per speed error; chosen: speed loop ~0.8 rad/s, no overshoot with ki below
cruise_ki_per_s2: 0.15       # [1/s^2] integral gain; damping ratio ~1.0 with kp 0.8
cruise_tracking_time_s: 1.0  # [s] back-calculation time constant (Astrom & Hagglund, T_t ~ sqrt(Ti Td), chosen ~ Ti/5)
cruise_max_accel_mps2: 2.5   # [m/s^2] comfort limit
cruise_max_decel_mps2: 6.0   # [m/s^2] comfort/brake limit of the cruise controller

# --- slip control (ABS and traction control are standard equipment, EU since 2004/2014) ---
# Fixed slip thresholds (a real ABS adapts to the surface): 5 % is past the Magic Formula
# peak on ice (peak slip ~0.115 mu for these tyres) and below it on dry road.
# TCS: torque factor clamp(1 - (slip - threshold)/band, 0, 1); the band keeps the loop gain
# (T/band) R_e / (J max(V, 1 m/s)) dt < 1 so the 1 kHz update is stable (docs/vehicle.md).
tcs_slip_threshold: 0.05   # [-] Bosch Automotive Handbook: TCS/ABS keep slip near the peak, 5-20 % depending on the surface
tcs_slip_band: 0.15        # [-] see above
abs_slip_threshold: 0.05   # [-] see above
abs_release_time_s: 0.05   # [s] pressure release 0 -> full in 50 ms (ABS modulators cycle at 4-10 Hz, Bosch)
abs_apply_time_s: 0.2      # [s] pressure re-apply, slower than release (Bosch)
abs_min_speed_mps: 2.0     # [m/s] ABS inactive below ~7 km/h so the car can stop and hold (Bosch)
