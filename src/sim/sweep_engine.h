#pragma once
// Sweep engines: how the runs of a `teleopsim sweep` are executed (docs/results.md, "Sweep
// engines"). The list of tasks is built by sim/sweep_grid.h (MakeSweepTasks); an engine
// takes the ones still to do and runs them, and the aggregation (sim/sweep.h,
// sim/sweep_grid.h) reads what the runs wrote.
//
// Contract for every engine: a task's argv writes its results into task.out_dir (DIR.tmp);
// when the command exits 0, out_dir is renamed to task.dir (a directory with a summary.json
// is a finished run); when it fails, out_dir stays and gets a file `exit_status` holding the
// exit code (128 + signal), so `sweep collect` can tell failed runs from runs never started.
// Every finished task is reported to the sweep's SweepProgress.
//   local: at most `jobs` child processes at a time on this machine.
//   slurm: one job array through sbatch: OUT/slurm/tasks.txt (line i = array task i: the
//          run dir, the tmp dir and the argv, each shell-quoted), OUT/slurm/job.sh (reads
//          its line, runs, renames or records the exit status), logs in
//          OUT/slurm/logs/task_<i>.{out,err}, the job id in OUT/slurm/job_id. Then it waits
//          (polling the run directories and squeue) unless told not to.
//
// OUT/sweep_spec.json records the sweep (scenario, modes, seeds, --vary axes, --set) so that
// `teleopsim sweep collect OUT` can aggregate and report on OUT without the options.
#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "src/sim/scenario.h"
#include "src/sim/sweep.h"
#include "src/sim/sweep_grid.h"
#include "src/sim/sweep_progress.h"

namespace teleopsim::sim {

struct EngineOutcome {
  int failed = 0;      // tasks without a result when the engine returned (waited only)
  bool waited = true;  // false: submitted and returned (slurm --no-wait)
  std::string job_id;  // slurm: the array job's id
};

class SweepEngine {
 public:
  virtual ~SweepEngine() = default;
  // For the start line: "2 at a time", "as one Slurm job array".
  virtual std::string Describe() const = 0;
  virtual EngineOutcome Execute(const std::vector<SweepTask>& tasks, SweepProgress& progress) = 0;
};

// Child processes on this machine, `jobs` at a time. Stops starting runs when one was killed
// by SIGINT.
std::unique_ptr<SweepEngine> MakeLocalEngine(int jobs);

struct SlurmOptions {
  std::filesystem::path out;       // the sweep's OUT (files go into OUT/slurm/)
  std::filesystem::path workdir;   // the job's working directory (relative paths in argv)
  std::string partition;           // --partition, empty: the cluster's default
  std::string time;                // --time per array task, empty: the partition's default
  int array_max = 0;               // > 0: at most this many array tasks at once (%N)
  std::vector<std::string> extra;  // further sbatch options, one #SBATCH line each
  bool wait = true;                // false: submit and return
  bool quiet = false;              // no job line while waiting (--no-wait prints it anyway)
  double poll_s = 2.0;             // how often the run directories are checked while waiting
  double squeue_s = 10.0;          // how often squeue is asked whether the job is still there
};

// Throws InputError when SLURM_CONF names no file, or when the job of an earlier submission
// into the same OUT is still queued or running (it would run those tasks twice).
std::unique_ptr<SweepEngine> MakeSlurmEngine(const SlurmOptions& options);

// The files the slurm engine writes, exposed for tests.
// One line of tasks.txt: dir, out_dir, argv..., each single-quoted for the shell. Throws
// InputError for an argument with a newline (it could not be one line).
std::string SlurmTaskLine(const SweepTask& task);
// The words of a SlurmTaskLine, unquoted (the inverse; throws std::runtime_error on a line
// it did not write).
std::vector<std::string> ParseSlurmTaskLine(const std::string& line);
// OUT/slurm/job.sh for n_tasks array tasks.
std::string SlurmJobScript(const SlurmOptions& options, std::size_t n_tasks);

// What a sweep is: enough to aggregate OUT again without the command line. Its grid is
// MakeGrid(axes), as the sweep made it.
struct SweepSpec {
  std::string scenario;  // as given (it is written into sweep.json)
  std::string modes;
  std::vector<long long> seeds;
  std::vector<VaryAxis> axes;          // --vary, in order
  std::vector<ScenarioOverride> sets;  // --set (recorded; each run's summary.json has them too)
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

// Aggregates OUT as `sweep` does after its runs: sweep.json, sweep.md, rms_by_section.png and,
// with --vary axes, grid.csv, grid_paired.csv and the maps. The Markdown summary on stdout
// unless quiet, the report of runs without a result on stderr. Returns the number of runs
// without a result.
int CollectSweep(const SweepSpec& spec, const std::filesystem::path& out, bool quiet);

}  // namespace teleopsim::sim
