# Google Benchmark targets: speed targets are measured here, never in timed unit tests.
# A file MODULE_*_bench.cc links the library of MODULE (vehicle, teleop, sumo, render, sim).
# The list is explicit (one file per line, sorted): add a new *_bench.cc here.
find_package(benchmark REQUIRED)
set(BENCH_SOURCES
  render_overlay_bench.cc
  render_station_bench.cc
  sumo_cosim_bench.cc
  teleop_nmpc_bench.cc
  teleop_smoothing_bench.cc
  vehicle_plant_bench.cc
)
foreach(src ${BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  string(REGEX MATCH "^[a-z]+" module ${name})
  if(NOT TARGET teleopsim_${module})
    message(FATAL_ERROR "tools/bench/${src}: no library teleopsim_${module} (name it MODULE_*_bench.cc)")
  endif()
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE teleopsim_${module} benchmark::benchmark benchmark::benchmark_main
                        teleopsim_warnings)
  target_compile_definitions(${name} PRIVATE TELEOPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endforeach()
