# src: the application layer. Sub-libraries so each part builds and tests on its own:
#   teleopsim_sumo   (src/sumo/)   libsumo bridge, network geometry, frame conversion
#   teleopsim_render (src/render/) OpenCV bird's-eye overlays and plots
#   teleopsim_sim    (src/sim/)    scenario loading, the simulation loop, metrics, results
#   teleopsim        (src/cli/)    the command-line tool
teleopsim_library(teleopsim_sumo ${CMAKE_CURRENT_SOURCE_DIR}/sumo teleopsim_teleop SUMO::libsumocpp SUMO::libtracicpp)
teleopsim_library(teleopsim_render ${CMAKE_CURRENT_SOURCE_DIR}/render teleopsim_teleop
                  opencv_core opencv_imgproc opencv_imgcodecs)
teleopsim_library(teleopsim_sim ${CMAKE_CURRENT_SOURCE_DIR}/sim teleopsim_sumo teleopsim_render
                  nlohmann_json::nlohmann_json yaml-cpp)

if(TARGET teleopsim_sim)
  file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cc)
  add_executable(teleopsim ${CLI_SOURCES})
  target_link_libraries(teleopsim PRIVATE teleopsim_sim CLI11::CLI11 teleopsim_warnings)
  set_target_properties(teleopsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()
