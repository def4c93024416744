#pragma once
// Sweep engines: how the runs of a `teleopsim sweep` are executed (docs/results.md, "Sweep
// engines"). The sweep command builds the list of tasks (src/cli/cmd_sweep.cc); an engine
// takes that list and runs it, and the aggregation (sim/sweep.h) reads what the runs wrote.
//
// Contract for every engine: a task's argv writes its results into task.tmp; when the
// command exits 0, tmp is renamed to task.final_dir (a directory with a summary.json is a
// finished run); when it fails, tmp stays and gets a file `exit_status` holding the exit
// code (128 + signal), so `sweep collect` can tell failed runs from runs never started.
//   local: at most `jobs` child processes at a time on this machine.
//   slurm: one job array through sbatch: OUT/slurm/tasks.txt (line i = array task i: the
//          final dir, the tmp dir and the argv, each shell-quoted), OUT/slurm/job.sh (reads
//          its line, runs, renames or records the exit status), logs in
//          OUT/slurm/logs/task_<i>.{out,err}, the job id in OUT/slurm/job_id. Then it waits
//          (polling the run directories and squeue) unless told not to.
//
// OUT/sweep_spec.json records the sweep (scenario, modes, seeds, grid) so that
// `teleopsim sweep collect OUT` can aggregate and report on OUT without the options.
#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "src/sim/sweep.h"

namespace teleopsim::sim {

// One run of a sweep.
struct SweepTask {
  std::vector<std::string> argv;    // the command, argv[0] the binary; writes into tmp
  std::filesystem::path tmp;        // where the command writes
  std::filesystem::path final_dir;  // renamed from tmp on success
  std::string label;                // for messages: "speed_kmh=20 seed 4"
};

struct EngineOutcome {
  int failed = 0;      // tasks without a result when the engine returned (waited only)
  bool waited = true;  // false: submitted and returned (slurm --no-wait)
  std::string job_id;  // slurm: the array job's id
};

class SweepEngine {
 public:
  virtual ~SweepEngine() = default;
  // For the start line: "2 at a time", "as Slurm job array".
  virtual std::string Describe() const = 0;
  virtual EngineOutcome Execute(const std::vector<SweepTask>& tasks) = 0;
};

// Child processes on this machine, `jobs` at a time. Progress lines on stderr unless quiet;
// failures are always reported. Stops starting runs when one was killed by SIGINT.
std::unique_ptr<SweepEngine> MakeLocalEngine(int jobs, bool quiet);

struct SlurmOptions {
  std::filesystem::path out;       // the sweep's OUT (files go into OUT/slurm/)
  std::filesystem::path workdir;   // the job's working directory (relative paths in argv)
  std::string partition;           // --partition, empty: the cluster's default
  std::string time;                // --time per array task, empty: the partition's default
  int array_max = 0;               // > 0: at most this many array tasks at once (%N)
  std::vector<std::string> extra;  // further sbatch options, one #SBATCH line each
  bool wait = true;                // false: submit and return
  bool quiet = false;
  double poll_s = 2.0;     // how often the run directories are checked while waiting
  double squeue_s = 10.0;  // how often squeue is asked whether the job is still there
};

std::unique_ptr<SweepEngine> MakeSlurmEngine(const SlurmOptions& options);

// The files the slurm engine writes, exposed for tests.
// One line of tasks.txt: final_dir, tmp, argv..., each single-quoted for the shell. Throws
// InputError for an argument with a newline (it could not be one line).
std::string SlurmTaskLine(const SweepTask& task);
// The words of a SlurmTaskLine, unquoted (the inverse; throws std::runtime_error on a line
// it did not write).
std::vector<std::string> ParseSlurmTaskLine(const std::string& line);
// OUT/slurm/job.sh for n_tasks array tasks.
std::string SlurmJobScript(const SlurmOptions& options, std::size_t n_tasks);

// What a sweep is: enough to aggregate OUT again without the command line.
struct SweepSpec {
  std::string scenario;  // as given (it is written into sweep.json)
  std::string modes;
  std::vector<long long> seeds;
  std::vector<SweepPoint> grid;
  std::string engine;
};
void WriteSweepSpec(const SweepSpec& spec, const std::filesystem::path& out);  // OUT/sweep_spec.json
// Throws InputError naming OUT/sweep_spec.json when it is missing or malformed.
SweepSpec ReadSweepSpec(const std::filesystem::path& out);

// The state of one run of a sweep directory, read from the file system.
enum class RunState { kDone, kFailed, kUnfinished, kMissing };
struct RunStatus {
  std::size_t index = 0;  // 1-based over the grid: point-major, then seed, as the tasks are built
  std::string label;      // "speed_kmh=20 seed 4"
  std::filesystem::path dir;
  RunState state = RunState::kMissing;
  int exit_code = 0;  // kFailed: the recorded exit status
  std::string log;    // slurm: the array task's stderr log of the latest submission, if any
};
// done: dir/summary.json; failed: dir.tmp/exit_status (a Slurm time limit or scancel: 143);
// unfinished: dir.tmp without it (still running, or gone before it could record one: node
// failure, SIGKILL, an interrupted local sweep); missing: neither.
std::vector<RunStatus> SweepStatus(const SweepSpec& spec, const std::filesystem::path& out);
// One line per run that is not done, then a count line; empty when all are done.
std::string StatusReport(const std::vector<RunStatus>& status);

// The id in OUT/slurm/job_id when squeue still lists that job; "" otherwise (none, finished,
// or no squeue on PATH).
std::string QueuedSlurmJob(const std::filesystem::path& out);

// Aggregates OUT (AggregateSweep + WriteSweepResults) as `sweep` does after its runs; the
// Markdown summary on stdout unless quiet, the report of runs without a result on stderr.
// Returns the number of runs without a result.
int CollectSweep(const SweepSpec& spec, const std::filesystem::path& out, bool quiet);

}  // namespace teleopsim::sim
