# src: the application layer. Sub-libraries so each part builds and tests on its own:
#   teleopsim_sumo   (src/sumo/)   libsumo bridge, network geometry, frame conversion
#   teleopsim_render (src/render/) OpenCV bird's-eye overlays and plots
#   teleopsim_sim    (src/sim/)    scenario loading, the simulation loop, metrics, results
#   teleopsim        (src/cli/)    the command-line tool
file(GLOB SUMO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sumo/*.cc)
add_library(teleopsim_sumo STATIC ${SUMO_SOURCES})
target_include_directories(teleopsim_sumo PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(teleopsim_sumo PUBLIC teleopsim_teleop SUMO::libsumocpp PRIVATE teleopsim_warnings)

file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cc)
add_library(teleopsim_render STATIC ${RENDER_SOURCES})
target_include_directories(teleopsim_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(teleopsim_render PUBLIC teleopsim_teleop opencv_core opencv_imgproc opencv_imgcodecs
                      PRIVATE teleopsim_warnings)

file(GLOB SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cc)
add_library(teleopsim_sim STATIC ${SIM_SOURCES})
target_include_directories(teleopsim_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(teleopsim_sim PUBLIC teleopsim_sumo teleopsim_render nlohmann_json::nlohmann_json yaml-cpp
                      PRIVATE teleopsim_warnings)

file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cc)
add_executable(teleopsim ${CLI_SOURCES})
target_link_libraries(teleopsim PRIVATE teleopsim_sim CLI11::CLI11 teleopsim_warnings)
set_target_properties(teleopsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
