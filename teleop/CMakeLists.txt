# teleop: delay models, FIFO channel, Stanley operator, Smith predictor, pose selector, NMPC.
# Depends on vehicle, Eigen, Ipopt, nlohmann-json (NMPC problem records). No libsumo, no OpenCV.
teleopsim_library(teleopsim_teleop ${CMAKE_CURRENT_SOURCE_DIR} teleopsim_vehicle Eigen3::Eigen PkgConfig::IPOPT
                  nlohmann_json::nlohmann_json)
