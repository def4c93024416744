# libFuzzer targets (issue 7, docs/hardening.md). Built with -DTELEOPSIM_FUZZ=ON and clang;
# `tools/fuzz [SECONDS]` configures build/fuzz, builds these and runs each on its corpus.
# Only what each loader needs is built: the scenario loader's sources and the delay trace
# parser (teleop/delay.cc, gev.cc) are compiled in directly, so the fuzz build needs neither
# libsumo nor OpenCV and does not compile the NMPC (minutes under ASan).
# teleopsim_fuzzer(NAME a.cc b.cc ...): one libFuzzer executable from the listed sources
# (one file per line, sorted after the target's own file).
function(teleopsim_fuzzer name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE TELEOPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(${name} PRIVATE teleopsim_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endfunction()

teleopsim_fuzzer(scenario_fuzz
  scenario_fuzz.cc
  ${PROJECT_SOURCE_DIR}/src/sim/scenario.cc
  ${PROJECT_SOURCE_DIR}/src/sim/scenario_override.cc
  ${PROJECT_SOURCE_DIR}/src/sim/yaml_reader.cc
  ${PROJECT_SOURCE_DIR}/src/sumo/scripted_events.cc
  ${PROJECT_SOURCE_DIR}/src/sumo/sumo_inputs.cc
  ${PROJECT_SOURCE_DIR}/src/sumo/xml_scan.cc
  ${PROJECT_SOURCE_DIR}/teleop/delay.cc
  ${PROJECT_SOURCE_DIR}/teleop/gev.cc
  ${PROJECT_SOURCE_DIR}/teleop/link_impairments.cc
)
target_link_libraries(scenario_fuzz PRIVATE yaml-cpp Eigen3::Eigen)

teleopsim_fuzzer(vehicle_params_fuzz
  vehicle_params_fuzz.cc
)
target_link_libraries(vehicle_params_fuzz PRIVATE teleopsim_vehicle)

teleopsim_fuzzer(delay_trace_fuzz
  delay_trace_fuzz.cc
  ${PROJECT_SOURCE_DIR}/teleop/delay.cc
  ${PROJECT_SOURCE_DIR}/teleop/gev.cc
)
target_link_libraries(delay_trace_fuzz PRIVATE Eigen3::Eigen)

add_custom_target(fuzz_targets DEPENDS scenario_fuzz vehicle_params_fuzz delay_trace_fuzz)
