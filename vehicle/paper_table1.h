#pragma once
// Paper Table I, "Vehicle parameters for the single-track model", of J. Prakash, M. Vignati,
// E. Sabbioni, F. Cheli, "Vehicle Teleoperation: Successive Reference-Pose Tracking to
// Improve Path Tracking and to Reduce Time-Delay Induced Instability" (Politecnico di
// Milano). The one place these numbers are written in code: SingleTrackParams (the model of
// the NMPC and of the Smith predictor, vehicle/single_track.h) and the defaults of
// VehicleParams (the plant, vehicle/params.h) take them from here. The plant's data file
// vehicle/params/small_fwd_car.yaml repeats them, since that file is what users edit;
// tests/vehicle/params_test.cc checks that every line of it that says "Table I" agrees.
namespace teleopsim::vehicle::paper_table1 {

inline constexpr double kMassKg = 1180.0;                           // m
inline constexpr double kYawInertiaKgm2 = 2066.0;                   // I_Z (printed "kg s^2")
inline constexpr double kLfM = 1.515;                               // l_F, CG -> front axle
inline constexpr double kLrM = 1.504;                               // l_R, CG -> rear axle
inline constexpr double kCorneringStiffnessFrontNPerRad = 46000.0;  // C_alpha,F (46 kN/rad)
inline constexpr double kCorneringStiffnessRearNPerRad = 46000.0;   // C_alpha,R (46 kN/rad)
inline constexpr double kRelaxationLengthM = 0.3;                   // lambda
inline constexpr double kBrakeBiasFront = 0.6;                      // gamma, front share of braking
inline constexpr double kAeroDragNPerMps2 = 0.4;                    // C_Aero in F = C_Aero V^2
inline constexpr double kRollingResistance = 0.025;                 // f_V

}  // namespace teleopsim::vehicle::paper_table1
