#pragma once
// The numbers of the SRPT loop (paper Section II-C) that several blocks must agree on,
// written once: the station's pose selector and the scenario loader (mu_cons), the
// vehicle's SRPT controller and NMPC (both), and the simulation loop that schedules the
// NMPC (the period).
#include "common/sim_time.h"

namespace teleopsim::teleop {

// Conservative friction coefficient mu_cons when none is assigned: the paper's value for
// dry asphalt (Section II-C: "mu_cons = 0.90 or 0.25" for dry asphalt or snow). Default of a
// scenario section, of PoseCommand and NmpcProblem, and what the SRPT controller uses
// before its first pose arrives.
inline constexpr double kDefaultMuCons = 0.9;

// NMPC update period: 50 Hz (paper Section III: real time at 50 Hz). The NMPC's interval
// equals it, since the warm start shifts by one interval per update: N = horizon / period.
inline constexpr SimTime kNmpcPeriod = 20'000;                  // [us]
inline constexpr double kNmpcPeriodS = ToSeconds(kNmpcPeriod);  // [s]; rounds to the double 0.02

}  // namespace teleopsim::teleop
