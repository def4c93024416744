# teleop: delay models, FIFO channel, Stanley operator, Smith predictor, pose selector, NMPC.
# Depends on vehicle, Eigen, Ipopt, nlohmann-json (NMPC problem records). No libsumo, no OpenCV.
teleopsim_library(teleopsim_teleop
  SOURCES
    delay.cc
    gev.cc
    nmpc.cc
    path.cc
    pose_selector.cc
    smith.cc
    srpt_controller.cc
    stage_kkt.cc
    stanley.cc
  DEPS teleopsim_vehicle Eigen3::Eigen PkgConfig::IPOPT nlohmann_json::nlohmann_json)
