# vehicle: the plant (14-dof), tyres, actuators, cruise control, single-track models.
# Depends on Eigen and yaml-cpp (parameter files) only.
file(GLOB VEHICLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(teleopsim_vehicle STATIC ${VEHICLE_SOURCES})
target_include_directories(teleopsim_vehicle PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(teleopsim_vehicle PUBLIC Eigen3::Eigen yaml-cpp PRIVATE teleopsim_warnings)
