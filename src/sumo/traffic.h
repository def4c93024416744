#pragma once
// Traffic: the loop's port to the traffic simulation (docs/architecture.md, "The loop as a
// diagram"). SumoBridge implements it with SUMO; the loop's unit test with a scripted fake.
//
//   Input  (per traffic step): the ego's CG pose from the plant, MoveEgo(pose), then Step().
//   Output (after each step):  the ego's status, the background vehicles at the step's time
//                              (footprints, speeds), the ids of those overlapping a footprint,
//                              and the street as the ego's camera sees it (Street(): road users
//                              near the ego, the next signal, the next minor link's foes).
// Once MoveEgo or Step returns anything but kOk the ego is out of the simulation for good
// (sticky), and the loop ends the run.
#include <string>
#include <vector>

#include "src/sumo/footprint.h"
#include "src/sumo/frames.h"
#include "teleop/street.h"

namespace teleopsim::sumo {

enum class EgoStatus {
  kOk,             // the ego is in SUMO and was moved
  kEgoEndOfRoute,  // the ego reached the end of its route (removed from SUMO)
  kEgoOffNetwork,  // the ego is too far from its route centre line (removed from SUMO)
  kEgoRemoved,     // SUMO removed the ego or rejected a call (LastError() says why)
};
const char* EgoStatusName(EgoStatus s);

struct BackgroundVehicle {
  std::string id;
  PlanarPose pose;  // centre of the footprint rectangle, yaw CCW from east
  double length_m = 0, width_m = 0;
  double speed_mps = 0;
  OrientedBox Footprint() const { return {{pose.x, pose.y}, pose.yaw, length_m, width_m}; }
};

class Traffic {
 public:
  virtual ~Traffic() = default;
  virtual EgoStatus MoveEgo(const PlanarPose& ego_cg) = 0;
  virtual EgoStatus Step() = 0;
  virtual const std::vector<BackgroundVehicle>& Vehicles() const = 0;
  // Ids of background vehicles whose footprint overlaps `ego` (sumo/footprint.h).
  virtual std::vector<std::string> CollidingVehicles(const OrientedBox& ego) const = 0;
  // The street around the ego after the last Step() (sumo/perception.h).
  virtual const teleop::StreetView& Street() const = 0;
  // Why the ego left the simulation ("" if it did not or no reason is known).
  virtual const std::string& LastError() const = 0;
  // Wall time spent so far inside Step(), by part (for `bench run`; zeros if not measured).
  struct Timing {
    double step_s = 0;        // SUMO's own simulation step
    double read_s = 0;        // reading every background vehicle's pose, speed and size
    double perception_s = 0;  // the street in the frame (sumo/perception.h)
    long vehicle_reads = 0;   // background vehicles read, summed over the steps
    // Of those, standing (speed < 0.1 m/s, SUMO's "halting"): a network full of vehicles can
    // be a gridlock, and a benchmark should say so.
    long halting_reads = 0;
    long min_vehicles = 0, max_vehicles = 0;  // fewest / most background vehicles after a step
  };
  virtual Timing StepTiming() const { return {}; }
};

}  // namespace teleopsim::sumo
