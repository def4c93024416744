#include "src/sumo/bridge.h"

#include <libsumo/TraCIDefs.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "common/errors.h"
#include "src/sumo/backend.h"
#include "src/sumo/session.h"

namespace teleopsim::sumo {

const char* EgoStatusName(EgoStatus s) {
  switch (s) {
    case EgoStatus::kOk:
      return "ok";
    case EgoStatus::kEgoEndOfRoute:
      return "end_of_route";
    case EgoStatus::kEgoOffNetwork:
      return "off_network";
    case EgoStatus::kEgoRemoved:
      return "removed";
  }
  return "unknown";
}

void SumoBridge::Config::Validate() const {
  const std::string file = source_file.empty() ? net_file : source_file;
  auto require = [&](bool ok, const std::string& field, const std::string& msg) {
    if (!ok) throw InputError(file, field, msg);
  };
  require(!net_file.empty(), "net", "no SUMO network given");
  require(step_s > 0 && step_s <= 1.0, "step_s", "SUMO step must be in (0, 1] s");
  require(!route_edges.empty(), "route.edges", "the route has no edges");
  require(!ego_id.empty(), "ego_id", "must not be empty");
  require(ego_length_m > 0 && ego_width_m > 0, "ego size", "length and width must be > 0");
  require(cg_to_front_bumper_m > 0 && cg_to_front_bumper_m <= ego_length_m, "cg_to_front_bumper_m",
          "must be in (0, length]");
  require(ego_max_speed_mps > 0, "ego_max_speed_mps", "must be > 0");
  require(keep_route_mode == 2 || keep_route_mode == 3, "keep_route_mode",
          "must be 2 (exact position) or 3 (exact position, mapped onto the route)");
  // Stay clear of the route's last metre, where SUMO would end the ego's trip by itself.
  require(end_of_route_margin_m >= 1.0, "end_of_route_margin_m", "must be >= 1 m");
  require(off_route_distance_m > 0, "off_route_distance_m", "must be > 0");
  require(warmup_s >= 0, "warmup_s", "must be >= 0");
  require(perception.range_m > 0 && perception.foe_range_m > 0, "perception", "ranges must be > 0");
  require(signal_priority_distance_m >= 0 && signal_yellow_s >= 0 && signal_all_red_s >= 0, "signal priority",
          "distances and times must be >= 0");
}

SumoBridge::SumoBridge(Config config) : config_(std::move(config)) {}

SumoBridge::~SumoBridge() = default;  // session_ closes the simulation

void SumoBridge::Start(const PlanarPose& ego_cg) {
  TELEOPSIM_CHECK(!session_, "SumoBridge::Start called twice");
  config_.Validate();
  const std::string file = config_.source_file.empty() ? config_.net_file : config_.source_file;
  std::ostringstream step;
  step.precision(17);
  step << config_.step_s;
  std::vector<std::string> options = {
      "--step-length",      step.str(), "--seed",  std::to_string(config_.seed),
      "--collision.action", "warn",     "--begin", "0"};
  options.insert(options.end(), config_.extra_options.begin(), config_.extra_options.end());
  SumoLaunch launch;
  launch.use_traci = config_.use_traci;
  launch.binary = config_.traci_binary;
  session_ = std::make_unique<SumoSession>(
      SumoFiles{config_.net_file, config_.demand_files, config_.additional_files}, options, launch);
  api_ = &session_->Api();
  Backend& api = *api_;
  try {
    centre_line_ = ReadRouteCentreLine(api, config_.route_edges, config_.route_lane, file);
    SignalPreemption::Config signal_config;
    signal_config.enabled = config_.ego_signal_priority;
    signal_config.distance_m = config_.signal_priority_distance_m;
    signal_config.yellow_s = config_.signal_yellow_s;
    signal_config.all_red_s = config_.signal_all_red_s;
    signal_config.ego_length_m = config_.ego_length_m;
    signals_.emplace(signal_config, api, config_.route_edges, centre_line_);
    perception_.emplace(config_.perception, api, centre_line_, config_.ego_id);
    // Warm-up without the ego, so the background traffic is in its steady state when the run
    // begins; then wait (at most kMaxExtraWait) until no background vehicle is near the ego's
    // start, so inserting the ego does not place it on top of one.
    if (config_.warmup_s > 0) {
      constexpr double kMaxExtraWait = 60.0, kClearance = 3.0;  // [s], [m] around the footprint
      OrientedBox clear =
          FootprintFromPose(ego_cg, config_.ego_length_m, config_.ego_width_m, config_.cg_to_front_bumper_m);
      clear.length_m += 2 * kClearance;
      clear.width_m += 2 * kClearance;
      const auto steps = static_cast<long>(std::llround(config_.warmup_s / config_.step_s));
      const auto extra = static_cast<long>(std::llround(kMaxExtraWait / config_.step_s));
      for (long k = 0; k < steps + extra; ++k) {
        api.Step();
        if (k + 1 < steps) continue;
        ReadVehicles();
        if (CollidingVehicles(clear).empty()) break;
      }
      vehicles_.clear();
    }
    const std::string type = config_.ego_id + "_type";
    api.AddVehicleType(type, config_.ego_length_m, config_.ego_width_m, config_.ego_max_speed_mps);
    const std::string route = config_.ego_id + "_route";
    api.AddRoute(route, config_.route_edges);
    const SumoPose b = CgToSumo(ego_cg, config_.cg_to_front_bumper_m);
    const CentreLineProjection pr = ProjectOnCentreLine(centre_line_, {b.x, b.y}, 0.0, centre_line_.Length());
    if (pr.distance > config_.off_route_distance_m) {
      throw InputError(
          file, "start",
          "the ego's start pose is " + std::to_string(pr.distance) + " m from the route centre line");
    }
    const double first_lane_len = centre_line_.pieces.front().s1;
    const double depart_pos = std::clamp(pr.s, 0.0, std::max(0.0, first_lane_len - 0.1));
    api.AddControlledVehicle(config_.ego_id, route, type, centre_line_.lanes.entry.front(), depart_pos);
    ego_in_sumo_ = true;
    ego_front_s_ = pr.s;
  } catch (const InputError&) {
    api_ = nullptr;
    perception_.reset();
    signals_.reset();
    session_.reset();
    throw;
  } catch (const std::exception& e) {  // TraCIException, or a lost TraCI connection
    api_ = nullptr;
    perception_.reset();
    signals_.reset();
    session_.reset();
    throw InputError(file, "", std::string("SUMO rejected the ego: ") + e.what());
  }
  if (MoveEgo(ego_cg) != EgoStatus::kOk || Step() != EgoStatus::kOk) {
    const std::string why = last_error_;
    api_ = nullptr;
    perception_.reset();
    signals_.reset();
    session_.reset();
    throw InputError(file, "start", "the ego could not be placed at its start pose: " + why);
  }
}

int SumoBridge::Close() {
  if (closed_warnings_) return *closed_warnings_;
  TELEOPSIM_CHECK(session_ != nullptr, "SumoBridge closed before Start");
  perception_.reset();
  signals_.reset();
  api_ = nullptr;
  closed_warnings_ = session_->Close();
  session_.reset();
  return *closed_warnings_;
}

double SumoBridge::Time() const {
  TELEOPSIM_CHECK(session_ != nullptr, "SumoBridge used before Start");
  return api_->Time();
}

NetworkGeometry SumoBridge::Geometry() const {
  TELEOPSIM_CHECK(session_ != nullptr, "SumoBridge used before Start");
  return ReadNetworkGeometry(*api_);
}

void SumoBridge::EnterRemoved(EgoStatus status, const std::string& why) {
  status_ = status;
  last_error_ = why;
  if (ego_in_sumo_ && !sim_failed_) {
    try {
      api_->RemoveVehicle(config_.ego_id);
    } catch (const std::exception&) {
      // Already gone: nothing to remove.
    }
  }
  ego_in_sumo_ = false;
  // Give junctions still pre-empted for the ego their program back.
  if (signals_) signals_->Release(!sim_failed_);
}

EgoStatus SumoBridge::MoveEgo(const PlanarPose& ego_cg) {
  TELEOPSIM_CHECK(session_ != nullptr, "SumoBridge used before Start");
  if (status_ != EgoStatus::kOk) return status_;
  const SumoPose b = CgToSumo(ego_cg, config_.cg_to_front_bumper_m);
  // Search a window around the last progress: the ego moves < 1 m per step, and a route that
  // passes near itself (urban loops) must not snap to a later or earlier part.
  constexpr double kBackWindow = 20.0, kAheadWindow = 50.0;  // [m]
  const CentreLineProjection pr =
      ProjectOnCentreLine(centre_line_, {b.x, b.y}, ego_front_s_ - kBackWindow, ego_front_s_ + kAheadWindow);
  if (pr.distance > config_.off_route_distance_m) {
    EnterRemoved(EgoStatus::kEgoOffNetwork,
                 "ego front bumper " + std::to_string(pr.distance) + " m from the route centre line");
    return status_;
  }
  ego_front_s_ = pr.s;
  ego_cg_ = ego_cg;
  if (ego_front_s_ >= centre_line_.Length() - config_.end_of_route_margin_m) {
    EnterRemoved(EgoStatus::kEgoEndOfRoute, "ego reached the end of its route");
    return status_;
  }
  try {
    // Stand/move hysteresis for SUMO's right-of-way model of the ego (bridge.h).
    constexpr double kStandSpeed = 0.2, kMoveSpeed = 0.5;  // [m/s]
    if (last_bumper_) {
      const double v = std::hypot(b.x - last_bumper_->first, b.y - last_bumper_->second) / config_.step_s;
      const bool yields = ego_yields_in_sumo_ ? v < kMoveSpeed : v < kStandSpeed;
      if (yields != ego_yields_in_sumo_) {
        api_->SetVehicleSpeedMode(config_.ego_id, yields ? 31 : 0);
        ego_yields_in_sumo_ = yields;
      }
    }
    last_bumper_ = {b.x, b.y};
    api_->MoveToXY(config_.ego_id, b.x, b.y, b.angle_deg, config_.keep_route_mode);
    if (signals_ && !signals_->Approaches().empty()) signals_->Update(api_->Time(), ego_front_s_);
  } catch (const std::exception& e) {  // TraCIException, or a lost TraCI connection
    EnterRemoved(EgoStatus::kEgoRemoved, std::string("SUMO rejected moving the ego: ") + e.what());
  }
  return status_;
}

EgoStatus SumoBridge::Step() {
  TELEOPSIM_CHECK(session_ != nullptr, "SumoBridge used before Start");
  if (sim_failed_) return status_;
  try {
    const auto t0 = std::chrono::steady_clock::now();
    api_->Step();
    step_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  } catch (const std::exception& e) {
    sim_failed_ = true;
    vehicles_.clear();
    EnterRemoved(EgoStatus::kEgoRemoved, std::string("SUMO step failed: ") + e.what());
    // libsumo throws without logging: the session's block in the SUMO log gets it.
    session_->AddNote("teleopsim: " + last_error_);
    return status_;
  }
  try {
    scripted_.Update(*api_, api_->Time());  // scripted traffic events due after this step
    if (ego_in_sumo_) {
      for (const std::string& id : api_->ArrivedIDs()) {
        if (id == config_.ego_id) {
          ego_in_sumo_ = false;  // already gone: nothing to remove
          EnterRemoved(EgoStatus::kEgoRemoved, "SUMO removed the ego");
          break;
        }
      }
    }
    if (ego_in_sumo_ && (config_.keep_route_mode & 1) == 0) {
      // keepRoute without the route bit: SUMO may have replaced the route by the current
      // edge (sumo-cosim.md, #6140); put the remaining scenario edges back.
      const std::vector<std::string> r = api_->VehicleRoute(config_.ego_id);
      const std::string road = api_->VehicleRoad(config_.ego_id);
      const auto& edges = config_.route_edges;
      const auto it = std::find(edges.begin(), edges.end(), road);
      if (it != edges.end() && r.size() != static_cast<std::size_t>(edges.end() - it)) {
        api_->SetVehicleRoute(config_.ego_id, std::vector<std::string>(it, edges.end()));
      }
    }
    const auto r0 = std::chrono::steady_clock::now();
    ReadVehicles();
    read_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - r0).count();
    const auto n = static_cast<long>(vehicles_.size());
    vehicle_reads_ += n;
    min_vehicles_ = counted_ ? std::min(min_vehicles_, n) : n;
    max_vehicles_ = counted_ ? std::max(max_vehicles_, n) : n;
    counted_ = true;
    constexpr double kHaltingSpeed = 0.1;  // [m/s] SUMO's threshold for "halting"
    for (const auto& v : vehicles_) halting_reads_ += v.speed_mps < kHaltingSpeed;
    if (ego_in_sumo_ && config_.perception.enabled) {
      const auto t0 = std::chrono::steady_clock::now();
      street_ = perception_->Perceive(ego_cg_, ego_front_s_, vehicles_);
      perception_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
  } catch (const std::exception& e) {
    EnterRemoved(EgoStatus::kEgoRemoved, std::string("SUMO call failed after a step: ") + e.what());
  }
  return status_;
}

void SumoBridge::ReadVehicles() {
  vehicles_.clear();
  for (const std::string& id : api_->VehicleIDs()) {
    if (id == config_.ego_id) continue;
    auto it = sizes_.find(id);
    if (it == sizes_.end())
      it = sizes_.emplace(id, Size{api_->VehicleLength(id), api_->VehicleWidth(id)}).first;
    const auto [px, py] = api_->VehiclePosition(id);
    BackgroundVehicle v;
    v.id = id;
    v.length_m = it->second.length_m;
    v.width_m = it->second.width_m;
    v.pose = SumoToCg({px, py, api_->VehicleAngle(id)}, 0.5 * v.length_m);
    v.speed_mps = api_->VehicleSpeed(id);
    vehicles_.push_back(std::move(v));
  }
}

std::vector<std::string> SumoBridge::CollidingVehicles(const OrientedBox& ego) const {
  std::vector<std::string> out;
  const double ego_r = 0.5 * std::hypot(ego.length_m, ego.width_m);
  for (const auto& v : vehicles_) {
    const OrientedBox box = v.Footprint();
    // Bounding-circle pre-check before the separating-axis test.
    if ((box.centre - ego.centre).norm() > ego_r + 0.5 * std::hypot(v.length_m, v.width_m)) continue;
    if (Overlap(ego, box)) out.push_back(v.id);
  }
  return out;
}

}  // namespace teleopsim::sumo
