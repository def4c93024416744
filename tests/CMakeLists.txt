# One GoogleTest executable per module. Files named *_test.cc are unit tests (label `unit`,
# seconds in total); tests/regression/*_test.cc are closed-loop runs (label `regression`).
find_package(GTest REQUIRED)
include(GoogleTest)

function(teleopsim_test_suite name dir label lib)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cc)
  if(NOT srcs OR NOT TARGET ${lib})
    return()
  endif()
  add_executable(${name} ${srcs})
  target_link_libraries(${name} PRIVATE ${lib} GTest::gtest GTest::gmock GTest::gtest_main teleopsim_warnings)
  target_compile_definitions(${name} PRIVATE TELEOPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             TELEOPSIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       DISCOVERY_TIMEOUT 60)
endfunction()

teleopsim_test_suite(common_tests common unit teleopsim_common)
teleopsim_test_suite(vehicle_tests vehicle unit teleopsim_vehicle)
teleopsim_test_suite(teleop_tests teleop unit teleopsim_teleop)
teleopsim_test_suite(sumo_tests sumo unit teleopsim_sumo)
teleopsim_test_suite(render_tests render unit teleopsim_render)
teleopsim_test_suite(sim_tests sim unit teleopsim_sim)
teleopsim_test_suite(regression_tests regression regression teleopsim_sim)

# CLI error handling (issue 7, tests/cli/): runs the built `teleopsim` binary on bad input
# and checks exit code 2 and the one-line message. Needs the binary, so it depends on it.
teleopsim_test_suite(cli_tests cli unit teleopsim_vehicle)
if(TARGET cli_tests AND TARGET teleopsim)
  add_dependencies(cli_tests teleopsim)
endif()
