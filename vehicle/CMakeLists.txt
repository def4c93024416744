# vehicle: the plant (14-dof), tyres, actuators, cruise control, single-track models, and the
# open-loop validation manoeuvres. Depends on common (time, errors, units), Eigen, yaml-cpp
# (parameter files) and nlohmann-json (the manoeuvre summary, maneuvers.cc) only.
# Source lists are explicit (one file per line, sorted): add a new .cc here.
teleopsim_library(teleopsim_vehicle
  SOURCES
    actuators.cc
    car.cc
    cruise.cc
    maneuvers.cc
    param_file.cc
    params.cc
    plant14.cc
    single_track.cc
  DEPS teleopsim_common Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json)
