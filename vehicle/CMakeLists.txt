# vehicle: the plant (14-dof), tyres, actuators, cruise control, single-track models, and the
# open-loop validation manoeuvres. Depends on Eigen, yaml-cpp (parameter files) and
# nlohmann-json (the manoeuvre summary, maneuvers.cc) only.
teleopsim_library(teleopsim_vehicle
  SOURCES
    actuators.cc
    car.cc
    cruise.cc
    maneuvers.cc
    params.cc
    plant14.cc
    single_track.cc
  DEPS Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json)
