#pragma once
// The enumerated choices of a study, with their names in one place: a scenario file and the
// command line spell them (`mode: srpt`, `--srpt-cost-scaling acados`), the code holds the
// enum, parsed once when the scenario or option is read, and results print the name.
//   ParseChoice(kModeNames, "srpt")  -> Mode::kSrpt      (nullopt for an unknown name)
//   ChoiceName(kModeNames, kSrpt)    -> "srpt"
//   ChoiceList(kModeNames)           -> "nodelay, delayed, smith, srpt" (for messages)
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace teleopsim {

template <class E>
struct Choice {
  E value;
  const char* name;
};

template <class E, std::size_t N>
constexpr std::optional<E> ParseChoice(const std::array<Choice<E>, N>& table, std::string_view s) {
  for (const auto& c : table)
    if (s == c.name) return c.value;
  return std::nullopt;
}

template <class E, std::size_t N>
constexpr const char* ChoiceName(const std::array<Choice<E>, N>& table, E value) {
  for (const auto& c : table)
    if (c.value == value) return c.name;
  return "?";
}

template <class E, std::size_t N>
std::string ChoiceList(const std::array<Choice<E>, N>& table) {
  std::string s;
  for (const auto& c : table) s += (s.empty() ? "" : ", ") + std::string(c.name);
  return s;
}

// The four ways of driving the car (docs/operators.md).
enum class Mode { kNoDelay, kDelayed, kSmith, kSrpt };
inline constexpr std::array<Choice<Mode>, 4> kModeNames{{{Mode::kNoDelay, "nodelay"},
                                                         {Mode::kDelayed, "delayed"},
                                                         {Mode::kSmith, "smith"},
                                                         {Mode::kSrpt, "srpt"}}};

// How the SRPT NMPC weights its stage costs (docs/nmpc.md): "sum" = the paper's eq. (cost0)
// as printed, stage terms summed; "acados" = each stage term times its interval h, as
// acados' generated solvers scale it.
enum class CostScaling { kSum, kAcados };
inline constexpr std::array<Choice<CostScaling>, 2> kCostScalingNames{
    {{CostScaling::kSum, "sum"}, {CostScaling::kAcados, "acados"}}};

// The pose part of the Smith prediction (teleop/smith.h, docs/operators.md): "paper" = the
// prediction's change added to the delayed state (the paper's eq. smith3), "se2" = composed as
// a rigid motion in the delayed pose's frame. (The teleop enum mirrors this one.)
enum class SmithFormChoice { kPaper, kSe2 };
inline constexpr std::array<Choice<SmithFormChoice>, 2> kSmithFormNames{
    {{SmithFormChoice::kPaper, "paper"}, {SmithFormChoice::kSe2, "se2"}}};

// Who solves Ipopt's KKT systems in the SRPT NMPC (docs/nmpc.md, "Structured KKT solver").
enum class KktSolver { kRiccati, kMumps };
inline constexpr std::array<Choice<KktSolver>, 2> kKktSolverNames{
    {{KktSolver::kRiccati, "riccati"}, {KktSolver::kMumps, "mumps"}}};

// Who solves the SRPT NMPC (docs/nmpc.md): Ipopt to convergence at every update, or the
// real-time iteration, one Gauss-Newton SQP step per update with a stage-structured
// interior-point QP solver ("Real-time iteration solver").
enum class NmpcSolverKind { kIpopt, kRti };
inline constexpr std::array<Choice<NmpcSolverKind>, 2> kNmpcSolverNames{
    {{NmpcSolverKind::kIpopt, "ipopt"}, {NmpcSolverKind::kRti, "rti"}}};

// Which direction of the link a scenario's outage cuts (network.outages[].direction).
// How the operator chooses its speed (teleop/traffic_operator.h): a constant V_ref (the
// paper's), or the IDM on the street it sees.
enum class Longitudinal { kCruise, kTraffic };
inline constexpr std::array<Choice<Longitudinal>, 2> kLongitudinalNames{
    {{Longitudinal::kCruise, "cruise"}, {Longitudinal::kTraffic, "traffic"}}};

// How the reference is built from the route's lane shapes (ego.reference.method): a moving
// average over smoothing_m (the hand-built shipped nets), or smoothed inside a tube around the
// lane centre with its curvature bounded by the car's turning circle (real, OSM-imported nets).
enum class ReferenceMethod { kMovingAverage, kTube };
inline constexpr std::array<Choice<ReferenceMethod>, 2> kReferenceMethodNames{
    {{ReferenceMethod::kMovingAverage, "moving_average"}, {ReferenceMethod::kTube, "tube"}}};

enum class LinkDirection { kUplink, kDownlink, kBoth };
inline constexpr std::array<Choice<LinkDirection>, 3> kLinkDirectionNames{
    {{LinkDirection::kUplink, "uplink"},
     {LinkDirection::kDownlink, "downlink"},
     {LinkDirection::kBoth, "both"}}};

}  // namespace teleopsim
