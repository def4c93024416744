# The controllers' dynamic single-track model (the NMPC's prediction model and the Smith
# predictor's P', vehicle/single_track.h): paper Table I, "Vehicle parameters for the
# single-track model" (Prakash, Vignati, Sabbioni, Cheli, "Vehicle Teleoperation:
# Successive Reference-Pose Tracking ..."). Read by LoadSingleTrackParams; keys are spelled
# like the SingleTrackParams fields. Loading this file gives exactly
# SingleTrackParams::Paper() (tests/vehicle/single_track_test.cc checks it), so a scenario
# that names it drives like one that names none. Copy it to give the station a model that
# differs from the plant (vehicle/params/*.yaml).
m: 1180.0              # [kg] paper Table I
Iz: 2066.0             # [kg m^2] yaw inertia, paper Table I (printed "kg s^2" there)
lf: 1.515              # [m] CG -> front axle, paper Table I
lr: 1.504              # [m] CG -> rear axle, paper Table I
C_alpha_f: 46000.0     # [N/rad] front axle cornering stiffness, paper Table I (46 kN/rad)
C_alpha_r: 46000.0     # [N/rad] rear axle cornering stiffness, paper Table I (46 kN/rad)
relaxation_m: 0.3      # [m] tyre relaxation length lambda, paper Table I
brake_bias: 0.6        # [-] gamma, front share of the braking force, paper Table I
c_aero: 0.4            # [N/(m/s)^2] C_Aero in F = C_Aero V^2, paper Table I
f_roll: 0.025          # [-] rolling resistance f_V, paper Table I
g: 9.81                # [m/s^2] gravity (not in the table)
# Optional numerical guards, defaults in vehicle/single_track.h ("Smoothing"):
# v_floor_mps [m/s], v_floor_smooth_mps [m/s], accel_blend_mps2 [m/s^2], zeta_min [-].
