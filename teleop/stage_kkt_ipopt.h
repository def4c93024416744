// StageKktPlugin: the Riccati KKT solver (teleop/stage_kkt_map.h on teleop/stage_kkt.h) as
// Ipopt's augmented-system solver (docs/nmpc.md, "Structured KKT solver").
//
// Inputs: the NLP (Ipopt's NLP view of a TNLP, built by the caller) and an IpoptApplication
//   whose option linear_solver is "custom". Outputs: Ipopt's return status; the KKT
//   counters in *stats. State: Ipopt's algorithm builder holding the solver, kept across
//   solves (first call OptimizeNLP, later ReOptimizeNLP).
// Systems that do not have the stage structure of `layout` (or carry the regularisation
// delta_c, or the restoration phase's D_c / D_d) are factorised by a general sparse LDL'
// (AugSystemLdlt) instead; `stats` counts both.
//
// Only stage_kkt_ipopt.cc sees teleop/ipopt_abi.h (Ipopt internals the Debian package does
// not install). The one guard that decides whether this Ipopt is the version it was written
// for is the #if at the top of teleop/ipopt_abi.h; Available() reports it at run time, and
// with any other version Create() returns nullptr (the caller keeps Ipopt's MUMPS path).
#pragma once

#include <coin/IpReturnCodes.hpp>
#include <coin/IpSmartPtr.hpp>
#include <memory>

#include "teleop/stage_kkt_map.h"

namespace Ipopt {
class IpoptApplication;
class NLP;
}  // namespace Ipopt

namespace teleopsim::teleop {

class StageKktPlugin {
 public:
  // True when built against the Ipopt version whose internals teleop/ipopt_abi.h declares.
  static bool Available();
  // nullptr unless Available(). `stats` (may be null) must outlive the plug-in.
  static std::unique_ptr<StageKktPlugin> Create(StageLayout layout, KktSolverStats* stats);
  ~StageKktPlugin();
  StageKktPlugin(const StageKktPlugin&) = delete;
  StageKktPlugin& operator=(const StageKktPlugin&) = delete;

  // What OptimizeTNLP / ReOptimizeTNLP do, with this solver inside: the same `nlp` on every
  // call. May throw what Ipopt throws.
  Ipopt::ApplicationReturnStatus Optimize(Ipopt::IpoptApplication& app,
                                          const Ipopt::SmartPtr<Ipopt::NLP>& nlp);

 private:
  struct Impl;
  explicit StageKktPlugin(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace teleopsim::teleop
