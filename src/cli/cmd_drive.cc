// teleopsim drive: a person at the control station (docs/drive.md). The loop of `run` (plant,
// SUMO, link, the mode's vehicle side) with a HumanStation (teleop/human_station.h) whose
// operator is an SDL input device, paced to the wall clock, and a window showing what the
// station has (src/render/station_view.h). Writes what `run` writes, plus OUT/<mode>/inputs.csv
// (replayable: `run --replay-inputs`) and metrics.json's "realtime" block.
//
// Per loop tick (LoopOptions::before_tick, before phase 1), on the main thread:
//   1. the scripted virtual joystick, if any, takes the row in force at t;
//   2. the pacer sleeps until the tick's wall deadline (start + t / pace);
//   3. SdlInput::Pump reads SDL's events (hotplug, keys, window close) and the axes;
//   4. at a command instant the deadline's lateness is recorded (the station samples the input
//      in phase 3 of this tick);
//   5. on the tick after a command instant (at most 30 / 0.8 per second of wall time) the
//      station's view is drawn and shown: the drawing then has the command period (33 ms)
//      before the next deadline.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common/errors.h"
#include "common/units.h"
#include "src/cli/commands.h"
#include "src/drive/axis_map.h"
#include "src/drive/display_check.h"
#include "src/drive/input_device.h"
#include "src/drive/pacer.h"
#include "src/drive/station_window.h"
#include "src/drive/virtual_joystick.h"
#include "src/render/station_view.h"
#include "src/sim/input_record.h"
#include "src/sim/results.h"
#include "src/sim/scenario.h"
#include "src/sim/schedule.h"
#include "src/sim/simulation.h"
#include "src/sumo/session.h"

namespace teleopsim::cli {
namespace {

struct DriveArgs {
  std::string scenario;
  std::string mode;
  std::string out = "out";
  long long seed = -1;
  std::string device;
  std::string devices_file;
  std::string camera = "chase";
  std::string virtual_joystick;
  double duration_s = -1;
  double pace = 1.0;
  double screenshot_at_s = -1;
  double dead_zone = -1, steer_gain = -1, brake_decel = -1;
  int width = 960, height = 600;
  bool quiet = false;
  bool no_images = false;
};

constexpr double kDisplayRateHz = 30.0;  // window frames per second of wall time
constexpr double kMessageShownS = 2.5;   // a device message stays in the banner this long

void Drive(const DriveArgs& a) {
  // Bad input first, before SUMO or a window: the mode, the options, the display.
  const auto mode = sim::ParseMode(a.mode);
  if (!mode) throw InputError("", "--mode", "unknown mode '" + a.mode + "' (nodelay, delayed, smith, srpt)");
  render::StationCamera camera = render::StationCamera::kChase;
  if (a.camera == "birdseye")
    camera = render::StationCamera::kBirdsEye;
  else if (a.camera != "chase")
    throw InputError("", "--camera", "'" + a.camera + "' is not one of: chase, birdseye");
  if (!(a.pace >= 0.1 && a.pace <= 10)) throw InputError("", "--pace", "must be in [0.1, 10]");
  if (a.duration_s != -1 && !(a.duration_s > 0)) throw InputError("", "--duration-s", "must be > 0");
  if (!(a.width >= 320 && a.width <= 3840 && a.height >= 240 && a.height <= 2160))
    throw InputError("", "--width", "the window (--width x --height) must be 320x240 .. 3840x2160");
  // The input shaping (docs/operators.md, "A person at the station"); the car's steer limit and
  // rate, the full-pedal speed and the command rate are filled in by the mode factory.
  teleop::HumanInputParams hp;
  if (a.dead_zone != -1) {
    if (!(a.dead_zone >= 0 && a.dead_zone < 0.5)) throw InputError("", "--dead-zone", "must be in [0, 0.5)");
    hp.steer_dead_zone = a.dead_zone;
  }
  if (a.steer_gain != -1) {
    if (!(a.steer_gain > 0 && a.steer_gain <= 1)) throw InputError("", "--steer-gain", "must be in (0, 1]");
    hp.steer_gain = a.steer_gain;
  }
  if (a.brake_decel != -1) {
    if (!(a.brake_decel >= 0 && a.brake_decel <= 12))
      throw InputError("", "--brake-decel", "must be in [0, 12] m/s^2");
    hp.brake_decel_mps2 = a.brake_decel;
  }
  drive::RequireDisplay();
  const drive::AxisMaps maps = drive::LoadAxisMaps(a.devices_file);
  std::optional<drive::ScriptedVirtualJoystick> vjoy;
  if (!a.virtual_joystick.empty()) vjoy.emplace(a.virtual_joystick);

  sim::Scenario sc = sim::LoadScenario(a.scenario);
  if (a.seed >= 0) sc.seed = static_cast<std::uint64_t>(a.seed);
  if (a.duration_s > 0) sc.max_time_s = a.duration_s;
  const std::filesystem::path out(a.out), mode_dir = out / sim::ModeName(*mode);
  std::filesystem::create_directories(mode_dir);
  sumo::SetSumoLogFile((out / "sumo.log").string());
  sumo::AppendToSumoLog("== teleopsim drive: scenario " + sc.file + " (" + sc.name + "), mode " + a.mode +
                        " ==\n");
  if (!a.quiet)
    std::fprintf(stderr, "teleopsim: %s: building the world (network, reference, environment)\n",
                 sc.name.c_str());
  const sim::World world = sim::BuildWorld(sc);

  // The device: the virtual joystick is attached before SdlInput chooses one.
  if (vjoy) vjoy->Apply(0.0);
  drive::SdlInput input(maps, a.device);
  drive::StationWindow window("teleopsim drive: " + sc.name + " (" + a.mode + ")", a.width, a.height);
  if (!a.quiet)
    std::fprintf(stderr, "teleopsim: drive %s in mode %s with %s (close the window or Ctrl-C to end)\n",
                 sc.name.c_str(), a.mode.c_str(), input.DeviceName().c_str());

  std::vector<render::LaneShape> lanes;
  for (const auto& l : world.lanes) lanes.push_back({l.shape, l.width_m, l.internal, l.edge_id, l.index});
  render::StationViewOptions view;
  view.width_px = a.width;
  view.height_px = a.height;
  view.camera = camera;
  view.mode = sim::ModeName(*mode);
  view.ego_length_m = world.vehicle.length_m;
  view.ego_width_m = world.vehicle.width_m;
  view.cg_to_centre_m = world.vehicle.cg_to_front_bumper_m - 0.5 * world.vehicle.length_m;

  drive::WallClockPacer pacer(a.pace);
  sim::Schedule commands = sim::Schedule::FromRate(sc.link.command_rate_hz);
  const teleop::HumanStation* station = nullptr;
  double next_display_wall = 0, fps_window_start = 0, last_progress = -1;
  long fps_frames = 0;
  double fps_shown = 0;
  std::string message;
  double message_until = -1;
  bool screenshot_done = a.screenshot_at_s < 0;
  bool draw_pending = false;

  sim::RunOptions opt;
  opt.quiet = true;
  opt.human_input = &input;
  opt.human_params = hp;
  opt.on_human_station = [&](const teleop::HumanStation& st) {
    station = &st;
    pacer.Start();
  };
  opt.after_human_station = [&](const teleop::HumanStation& st) {
    sim::WriteInputsCsv(st, sc.name, *mode, sc.seed, sc.max_time_s, (mode_dir / "inputs.csv").string());
    station = nullptr;
  };
  opt.before_tick = [&](SimTime t) {
    if (vjoy) vjoy->Apply(ToSeconds(t));
    pacer.WaitUntil(t);
    input.Pump();
    const bool command_now = commands.Due(t);
    if (command_now) pacer.MarkDeadline(t);
    const double wall = pacer.Elapsed();
    for (auto& m : input.TakeMessages()) {
      message = m;
      message_until = wall + kMessageShownS;
      if (!a.quiet) std::fprintf(stderr, "\rteleopsim: t = %.2f s: %s\n", ToSeconds(t), m.c_str());
    }
    // Drawn on the tick after a command instant: the picture shows the command just sent, and
    // the drawing has the whole command period before the next deadline.
    if (station && draw_pending && wall >= next_display_wall) {
      draw_pending = false;
      next_display_wall = wall + 0.8 / kDisplayRateHz;
      if (!input.Connected())
        view.banner =
            *mode == sim::Mode::kSrpt
                ? "CONTROLLER UNPLUGGED - the station sends nothing - the car stops on its pose timeout"
                : "CONTROLLER UNPLUGGED - the station sends nothing - the car holds the last command";
      else
        view.banner = wall < message_until ? message : "";
      view.display_fps = fps_shown;
      const cv::Mat picture = render::DrawStationView(lanes, station->Display(), t, view);
      window.Show(picture);
      pacer.MarkFrameShown();
      ++fps_frames;
      if (wall - fps_window_start >= 1.0) {
        fps_shown = fps_frames / (wall - fps_window_start);
        fps_frames = 0;
        fps_window_start = wall;
      }
      if (!screenshot_done && ToSeconds(t) >= a.screenshot_at_s) {
        cv::imwrite((mode_dir / "screenshot.png").string(), picture);
        screenshot_done = true;
      }
    }
    if (command_now) draw_pending = true;
    if (!a.quiet && wall - last_progress >= 1.0 && station) {
      last_progress = wall;
      const auto& d = station->Display();
      const double age = d.latest ? ToSeconds(t - d.latest->capture_time) * 1e3 : 0.0;
      std::fprintf(stderr, "\r  %-7s t %6.1f s  %5.1f km/h  frame age %4.0f ms  %-12s  late p99 %.1f ms   ",
                   a.mode.c_str(), ToSeconds(t), d.latest ? MpsToKmh(d.latest->speed) : 0.0, age,
                   input.Connected() ? "connected" : "UNPLUGGED", pacer.Stats().late_p99_ms);
    }
  };

  sim::RunResult r = sim::RunMode(world, *mode, opt);
  const drive::PacerStats ps = pacer.Stats();
  r.realtime = sim::RealtimeStats{ps.deadlines,   ps.missed,       ps.late_p50_ms, ps.late_p99_ms,
                                  ps.late_max_ms, ps.frames_shown, ps.display_fps, ps.wall_s};
  sim::WriteResults(world, {r}, a.out);
  if (!a.no_images) sim::RenderResults(world, {r}, a.out);
  if (!a.quiet) {
    std::fprintf(stderr,
                 "\r  %-7s %-12s overall RMS %.3f m, %.1f s driven; deadlines late p50 %.2f / p99 %.2f / max "
                 "%.2f ms, %.1f fps shown\n",
                 a.mode.c_str(), sim::OutcomeName(r.outcome), r.overall.rms_lateral_m, r.sim_s,
                 ps.late_p50_ms, ps.late_p99_ms, ps.late_max_ms, ps.display_fps);
    std::cout << "results in " << a.out << "/ (inputs: " << (mode_dir / "inputs.csv").string()
              << "; replay: teleopsim run --scenario " << a.scenario << " --mode " << a.mode
              << " --replay-inputs " << (mode_dir / "inputs.csv").string() << ")\n";
  }
}

}  // namespace

void AddDriveCommand(CLI::App& app) {
  auto args = std::make_shared<DriveArgs>();
  CLI::App* drive = app.add_subcommand(
      "drive",
      "Sit at the control station: drive a scenario yourself in real time with a steering wheel, gamepad or "
      "the "
      "keyboard, through the mode's link and vehicle side, in a window that shows what the station has (the "
      "last "
      "frame received, its age, the speed; smith: the predicted car as a ghost; srpt: the reference pose "
      "sent).\n"
      "Steer: the wheel or stick (dead zone, gain, rate-limited to the car's steer rate); the throttle pedal "
      "or "
      "trigger sets the speed reference (full pedal = the mode's V_ref), the brake scales it down and "
      "brakes. srpt: "
      "the wheel places the reference pose on the arc it steers, at the look-ahead distance "
      "(docs/drive.md).\n"
      "Keyboard (no device plugged in): arrows or WASD. Close the window or press Ctrl-C to end; every file "
      "is "
      "written.\n"
      "Writes what `run` writes for the mode, plus OUT/<mode>/inputs.csv (replay it with `run "
      "--replay-inputs`) "
      "and metrics.json's realtime block (lateness of the command deadlines, frames shown).");
  drive->add_option("--scenario,-s", args->scenario, "scenario YAML file (see scenarios/README.md)")
      ->required();
  drive->add_option("--mode,-m", args->mode, "one mode: nodelay, delayed, smith or srpt")->required();
  drive->add_option("--out,-o", args->out, "output directory (default: out)");
  drive->add_option("--seed", args->seed, "override the scenario's seed (delay draws, SUMO)");
  drive->add_option(
      "--device", args->device,
      "input device: an SDL joystick index, a part of its name, or keyboard (default: the first "
      "joystick or game controller plugged in, else the keyboard)");
  drive->add_option("--devices", args->devices_file,
                    "axis maps per device (YAML; example: scenarios/devices.yaml); default: SDL's game "
                    "controller mapping, or axis 0 steer and axis 1 throttle/brake");
  drive->add_option("--camera", args->camera, "chase (default) or birdseye");
  drive->add_option("--width", args->width, "window width in pixels (default 960)");
  drive->add_option("--height", args->height, "window height in pixels (default 600)");
  drive->add_option("--dead-zone", args->dead_zone, "steer dead zone, of the travel (default 0.05)");
  drive->add_option("--steer-gain", args->steer_gain,
                    "full steer travel = gain x the car's steer limit (default 1)");
  drive->add_option("--brake-decel", args->brake_decel,
                    "deceleration feed-forward at full brake [m/s^2] (default 6)");
  drive->add_option("--duration-s", args->duration_s,
                    "end the drive after this many seconds (default: the scenario's limit)");
  drive->add_option("--pace", args->pace, "simulated seconds per wall second (default 1: real time)");
  drive->add_option(
      "--virtual-joystick", args->virtual_joystick,
      "drive with SDL's virtual joystick moved by this script instead of a person (CSV t_s,steer,"
      "throttle,brake,plugged; docs/drive.md): for tests and demos");
  drive->add_option("--screenshot-at", args->screenshot_at_s,
                    "write the window's picture at this simulated time to OUT/<mode>/screenshot.png");
  drive->add_flag("--quiet,-q", args->quiet, "no progress or summary output");
  drive->add_flag("--no-images", args->no_images, "skip rendering the PNG images");
  drive->callback([args] { Drive(*args); });
}

}  // namespace teleopsim::cli
