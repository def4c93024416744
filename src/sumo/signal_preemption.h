#pragma once
// SignalPreemption: gives the ego right of way at the signalised junctions on its route
// (docs/networks.md "Red lights and the ego"). Our controller steers and holds V_ref but does
// not see signals, so background traffic is stopped for the ego instead, emergency-vehicle
// style: as the ego approaches, the junction's links from other approaches go yellow, then
// all red, then the ego's approach gets green; once the ego has left the junction the
// junction's fixed-time program is restored.
//
// Construction (once, after SUMO has loaded the network): an approach is a pair (signal tls,
// route edge i) such that some link of tls leads from edge i onto route edge i + 1. For it
//   stop_s  = end of edge i's lane on the route centre line (the stop line)
//   clear_s = end of the junction's internal lanes after edge i + ego_length_m
// (the ego's rear has left the junction). Approaches are ordered by stop_s. With
// Config::enabled false there are none and the block never calls SUMO.
//
// Inputs per step:  t (SUMO time [s]), s (arc length of the ego's front bumper on the route
//                   centre line [m]).
// Outputs:          traffic-light commands (TrafficLightApi::TlsSetState / TlsSetProgram).
// State per approach: phase in {idle, yellow, all_red, green, done}, t0 (time the
//                   pre-emption began), the program and the signal state at t0.
// Update, per approach not done (e = state at t0, per link k; ego(k): link k leaves edge i):
//   s >= clear_s                    -> done; restore the program unless still idle
//   idle,    s >= stop_s - distance -> yellow, t0 = t, ++preemptions:
//            ego(k): G if e[k] in {G, g} else r;  others: y if e[k] in {G, g, y, Y} else r
//   yellow,  t - t0 >= yellow_s     -> all_red: ego(k) as above, others r
//   all_red, t - t0 >= yellow_s + all_red_s -> green: ego(k) G, others r
// A link index beyond the length of e counts as r.
#include <string>
#include <vector>

#include "src/sumo/backend.h"
#include "src/sumo/network.h"

namespace teleopsim::sumo {

class SignalPreemption {
 public:
  struct Config {
    bool enabled = true;
    double distance_m = 60.0;   // pre-empt when the front bumper is this close to the stop line
    double yellow_s = 3.0;      // other approaches' yellow
    double all_red_s = 1.0;     // all red before the ego's green
    double ego_length_m = 3.9;  // the ego has left the junction when its rear has
  };

  enum class Phase { kIdle, kYellow, kAllRed, kGreen, kDone };

  // One junction the ego crosses: from route edge route_index onto route_index + 1.
  struct Approach {
    std::string tls;
    int route_index = 0;
    double stop_s = 0;           // stop line on the centre line [m]
    double clear_s = 0;          // the ego has left the junction [m]
    std::vector<bool> ego_link;  // per link index: leaves the ego's approach edge
    Phase phase = Phase::kIdle;
    double t0 = 0;            // [s] when the pre-emption began
    std::string program;      // the fixed-time program to restore
    std::string entry_state;  // signal state when the pre-emption began
  };

  // Finds the approaches on the route (reads TlsIDs and TlsLinks when enabled; SUMO errors
  // propagate). `lights` must outlive the block. Times and distances must be >= 0 (checked:
  // the caller validates user input).
  SignalPreemption(const Config& config, TrafficLightApi& lights, const std::vector<std::string>& route_edges,
                   const RouteCentreLine& centre_line);

  // One step with the ego's front bumper at s at time t (see the table above). SUMO errors
  // propagate (the bridge then ends the ego's run and calls Release).
  void Update(double t, double s);
  // The ego is gone: every approach becomes done. With restore_programs, junctions still
  // pre-empted get their program back (a failing call is skipped: the simulation is failing).
  void Release(bool restore_programs);

  const std::vector<Approach>& Approaches() const { return approaches_; }
  // Number of pre-emptions started so far.
  int Preemptions() const { return preemptions_; }

 private:
  Config config_;
  TrafficLightApi* lights_;
  std::vector<Approach> approaches_;
  int preemptions_ = 0;
};

}  // namespace teleopsim::sumo
