# One GoogleTest executable per module. tests/MODULE/*_test.cc are unit tests (label `unit`,
# seconds in total); tests/regression/*_test.cc are closed-loop runs (label `regression`).
# Source lists are explicit (one file per line, sorted): add a new *_test.cc to its suite.
find_package(GTest REQUIRED)
include(GoogleTest)

# Per-test time limits [s] (ctest TIMEOUT on every discovered test). Unit tests take at most a
# few seconds each, regression tests (one closed-loop run, or a few) at most a few minutes;
# the limits are several times the slowest measured (docs/regression.md, "Time limits") so
# that a shared, loaded machine does not trip them but a hang fails in minutes, not hours.
set(TELEOPSIM_UNIT_TEST_TIMEOUT 60 CACHE STRING "ctest TIMEOUT [s] of each unit test")
set(TELEOPSIM_REGRESSION_TEST_TIMEOUT 600 CACHE STRING "ctest TIMEOUT [s] of each regression test")
set(TELEOPSIM_SLURM_TEST_TIMEOUT 300 CACHE STRING "ctest TIMEOUT [s] of each slurm test")
# Under ASan + UBSan the unit suite runs ~5x slower (docs/hardening.md, "Sanitizers").
set(timeout_factor 1)
if(TELEOPSIM_SANITIZE)
  set(timeout_factor 5)
endif()

# SUMO's own files ($SUMO_HOME/tools/game/...) for the tests of real SUMO scenarios: the SUMO
# the build found (SUMO_DIR is its cmake/ folder). A test sets SUMO_HOME to it if unset.
get_filename_component(TELEOPSIM_SUMO_HOME "${SUMO_DIR}/.." ABSOLUTE)

# teleopsim_test_suite(NAME LABEL unit|regression|slurm|drive LIBS lib ... SOURCES a_test.cc ...
#                      [PROPERTIES prop value ...])  (PROPERTIES: more ctest properties)
function(teleopsim_test_suite name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "LABEL" "LIBS;SOURCES;PROPERTIES")
  if(arg_UNPARSED_ARGUMENTS OR NOT arg_SOURCES OR NOT arg_LIBS)
    message(FATAL_ERROR "teleopsim_test_suite(${name}): needs LABEL, LIBS and SOURCES")
  endif()
  if(arg_LABEL STREQUAL "unit")
    math(EXPR timeout "${TELEOPSIM_UNIT_TEST_TIMEOUT} * ${timeout_factor}")
  elseif(arg_LABEL STREQUAL "regression")
    math(EXPR timeout "${TELEOPSIM_REGRESSION_TEST_TIMEOUT} * ${timeout_factor}")
  elseif(arg_LABEL STREQUAL "slurm")
    math(EXPR timeout "${TELEOPSIM_SLURM_TEST_TIMEOUT} * ${timeout_factor}")
  elseif(arg_LABEL STREQUAL "drive")
    math(EXPR timeout "${TELEOPSIM_UNIT_TEST_TIMEOUT} * ${timeout_factor}")
  else()
    message(FATAL_ERROR "teleopsim_test_suite(${name}): LABEL must be unit, regression, slurm or drive")
  endif()
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LIBS} GTest::gtest GTest::gmock GTest::gtest_main
                        teleopsim_warnings)
  target_compile_definitions(${name} PRIVATE TELEOPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             TELEOPSIM_BINARY_DIR="${PROJECT_BINARY_DIR}"
                                             TELEOPSIM_SUMO_HOME="${TELEOPSIM_SUMO_HOME}")
  gtest_discover_tests(${name} PROPERTIES LABELS ${arg_LABEL} TIMEOUT ${timeout} ${arg_PROPERTIES}
                       WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

teleopsim_test_suite(common_tests LABEL unit LIBS teleopsim_common
  SOURCES
    common/units_test.cc
)

teleopsim_test_suite(vehicle_tests LABEL unit LIBS teleopsim_vehicle
  SOURCES
    vehicle/actuators_test.cc
    vehicle/car_test.cc
    vehicle/maneuvers_test.cc
    vehicle/params_test.cc
    vehicle/plant14_test.cc
    vehicle/single_track_test.cc
)

teleopsim_test_suite(teleop_tests LABEL unit LIBS teleopsim_teleop
  SOURCES
    teleop/channel_test.cc
    teleop/corridor_test.cc
    teleop/cubic_spline_test.cc
    teleop/delay_test.cc
    teleop/gev_test.cc
    teleop/human_station_test.cc
    teleop/link_impairments_test.cc
    teleop/nmpc_hessian_test.cc
    teleop/nmpc_io_test.cc
    teleop/nmpc_ocp_test.cc
    teleop/nmpc_rti_test.cc
    teleop/nmpc_test.cc
    teleop/nmpc_warm_start_test.cc
    teleop/path_test.cc
    teleop/pose_selector_test.cc
    teleop/reference_smoothing_test.cc
    teleop/smith_test.cc
    teleop/srpt_controller_test.cc
    teleop/stage_kkt_map_test.cc
    teleop/stage_kkt_test.cc
    teleop/stage_qp_ipm_test.cc
    teleop/stanley_test.cc
    teleop/traffic_operator_test.cc
)

teleopsim_test_suite(sumo_tests LABEL unit LIBS teleopsim_sumo
  SOURCES
    sumo/bridge_test.cc
    sumo/footprint_test.cc
    sumo/frames_test.cc
    sumo/lane_plan_test.cc
    sumo/network_test.cc
    sumo/perception_test.cc
    sumo/scripted_events_test.cc
    sumo/session_log_test.cc
    sumo/signal_preemption_test.cc
    sumo/sumo_inputs_test.cc
    sumo/xml_scan_test.cc
)

teleopsim_test_suite(render_tests LABEL unit LIBS teleopsim_render
  SOURCES
    render/bars_test.cc
    render/chase_video_test.cc
    render/heatmap_test.cc
    render/example_images_test.cc
    render/label_placer_test.cc
    render/overlay_test.cc
    render/plot_test.cc
    render/safety_plot_test.cc
    render/signals_test.cc
    render/station_view_test.cc
    render/world_to_pixel_test.cc
)

# `drive`'s SDL2 side (src/drive/, docs/drive.md), headless: SDL's dummy video driver and its
# virtual joystick need no display and no device.
teleopsim_test_suite(drive_tests LABEL unit LIBS teleopsim_drive
  SOURCES
    drive/axis_map_test.cc
    drive/pacer_test.cc
    drive/sdl_input_test.cc
    drive/station_window_test.cc
  PROPERTIES ENVIRONMENT "SDL_VIDEODRIVER=dummy")

teleopsim_test_suite(sim_tests LABEL unit LIBS teleopsim_sim
  SOURCES
    sim/input_record_test.cc
    sim/loop_test.cc
    sim/metrics_test.cc
    sim/results_test.cc
    sim/safety_test.cc
    sim/scenario_test.cc
    sim/scenario_override_test.cc
    sim/stability_map_test.cc
    sim/sweep_engine_test.cc
    sim/sweep_grid_test.cc
    sim/sweep_stats_test.cc
    sim/sweep_test.cc
)

teleopsim_test_suite(regression_tests LABEL regression LIBS teleopsim_sim
  SOURCES
    regression/city_test.cc
    regression/connection_loss_test.cc
    regression/determinism_test.cc
    regression/drive_replay_test.cc
    regression/paper_track_test.cc
    regression/scripted_brake_test.cc
    regression/stopped_ego_test.cc
    regression/traffic_test.cc
    regression/urban_test.cc
)

# CLI error handling (issue 7, tests/cli/): runs the built `teleopsim` binary on bad input
# and checks exit code 2 and the one-line message. Needs the binary, so it depends on it.
teleopsim_test_suite(cli_tests LABEL unit LIBS teleopsim_vehicle
  SOURCES
    cli/cli_diagram_test.cc
    cli/cli_errors_test.cc
    cli/cli_sumo_log_test.cc
    cli/cli_map_test.cc
    cli/cli_sweep_grid_test.cc
    cli/cli_sweep_test.cc
    cli/cli_version_test.cc
)
add_dependencies(cli_tests teleopsim)

# The Slurm engine against a one-node cluster on this machine (label `slurm`; tests/slurm/,
# docs/results.md "Slurm on one machine"). The fixture slurm_cluster starts it with
# tools/slurm-local before the tests and stops it after them, also when they fail; ctest adds
# both to any selection that includes a slurm test (`ctest -L slurm`). Needs root, slurm-wlm
# and munge (tools/setup); without sbatch the suite is not defined. Its own directory and
# ports, so it does not meet a cluster started by hand (default /tmp/teleopsim-slurm, 6817).
find_program(TELEOPSIM_SBATCH sbatch)
if(TELEOPSIM_SBATCH)
  set(TELEOPSIM_SLURM_TEST_PORT 6917 CACHE STRING "slurmctld port of the slurm tests' cluster (slurmd: +1)")
  set(slurm_dir "${PROJECT_BINARY_DIR}/slurm-local")
  add_test(NAME slurm_local_up
           COMMAND "${PROJECT_SOURCE_DIR}/tools/slurm-local" up --dir "${slurm_dir}" --port ${TELEOPSIM_SLURM_TEST_PORT})
  add_test(NAME slurm_local_down COMMAND "${PROJECT_SOURCE_DIR}/tools/slurm-local" down --dir "${slurm_dir}")
  set_tests_properties(slurm_local_up PROPERTIES FIXTURES_SETUP slurm_cluster LABELS slurm TIMEOUT 60)
  set_tests_properties(slurm_local_down PROPERTIES FIXTURES_CLEANUP slurm_cluster LABELS slurm TIMEOUT 60)
  teleopsim_test_suite(slurm_tests LABEL slurm LIBS teleopsim_vehicle
    SOURCES
      slurm/slurm_sweep_test.cc
    PROPERTIES FIXTURES_REQUIRED slurm_cluster ENVIRONMENT "SLURM_CONF=${slurm_dir}/slurm.conf")
  add_dependencies(slurm_tests teleopsim)
else()
  message(STATUS "sbatch not found: no slurm tests (tools/setup installs slurm-wlm)")
endif()

# The station window on a real X server (label `drive`; tests/drive/x11_window_test.cc): the
# fixture xvfb_display starts a private Xvfb with tools/xvfb-local before the tests and stops it
# after them, also when they fail; ctest adds both to any selection that includes a drive test
# (`ctest -L drive`). The tests read the display number from its directory. Without Xvfb the
# suite is not defined (the unit tests cover the same code under SDL's dummy driver).
find_program(TELEOPSIM_XVFB Xvfb)
if(TELEOPSIM_XVFB)
  set(xvfb_dir "${PROJECT_BINARY_DIR}/xvfb-local")
  add_test(NAME xvfb_local_up COMMAND "${PROJECT_SOURCE_DIR}/tools/xvfb-local" up --dir "${xvfb_dir}")
  add_test(NAME xvfb_local_down COMMAND "${PROJECT_SOURCE_DIR}/tools/xvfb-local" down --dir "${xvfb_dir}")
  set_tests_properties(xvfb_local_up PROPERTIES FIXTURES_SETUP xvfb_display LABELS drive TIMEOUT 30)
  set_tests_properties(xvfb_local_down PROPERTIES FIXTURES_CLEANUP xvfb_display LABELS drive TIMEOUT 30)
  teleopsim_test_suite(drive_x11_tests LABEL drive LIBS teleopsim_drive
    SOURCES
      drive/x11_window_test.cc
    PROPERTIES FIXTURES_REQUIRED xvfb_display ENVIRONMENT "TELEOPSIM_XVFB_DIR=${xvfb_dir};SDL_VIDEODRIVER=x11")
  # `teleopsim drive` end to end (20 s drives paced to the wall clock, their replays, Ctrl-C).
  teleopsim_test_suite(cli_drive_tests LABEL drive LIBS teleopsim_common
    SOURCES
      cli/cli_drive_test.cc
    PROPERTIES FIXTURES_REQUIRED xvfb_display TIMEOUT 200
               ENVIRONMENT "TELEOPSIM_XVFB_DIR=${xvfb_dir};SDL_VIDEODRIVER=x11")
  target_link_libraries(cli_drive_tests PRIVATE nlohmann_json::nlohmann_json)
  add_dependencies(cli_drive_tests teleopsim)
else()
  message(STATUS "Xvfb not found: no drive tests on X (tools/setup installs xvfb)")
endif()
