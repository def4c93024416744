#include "src/sim/modes.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "common/units.h"
#include "teleop/delay.h"
#include "teleop/pose_selector.h"
#include "teleop/smith.h"
#include "teleop/srpt_controller.h"
#include "teleop/stanley.h"

namespace teleopsim::sim {
namespace {

using teleop::FifoChannel;
using teleop::StateFrame;
using teleop::UplinkMessage;

// A link direction of the scenario's 4G link, with the outages that apply to it.
// Its random streams: delays, loss and jitter from three stream seeds (StreamSeed) so each
// can be switched on without changing the others' draws.
template <class Packet>
std::unique_ptr<FifoChannel<Packet>> FourGDirection(const teleop::DelaySpec& spec,
                                                    const teleop::LossSpec& loss,
                                                    const teleop::JitterSpec& jitter, std::uint64_t run_seed,
                                                    std::uint64_t delay_stream,
                                                    const std::vector<LinkConfig::Outage>& outages,
                                                    LinkDirection direction) {
  auto model = teleop::WithJitter(teleop::MakeDelayModel(spec, StreamSeed(run_seed, delay_stream)), jitter,
                                  StreamSeed(run_seed, delay_stream + 4));
  auto ch = std::make_unique<FifoChannel<Packet>>(std::move(model));
  ch->SetLoss(teleop::MakeLossModel(loss, StreamSeed(run_seed, delay_stream + 2)));
  for (const auto& o : outages)
    if (o.direction == LinkDirection::kBoth || o.direction == direction)
      ch->AddOutage(FromSeconds(o.from_s), FromSeconds(o.to_s));
  return ch;
}

template <class Packet>
std::unique_ptr<FifoChannel<Packet>> ZeroDelayDirection() {
  teleop::DelaySpec zero;
  zero.kind = teleop::DelaySpec::Kind::kConstant;
  zero.constant_ms = 0.0;
  return std::make_unique<FifoChannel<Packet>>(teleop::MakeDelayModel(zero, 0));
}

// tau1 as the station knows it: the uplink's nominal constant (paper Section II-A).
SimTime NominalUplinkDelay(const LinkConfig& link) {
  const double ms =
      link.uplink.kind == teleop::DelaySpec::Kind::kConstant ? link.uplink.constant_ms : link.uplink.mu_ms;
  return FromSeconds(ms * 1e-3);
}

teleop::StanleyParams StanleyFor(const World& world) {
  teleop::StanleyParams sp;
  sp.k = world.scenario.stanley_k;
  sp.steer_max_rad = DegToRad(world.vehicle.steer_max_deg);
  sp.lf_m = world.vehicle.lf_m;
  return sp;
}

std::unique_ptr<teleop::SrptController> MakeSrptController(const World& world, const RunOptions& options) {
  const Scenario& sc = world.scenario;
  const vehicle::VehicleParams& vp = world.vehicle;
  teleop::NmpcConfig nc;
  nc.horizon_s = sc.srpt_horizon_s;
  // One NMPC interval per update (teleop/srpt_defaults.h): N = 50 for the paper's 1 s.
  nc.num_intervals = static_cast<int>(std::lround(sc.srpt_horizon_s / teleop::kNmpcPeriodS));
  nc.stage_cost_times_dt = sc.srpt_cost_scaling == CostScaling::kAcados;
  nc.kkt = sc.srpt_kkt_solver;
  nc.solver = sc.srpt_solver;
  nc.steer_rate_max_deg_s = vp.steer_rate_max_deg_s;
  nc.steer_max_deg = vp.steer_max_deg;
  nc.decel_max_per_mu = sc.srpt_decel_max_per_mu;
  // Reproducibility: a wall-clock deadline would make the applied plan depend on the
  // machine's load, and the metrics with it. In simulation each solve is bounded by
  // Ipopt's iteration limit instead; its wall time is measured and reported (nmpc block),
  // and `bench nmpc` checks the real-time budget. docs/nmpc.md.
  nc.deadline_ms = 0.0;
  teleop::SrptConfig rc;
  rc.update_period_s = teleop::kNmpcPeriodS;
  rc.pose_timeout_s = sc.srpt_pose_timeout_s;
  rc.time_budget_ms = 0.0;
  rc.record_path = options.nmpc_record_path;
  return std::make_unique<teleop::SrptController>(world.controller_model, nc, rc);
}

teleop::LongitudinalOperator OperatorFor(const World& world, double v_ref_mps) {
  teleop::TrafficOperatorParams p = world.scenario.longitudinal;
  p.corridor.half_width_m = 0.5 * world.vehicle.width_m + p.corridor_margin_m;
  p.ego_length_m = world.vehicle.length_m;
  p.wheelbase_m = world.vehicle.lf_m + world.vehicle.lr_m;
  p.steer_rate_max_rad_s = DegToRad(world.vehicle.steer_rate_max_deg_s);
  p.Validate();
  return teleop::LongitudinalOperator(&world.reference, p, v_ref_mps, world.vehicle.cg_to_front_bumper_m,
                                      1.0 / world.scenario.link.command_rate_hz);
}

std::string DescribeDelay(const teleop::DelaySpec& d) {
  char buf[200];
  switch (d.kind) {
    case teleop::DelaySpec::Kind::kConstant:
      std::snprintf(buf, sizeof buf, "constant %.6g ms", d.constant_ms);
      break;
    case teleop::DelaySpec::Kind::kGev:
      std::snprintf(buf, sizeof buf, "GEV(xi %.6g, mu %.6g ms, sigma %.6g ms)", d.xi, d.mu_ms, d.sigma_ms);
      break;
    case teleop::DelaySpec::Kind::kTrace:
      std::snprintf(buf, sizeof buf, "trace %s%s", d.trace_path.c_str(), d.trace_loop ? " (looped)" : "");
      break;
  }
  return buf;
}

std::string DescribeOutages(const LinkConfig& link, LinkDirection direction) {
  std::string s;
  char buf[96];
  for (const auto& o : link.outages) {
    if (o.direction != LinkDirection::kBoth && o.direction != direction) continue;
    std::snprintf(buf, sizeof buf, "%s[%.6g, %.6g) s", s.empty() ? ", outages " : " ", o.from_s, o.to_s);
    s += buf;
  }
  return s;
}

}  // namespace

std::string DescribeModeDiagram(const World& world, Mode mode, double v_ref_mps, const ModeDiagram& d) {
  const Scenario& sc = world.scenario;
  std::ostringstream o;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s at %.6g km/h\n", ModeName(mode), MpsToKmh(v_ref_mps));
  o << buf;
  const bool ideal = mode == Mode::kNoDelay;
  const std::string down =
      ideal ? "zero delay (ideal)"
            : DescribeDelay(sc.link.downlink) + DescribeOutages(sc.link, LinkDirection::kDownlink);
  const std::string up =
      ideal ? "zero delay (ideal)"
            : DescribeDelay(sc.link.uplink) + DescribeOutages(sc.link, LinkDirection::kUplink);
  const auto row = [&](const char* block, const char* type, const std::string& ports) {
    std::snprintf(buf, sizeof buf, "  %-9s %-20s %s\n", block, type, ports.c_str());
    o << buf;
  };
  char step[64];
  std::snprintf(step, sizeof step, " (step %.6g ms)", d.schedule.traffic_period * 1e-3);
  row("block", "type", "inputs -> outputs");
  row("traffic", "SUMO", std::string("ego pose -> background vehicles, ego status") + step);
  row("plant", "vehicle::Car", "CarCommand -> CarState (14-dof, RK4)");
  row("camera", "capture", "CarState -> StateFrame (stamped at capture)");
  row("downlink", "FifoChannel", "StateFrame -> StateFrame: " + down);
  row("station", d.station->Name(), "StateFrame -> UplinkMessage");
  row("uplink", "FifoChannel", "UplinkMessage -> UplinkMessage: " + up);
  row("vehicle", d.vehicle_side->Name(), "UplinkMessage, local CarState -> CarCommand");
  o << "  schedule\n" << d.schedule.Describe();
  return o.str();
}

std::uint64_t StreamSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ULL + stream + 0x632BE59BD9B4E5ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

ModeDiagram MakeModeDiagram(const World& world, Mode mode, double v_ref_mps, const RunOptions& options) {
  const Scenario& sc = world.scenario;
  ModeDiagram d;
  d.schedule.traffic_period = FromSeconds(sc.sumo_step_s);
  d.schedule.frame_rate_hz = sc.link.frame_rate_hz;
  d.schedule.command_rate_hz = sc.link.command_rate_hz;

  if (mode == Mode::kNoDelay) {
    d.schedule.frame_rate_hz = sc.link.command_rate_hz;
    d.downlink = ZeroDelayDirection<StateFrame>();
    d.uplink = ZeroDelayDirection<UplinkMessage>();
  } else {
    d.downlink = FourGDirection<StateFrame>(sc.link.downlink, sc.link.downlink_loss, sc.link.downlink_jitter,
                                            sc.seed, 1, sc.link.outages, LinkDirection::kDownlink);
    d.uplink = FourGDirection<UplinkMessage>(sc.link.uplink, sc.link.uplink_loss, sc.link.uplink_jitter,
                                             sc.seed, 2, sc.link.outages, LinkDirection::kUplink);
  }

  const SimTime tau1 = NominalUplinkDelay(sc.link);
  switch (mode) {
    case Mode::kNoDelay:
    case Mode::kDelayed:
      d.station = std::make_unique<teleop::StanleyStation>(&world.reference, StanleyFor(world),
                                                           OperatorFor(world, v_ref_mps));
      d.vehicle_side = std::make_unique<teleop::SteerVehicleSide>(v_ref_mps);
      break;
    case Mode::kSmith: {
      teleop::SmithConfig cfg;
      cfg.form =
          sc.smith_form == SmithFormChoice::kPaper ? teleop::SmithForm::kPaper : teleop::SmithForm::kSe2;
      cfg.tau1 = tau1;
      cfg.initial_speed_mps = v_ref_mps;  // P' starts in the same steady state as the car
      d.station = std::make_unique<teleop::SmithStation>(
          &world.reference, StanleyFor(world),
          teleop::SmithPredictor(world.controller_model, world.vehicle, cfg), OperatorFor(world, v_ref_mps));
      d.vehicle_side = std::make_unique<teleop::SteerVehicleSide>(v_ref_mps);
      break;
    }
    case Mode::kSrpt: {
      teleop::PoseSelectorConfig psc;
      psc.tau1 = tau1;
      psc.horizon_s = sc.srpt_horizon_s;
      teleop::MuConsTable mu;
      for (std::size_t i = 0; i < world.sections.size(); ++i)
        mu.ranges.push_back({world.sections[i].start_m, world.sections[i].end_m, sc.sections[i].mu_cons});
      d.station = std::make_unique<teleop::PoseSelectorStation>(&world.reference, psc, std::move(mu),
                                                                OperatorFor(world, v_ref_mps));
      d.vehicle_side =
          std::make_unique<teleop::SrptVehicleSide>(MakeSrptController(world, options), v_ref_mps);
      break;
    }
  }
  // A person at the station: the mode's link and vehicle side, the station's operator the input.
  if (options.human_input) {
    teleop::HumanInputParams hp = options.human_params;
    if (hp.steer_max_rad <= 0) hp.steer_max_rad = DegToRad(world.vehicle.steer_max_deg);
    if (hp.steer_rate_max_rad_s <= 0) hp.steer_rate_max_rad_s = DegToRad(world.vehicle.steer_rate_max_deg_s);
    if (hp.full_pedal_speed_mps <= 0) hp.full_pedal_speed_mps = v_ref_mps;
    if (hp.command_rate_hz <= 0) hp.command_rate_hz = sc.link.command_rate_hz;
    using Kind = teleop::HumanStation::Kind;
    const Kind kind = mode == Mode::kSmith ? Kind::kSmith : mode == Mode::kSrpt ? Kind::kPose : Kind::kSteer;
    std::optional<teleop::SmithPredictor> predictor;
    if (kind == Kind::kSmith) {
      teleop::SmithConfig cfg;
      cfg.form =
          sc.smith_form == SmithFormChoice::kPaper ? teleop::SmithForm::kPaper : teleop::SmithForm::kSe2;
      cfg.tau1 = tau1;
      cfg.initial_speed_mps = v_ref_mps;
      predictor.emplace(world.controller_model, world.vehicle, cfg);
    }
    teleop::MuConsTable mu;
    for (std::size_t i = 0; i < world.sections.size(); ++i)
      mu.ranges.push_back({world.sections[i].start_m, world.sections[i].end_m, sc.sections[i].mu_cons});
    d.station = std::make_unique<teleop::HumanStation>(
        kind, &world.reference, options.human_input, hp, std::move(predictor), std::move(mu), tau1,
        sc.srpt_horizon_s, world.vehicle.lf_m + world.vehicle.lr_m);
  }
  d.schedule.vehicle_update_period = d.vehicle_side->UpdatePeriod();
  return d;
}

}  // namespace teleopsim::sim
