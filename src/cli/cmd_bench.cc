// `teleopsim bench`: JSON benchmarks. `bench nmpc --problems FILE` replays recorded NMPC
// problems (JSON lines written by SrptConfig::record_path, teleop/nmpc_io.h) in
// order through one warm-started Nmpc and prints the solve-time distribution, iterations and
// failures as JSON on stdout (docs/nmpc.md), over wall time and over thread CPU time (the
// latter is what an idle core would take: robust to other load). Thin: the solver lives in
// teleop/nmpc.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/errors.h"
#include "src/cli/commands.h"
#include "teleop/nmpc.h"
#include "teleop/nmpc_io.h"
#include "teleop/srpt_controller.h"

namespace teleopsim::cli {
namespace {

constexpr const char* kCmdLine = "command line";

struct BenchNmpcOptions {
  std::string problems;
  std::string hessian = "euler-exact";
  std::string kkt = "riccati";
  std::string solver = "ipopt";  // comma-separated list: each replays every problem
  double deadline_ms = 0.0;      // 0: measure the natural solve time
  int repeat = 1;
  std::vector<std::string> ipopt_options;  // "name value", applied after the NMPC's own
  std::string per_solve;                   // JSON lines, one per solve ("" = none)
};

teleop::NmpcHessian ParseHessian(const std::string& s) {
  static const std::map<std::string, teleop::NmpcHessian> kModes = {
      {"gauss-newton", teleop::NmpcHessian::kGaussNewton},
      {"gn-kinematic", teleop::NmpcHessian::kGaussNewtonKinematic},
      {"euler-exact", teleop::NmpcHessian::kEulerExact},
      {"limited-memory", teleop::NmpcHessian::kLimitedMemory}};
  const auto it = kModes.find(s);
  if (it == kModes.end())
    throw InputError(kCmdLine, "--hessian",
                     "'" + s + "' is not one of gauss-newton, gn-kinematic, euler-exact, limited-memory");
  return it->second;
}

teleop::NmpcKkt ParseKkt(const std::string& s) {
  if (const auto k = ParseChoice(kKktSolverNames, s)) return *k;
  throw InputError(kCmdLine, "--kkt", "'" + s + "' is not one of " + ChoiceList(kKktSolverNames));
}

// A solver as replayed: the NMPC solvers, and the bench-only variant rti-ipm (the RTI with
// every QP solved by the interior point, no predicted active set) for side-by-side figures.
struct SolverVariant {
  std::string name;
  teleop::NmpcSolver solver = teleop::NmpcSolver::kIpopt;
  bool rti_active_set = true;
};

std::vector<SolverVariant> ParseSolvers(const std::string& list) {
  std::vector<SolverVariant> out;
  std::size_t pos = 0;
  while (pos <= list.size()) {
    const std::size_t comma = std::min(list.find(',', pos), list.size());
    const std::string name = list.substr(pos, comma - pos);
    SolverVariant v{name};
    if (name == "rti-ipm") {
      v.solver = teleop::NmpcSolver::kRti;
      v.rti_active_set = false;
    } else if (const auto k = ParseChoice(kNmpcSolverNames, name)) {
      v.solver = *k;
    } else {
      throw InputError(kCmdLine, "--solver",
                       "'" + name + "' is not one of " + ChoiceList(kNmpcSolverNames) + ", rti-ipm");
    }
    for (const SolverVariant& o : out)
      if (o.name == name) throw InputError(kCmdLine, "--solver", "'" + name + "' given twice");
    out.push_back(v);
    pos = comma + 1;
  }
  return out;
}

// One solver's replay of every problem (repeat times, cold at each repeat's start).
struct Replay {
  nlohmann::json json;
  std::vector<std::array<double, 2>> u0;  // first repeat's (steer rate, accel) per problem
};

Replay ReplayProblems(const BenchNmpcOptions& o, teleop::NmpcConfig cfg, const SolverVariant& variant,
                      const std::vector<teleop::NmpcRecord>& problems, std::ofstream* per_solve) {
  cfg.solver = variant.solver;
  cfg.rti_active_set = variant.rti_active_set;
  const teleop::NmpcSolver solver = variant.solver;
  const std::string& solver_name = variant.name;
  teleop::NmpcStats st, cpu;  // cpu: the same statistics over thread CPU time
  int max_it = 0;
  long qp_iterations = 0, qp_active_set = 0, cold_failures = 0;
  double eval_ms = 0, kkt_ms = 0;
  teleop::KktSolverStats kkt;
  bool riccati = false;
  Replay out;
  // The first solve of each repeat starts cold (initialisation; exempt from the deadline), and
  // so does every one after a recorded reset (a restart from standstill).
  const auto is_cold = [&](std::size_t i) {  // i: index over all repeats
    const std::size_t p = i % problems.size();
    return p == 0 || problems[p].reset_before;
  };
  for (int rep = 0; rep < o.repeat; ++rep) {
    teleop::Nmpc nmpc(vehicle::SingleTrackParams::Paper(), cfg);  // cold start per repeat
    riccati = nmpc.uses_riccati_kkt();
    for (std::size_t i = 0; i < problems.size(); ++i) {
      const teleop::NmpcProblem& p = problems[i].problem;
      const bool cold = is_cold(i);
      if (problems[i].reset_before) nmpc.ResetWarmStart();  // as the run did (a stop)
      const teleop::NmpcResult r = nmpc.Solve(p);
      if (per_solve->is_open())
        *per_solve << nlohmann::json{{"solver", solver_name},
                                     {"repeat", rep},
                                     {"problem", i},
                                     {"status", teleop::ToString(r.status)},
                                     {"iterations", r.iterations},
                                     {"qp_iterations", r.qp_iterations},
                                     {"qp_active_set", r.qp_active_set},
                                     {"cpu_ms", r.cpu_ms},
                                     {"cold", cold},
                                     {"speed_mps", p.x0[vehicle::kSpeed]}}
                          .dump()
                   << '\n';
      if (rep == 0) out.u0.push_back({r.steer_rate_radps, r.accel_mps2});
      ++st.solves;
      st.total_iterations += r.iterations;
      qp_iterations += r.qp_iterations;
      qp_active_set += r.qp_active_set;
      ++st.status_counts[static_cast<int>(r.status)];
      st.solve_ms.push_back(r.wall_ms);
      cpu.solve_ms.push_back(r.cpu_ms);
      if (!teleop::IsUsable(r.status)) {
        ++st.failures;
        if (cold) ++cold_failures;
      }
      max_it = std::max(max_it, r.iterations);
      eval_ms += r.eval_ms;
      kkt_ms += r.linear_solver_ms;
    }
    const teleop::KktSolverStats& k = nmpc.kkt_stats();
    kkt.riccati_factorizations += k.riccati_factorizations;
    kkt.riccati_not_positive_definite += k.riccati_not_positive_definite;
    kkt.general_factorizations += k.general_factorizations;
    kkt.solves += k.solves;
  }
  const auto max_of = [&](const std::vector<double>& v, bool cold) {
    double m = 0;
    for (std::size_t i = 0; i < v.size(); ++i)
      if (is_cold(i) == cold) m = std::max(m, v[i]);
    return m;
  };
  const auto max_warm = [&](const std::vector<double>& v) { return max_of(v, false); };
  long cold_solves = 0;
  for (std::size_t i = 0; i < problems.size(); ++i) cold_solves += is_cold(i);
  nlohmann::json status;
  for (int s = 0; s < static_cast<int>(st.status_counts.size()); ++s)
    status[teleop::ToString(static_cast<teleop::SolveStatus>(s))] = st.status_counts[s];
  out.json = {{"solver", solver_name},
              {"hessian", solver == teleop::NmpcSolver::kRti ? "gauss-newton + ellipse GGN" : o.hessian},
              {"kkt", riccati ? "riccati" : "mumps"},
              {"kkt_riccati_factorizations", kkt.riccati_factorizations},
              {"kkt_riccati_not_positive_definite", kkt.riccati_not_positive_definite},
              {"kkt_general_factorizations", kkt.general_factorizations},
              {"solves", st.solves},
              {"mean_ms", st.MeanMs()},
              {"p50_ms", st.PercentileMs(50)},
              {"p99_ms", st.PercentileMs(99)},
              {"max_ms", st.MaxMs()},
              {"cpu_mean_ms", cpu.MeanMs()},
              {"cpu_p50_ms", cpu.PercentileMs(50)},
              {"cpu_p99_ms", cpu.PercentileMs(99)},
              {"cpu_max_ms", cpu.MaxMs()},
              {"max_warm_ms", max_warm(st.solve_ms)},
              {"cpu_max_warm_ms", max_warm(cpu.solve_ms)},
              {"first_ms", st.solve_ms.front()},
              {"cpu_first_ms", cpu.solve_ms.front()},
              {"cold_solves", cold_solves},
              {"cpu_max_cold_ms", max_of(cpu.solve_ms, true)},
              {"cold_failures", cold_failures},
              {"mean_iterations", st.MeanIterations()},
              {"max_iterations", max_it},
              {"mean_qp_iterations", static_cast<double>(qp_iterations) / st.solves},
              {"qp_active_set_solves", qp_active_set},
              {"failures", st.failures},
              {"status", status},
              {"mean_eval_ms", eval_ms / st.solves},
              {"mean_kkt_cpu_ms", kkt_ms / st.solves}};
  return out;
}

void RunBenchNmpc(const BenchNmpcOptions& o) {
  if (o.repeat < 1) throw InputError(kCmdLine, "--repeat", "must be >= 1");
  if (o.deadline_ms < 0) throw InputError(kCmdLine, "--deadline-ms", "must be >= 0");
  const std::vector<SolverVariant> solvers = ParseSolvers(o.solver);
  const std::vector<teleop::NmpcRecord> problems = teleop::ReadNmpcRecords(o.problems);
  if (problems.empty()) throw InputError(o.problems, "", "no problems in file");
  teleop::NmpcConfig cfg;
  cfg.hessian = ParseHessian(o.hessian);
  cfg.kkt = ParseKkt(o.kkt);
  cfg.deadline_ms = o.deadline_ms;
  for (const std::string& line : o.ipopt_options) cfg.ipopt_extra_options += line + "\n";
  std::ofstream per_solve;
  if (!o.per_solve.empty()) {
    per_solve.open(o.per_solve);
    if (!per_solve) throw InputError(o.per_solve, "", "cannot write --per-solve file");
  }
  std::vector<Replay> replays;
  for (const SolverVariant& s : solvers) replays.push_back(ReplayProblems(o, cfg, s, problems, &per_solve));
  nlohmann::json out;
  if (replays.size() == 1) {
    out = replays[0].json;  // one solver: its figures at the top level, as before --solver
  } else {
    for (const Replay& r : replays) out["solvers"][r.json["solver"].get<std::string>()] = r.json;
    // Ratios first solver / each other one, and how far apart their applied inputs u_0 are
    // on the same problems (each replay warm-starts from its own previous solutions).
    const Replay& a = replays[0];
    for (std::size_t i = 1; i < replays.size(); ++i) {
      const Replay& b = replays[i];
      nlohmann::json ratio;
      for (const char* key : {"mean_ms", "p50_ms", "p99_ms", "max_warm_ms", "first_ms", "cpu_mean_ms",
                              "cpu_p50_ms", "cpu_p99_ms", "cpu_max_warm_ms", "cpu_first_ms"}) {
        const double den = b.json[key].get<double>();
        ratio[key] = den > 0 ? a.json[key].get<double>() / den : 0.0;
      }
      double max_dd = 0, max_a = 0, sum_dd = 0;
      for (std::size_t p = 0; p < a.u0.size(); ++p) {
        const double dd = std::abs(a.u0[p][0] - b.u0[p][0]);
        max_dd = std::max(max_dd, dd);
        sum_dd += dd;
        max_a = std::max(max_a, std::abs(a.u0[p][1] - b.u0[p][1]));
      }
      const std::string name =
          a.json["solver"].get<std::string>() + "_over_" + b.json["solver"].get<std::string>();
      out["ratio_" + name] = ratio;
      out["u0_difference_" + name] = {{"steer_rate_max_radps", max_dd},
                                      {"steer_rate_mean_radps", sum_dd / static_cast<double>(a.u0.size())},
                                      {"accel_max_mps2", max_a}};
    }
  }
  out["problems"] = o.problems;
  out["ipopt_options"] = o.ipopt_options;
  out["deadline_ms"] = o.deadline_ms;
  std::printf("%s\n", out.dump(2).c_str());
}

}  // namespace

void AddBenchCommand(CLI::App& app) {
  CLI::App* bench = app.add_subcommand(
      "bench", "JSON benchmarks: whole closed-loop runs per mode (run) and replayed NMPC solves (nmpc)");
  bench->require_subcommand(1);
  AddBenchRunSubcommand(bench);  // cmd_bench_run.cc: `bench run`

  auto o = std::make_shared<BenchNmpcOptions>();
  CLI::App* nmpc = bench->add_subcommand(
      "nmpc",
      "Replay recorded NMPC problems (JSON lines from a srpt run) through one warm-started\n"
      "NMPC and print solve time mean/p50/p99/max [ms], iterations and failures as JSON.\n"
      "Run on one idle core for meaningful times: taskset -c 1 teleopsim bench nmpc ...");
  nmpc->add_option("--problems", o->problems,
                   "JSON-lines file of NmpcProblem records (run --record-nmpc); a record marked \"reset\" is "
                   "solved cold, as in the run")
      ->required();
  nmpc->add_option("--hessian", o->hessian,
                   "Hessian: gauss-newton, gn-kinematic, euler-exact (default), limited-memory");
  nmpc->add_option("--per-solve", o->per_solve,
                   "also write one JSON line per solve (problem index, status, iterations, CPU ms, "
                   "initial speed) to this file");
  nmpc->add_option("--kkt", o->kkt,
                   "KKT solver inside Ipopt: riccati (default; stage-wise, needs Ipopt 3.11.9) "
                   "or mumps (Ipopt's own sparse path)");
  nmpc->add_option("--solver", o->solver,
                   "NMPC solver(s), comma-separated: ipopt (default), rti, rti-ipm (rti with every QP by "
                   "its interior point, no predicted active set); several, e.g. ipopt,rti,rti-ipm, replay "
                   "the same problems through each and print every distribution and the first's ratio to "
                   "each other");
  nmpc->add_option("--deadline-ms", o->deadline_ms, "wall-clock stop per solve [ms], 0 = none (default)");
  nmpc->add_option("--repeat", o->repeat, "replay the whole file this many times (default 1)");
  nmpc->add_option("--ipopt-option", o->ipopt_options,
                   "extra Ipopt option as \"name value\" (repeatable), applied after the NMPC's own; "
                   "an option Ipopt rejects is an error");
  nmpc->callback([o] { RunBenchNmpc(*o); });
}

}  // namespace teleopsim::cli
