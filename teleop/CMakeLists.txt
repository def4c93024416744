# teleop: delay models, FIFO channel, Stanley operator, Smith predictor, pose selector, NMPC.
# Depends on vehicle, Eigen, Ipopt, nlohmann-json (NMPC problem records). No libsumo, no OpenCV.
# Source lists are explicit (one file per line, sorted): add a new .cc here.
teleopsim_library(teleopsim_teleop
  SOURCES
    corridor.cc
    delay.cc
    gev.cc
    link_impairments.cc
    nmpc.cc
    nmpc_hessian.cc
    nmpc_io.cc
    nmpc_ipopt.cc
    nmpc_ocp.cc
    nmpc_problem.cc
    nmpc_rti.cc
    nmpc_warm_start.cc
    path.cc
    pose_selector.cc
    reference_smoothing.cc
    smith.cc
    srpt_controller.cc
    stage_kkt.cc
    stage_kkt_ipopt.cc
    stage_kkt_map.cc
    stage_qp_ipm.cc
    stanley.cc
    station.cc
    human_station.cc
    traffic_operator.cc
    vehicle_side.cc
  DEPS teleopsim_vehicle Eigen3::Eigen PkgConfig::IPOPT nlohmann_json::nlohmann_json)

# The Riccati KKT solver is compiled in only if the configure-time Ipopt ABI probe passed
# (cmake/IpoptAbiProbe.cmake; teleop/ipopt_abi.h). The generated teleopsim/build_info.h says
# what was built, for `teleopsim --version`.
target_compile_definitions(teleopsim_teleop PUBLIC TELEOPSIM_IPOPT_ABI=${TELEOPSIM_IPOPT_ABI})
if(TELEOPSIM_IPOPT_ABI)
  set(TELEOPSIM_KKT_LINE "kkt: riccati (Ipopt ABI probe passed at configure time)")
else()
  string(REGEX REPLACE "^failed: " "" _reason "${TELEOPSIM_IPOPT_ABI_SUMMARY}")
  set(TELEOPSIM_KKT_LINE "kkt: mumps only (probe failed: ${_reason})")
endif()
set(TELEOPSIM_PROBE_LINE "ipopt abi probe: ${TELEOPSIM_IPOPT_ABI_SUMMARY}")
foreach(_v TELEOPSIM_KKT_LINE TELEOPSIM_PROBE_LINE)
  string(REPLACE "\\" "\\\\" ${_v} "${${_v}}")
  string(REPLACE "\"" "\\\"" ${_v} "${${_v}}")
endforeach()
configure_file(${PROJECT_SOURCE_DIR}/cmake/build_info.h.in
               ${PROJECT_BINARY_DIR}/generated/teleopsim/build_info.h @ONLY)
target_include_directories(teleopsim_teleop PUBLIC ${PROJECT_BINARY_DIR}/generated)
