# vehicle: the plant (14-dof), tyres, actuators, cruise control, single-track models.
# Depends on Eigen and yaml-cpp (parameter files) only.
teleopsim_library(teleopsim_vehicle ${CMAKE_CURRENT_SOURCE_DIR} Eigen3::Eigen yaml-cpp)
