#pragma once
// The mode factory: which blocks each way of driving puts into the loop's diagram
// (src/sim/loop.h). One place decides it; the loop itself knows no mode.
//
//   mode     station               downlink        uplink          vehicle side
//   nodelay  StanleyStation        zero delay (*)  zero delay      SteerVehicleSide
//   delayed  StanleyStation        4G (tau2)       4G (tau1)       SteerVehicleSide
//   smith    SmithStation          4G              4G              SteerVehicleSide
//   srpt     PoseSelectorStation   4G              4G              SrptVehicleSide (NMPC 50 Hz)
//
// (*) nodelay's link is the ideal of no delay: a frame is captured at every command instant
// (its frame schedule is the command schedule) and both directions deliver in the same
// tick; the scenario's outages do not apply to it. The 4G directions are the scenario's
// link (delay model per direction, seeded per direction from the run's seed, outages).
//
// The station's and the NMPC's single-track model is World::controller_model (paper Table I
// unless the scenario names another file); tau1 as the station knows it is the uplink's
// nominal delay (its constant, or the GEV's location mu; paper Section II-A).
#include <memory>
#include <string>

#include "src/sim/schedule.h"
#include "src/sim/simulation.h"
#include "teleop/channel.h"
#include "teleop/messages.h"
#include "teleop/station.h"
#include "teleop/vehicle_side.h"

namespace teleopsim::sim {

struct ModeDiagram {
  std::unique_ptr<teleop::Station> station;
  std::unique_ptr<teleop::VehicleSide> vehicle_side;
  std::unique_ptr<teleop::FifoChannel<teleop::StateFrame>> downlink;
  std::unique_ptr<teleop::FifoChannel<teleop::UplinkMessage>> uplink;
  ScheduleTable schedule;  // the scenario's rates with this mode's frames and vehicle update
};

// v_ref_mps: the run's reference speed (the scenario's for the mode, or an override).
ModeDiagram MakeModeDiagram(const World& world, Mode mode, double v_ref_mps, const RunOptions& options);

// The diagram as text (`teleopsim run --print-diagram`): blocks, their ports, the link
// directions and the schedule table.
std::string DescribeModeDiagram(const World& world, Mode mode, double v_ref_mps, const ModeDiagram& diagram);

// Stream seeds of the run's random sources: SplitMix64 of (seed, stream), independent and
// reproducible. Streams: 1 downlink delays, 2 uplink delays, 3 downlink loss, 4 uplink loss,
// 5 downlink jitter, 6 uplink jitter.
std::uint64_t StreamSeed(std::uint64_t seed, std::uint64_t stream);

}  // namespace teleopsim::sim
