// The Ipopt augmented-system solver on StageRiccati (teleop/stage_kkt.h): only with the
// Ipopt version whose internal interface teleop/ipopt_abi.h declares.
#pragma once

#include "teleop/ipopt_abi.h"
#include "teleop/stage_kkt.h"

#if TELEOPSIM_IPOPT_CUSTOM_KKT

namespace teleopsim::teleop {

// For IpoptApplication::OptimizeNLP(nlp, new AlgorithmBuilder(solver)) with the option
// linear_solver = custom. Systems that do not have the stage structure of `layout` (or
// carry the regularisation delta_c, or the restoration phase's D_c / D_d) are factorised
// by a general sparse LDL' (Eigen, AMD ordering) instead; `stats` counts both.
Ipopt::SmartPtr<Ipopt::AugSystemSolver> MakeStageKktSolver(StageLayout layout,
                                                            KktSolverStats* stats);

}  // namespace teleopsim::teleop

#endif
