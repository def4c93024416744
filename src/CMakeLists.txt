# src: the application layer. Sub-libraries so each part builds and tests on its own:
#   teleopsim_sumo   (src/sumo/)   libsumo bridge, network geometry, frame conversion
#   teleopsim_render (src/render/) OpenCV bird's-eye overlays and plots
#   teleopsim_sim    (src/sim/)    scenario loading, the simulation loop, metrics, results
#   teleopsim_drive  (src/drive/)  `drive`'s SDL2 side: input devices, axis maps, window, pacing
#   teleopsim        (src/cli/)    the command-line tool
# Source lists are explicit (one file per line, sorted): add a new .cc here.
teleopsim_library(teleopsim_sumo
  SOURCES
    sumo/backend_libsumo.cc
    sumo/backend_libtraci.cc
    sumo/bridge.cc
    sumo/footprint.cc
    sumo/frames.cc
    sumo/network.cc
    sumo/scripted_events.cc
    sumo/session.cc
    sumo/signal_preemption.cc
    sumo/perception.cc
    sumo/sumo_inputs.cc
    sumo/xml_scan.cc
  DEPS teleopsim_teleop SUMO::libsumocpp SUMO::libtracicpp)

teleopsim_library(teleopsim_render
  SOURCES
    render/bars.cc
    render/canvas.cc
    render/chase_camera.cc
    render/chase_video.cc
    render/heatmap.cc
    render/label_placer.cc
    render/lanes.cc
    render/overlay.cc
    render/plot.cc
    render/safety_plot.cc
    render/signals.cc
    render/stability_plot.cc
    render/station_view.cc
    render/style.cc
    render/world_to_pixel.cc
  DEPS teleopsim_teleop opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)

# Needs no SUMO: `drive`'s pacing statistics are drive::PacerStats, not sim::RealtimeStats.
teleopsim_library(teleopsim_drive
  SOURCES
    drive/axis_map.cc
    drive/display_check.cc
    drive/input_device.cc
    drive/pacer.cc
    drive/station_window.cc
    drive/virtual_joystick.cc
  DEPS teleopsim_teleop SDL2::SDL2 opencv_core yaml-cpp)

# SUMO's data folder of the SUMO this build links (SUMO_DIR is its cmake/ folder): $SUMO_HOME in
# scenario paths falls back to it.
get_filename_component(TELEOPSIM_SUMO_HOME "${SUMO_DIR}/.." ABSOLUTE)
teleopsim_library(teleopsim_sim
  SOURCES
    sim/environment_field.cc
    sim/loop.cc
    sim/metrics.cc
    sim/modes.cc
    sim/render_results.cc
    sim/results.cc
    sim/safety.cc
    sim/scenario.cc
    sim/scenario_override.cc
    sim/input_record.cc
    sim/scenario_init.cc
    sim/simulation.cc
    sim/stability_map.cc
    sim/sweep.cc
    sim/sweep_engine.cc
    sim/sweep_grid.cc
    sim/sweep_progress.cc
    sim/sweep_stats.cc
    sim/world.cc
    sim/yaml_reader.cc
  DEPS teleopsim_sumo teleopsim_render nlohmann_json::nlohmann_json yaml-cpp)
# scenario init's default vehicle: the shipped small car of this source tree.
target_compile_definitions(teleopsim_sim
  PRIVATE TELEOPSIM_SHIPPED_VEHICLE="${PROJECT_SOURCE_DIR}/vehicle/params/small_fwd_car.yaml"
          TELEOPSIM_SUMO_HOME="${TELEOPSIM_SUMO_HOME}")

add_executable(teleopsim
  cli/cmd_bench.cc
  cli/cmd_bench_run.cc
  cli/cmd_delay.cc
  cli/cmd_drive.cc
  cli/cmd_maneuver.cc
  cli/cmd_map.cc
  cli/cmd_run.cc
  cli/cmd_scenario.cc
  cli/cmd_sweep.cc
  cli/main.cc
)
target_link_libraries(teleopsim PRIVATE teleopsim_sim teleopsim_drive CLI11::CLI11 teleopsim_warnings)
set_target_properties(teleopsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
