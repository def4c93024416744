# teleop: delay models, FIFO channel, Stanley operator, Smith predictor, pose selector, NMPC.
# Depends on vehicle, Eigen, Ipopt. No libsumo, no OpenCV.
file(GLOB TELEOP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(teleopsim_teleop STATIC ${TELEOP_SOURCES})
target_include_directories(teleopsim_teleop PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(teleopsim_teleop PUBLIC teleopsim_vehicle PkgConfig::IPOPT PRIVATE teleopsim_warnings)
