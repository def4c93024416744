# vehicle: the plant (14-dof), tyres, actuators, cruise control, single-track models, and the
# open-loop validation manoeuvres. Depends on common (time, errors, units), Eigen, yaml-cpp
# (parameter files) and nlohmann-json (the manoeuvre summary, maneuvers.cc) only.
teleopsim_library(teleopsim_vehicle ${CMAKE_CURRENT_SOURCE_DIR} teleopsim_common Eigen3::Eigen yaml-cpp
                  nlohmann_json::nlohmann_json)
