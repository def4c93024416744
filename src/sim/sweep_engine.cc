#include "src/sim/sweep_engine.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "common/errors.h"

extern char** environ;

namespace teleopsim::sim {
namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

constexpr const char* kExitStatusFile = "exit_status";

std::string ReadText(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string Trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r\n");
  return s.substr(a, b - a + 1);
}

std::string OneLine(const std::string& s) {
  std::string r = Trim(s);
  for (char& c : r)
    if (c == '\n' || c == '\r') c = ' ';
  return r;
}

// Records a failed run's exit code in TMP/exit_status (creating TMP if the run never did).
void RecordFailure(const fs::path& tmp, int code) {
  std::error_code ec;
  fs::create_directories(tmp, ec);
  std::ofstream(tmp / kExitStatusFile) << code << "\n";
}

int ExitCode(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status); }

// ---- local -------------------------------------------------------------------------------

pid_t Spawn(const SweepTask& t) {
  std::vector<char*> argv;
  for (const auto& a : t.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return -1;
  return pid;
}

class LocalEngine : public SweepEngine {
 public:
  explicit LocalEngine(int jobs) : jobs_(jobs) {}
  std::string Describe() const override { return std::to_string(jobs_) + " at a time"; }

  EngineOutcome Execute(const std::vector<SweepTask>& todo, SweepProgress& progress) override {
    EngineOutcome outcome;
    std::map<pid_t, std::size_t> running;
    std::size_t next = 0, done = 0;
    while (next < todo.size() || !running.empty()) {
      while (next < todo.size() && static_cast<int>(running.size()) < jobs_) {
        const pid_t pid = Spawn(todo[next]);
        if (pid < 0) throw std::runtime_error("cannot start " + todo[next].argv.at(0));
        running[pid] = next++;
      }
      int status = 0;
      const pid_t pid = waitpid(-1, &status, 0);
      if (pid < 0) break;
      auto it = running.find(pid);
      if (it == running.end()) continue;
      const SweepTask& t = todo[it->second];
      running.erase(it);
      ++done;
      const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
      if (ok) {
        fs::remove_all(t.dir);
        fs::rename(t.out_dir, t.dir);
      } else {
        ++outcome.failed;
        RecordFailure(t.out_dir, ExitCode(status));
      }
      progress.RunFinished(t.label, ok, ExitCode(status));
      if (WIFSIGNALED(status) && WTERMSIG(status) == SIGINT) break;
    }
    outcome.failed += static_cast<int>(todo.size() - done);
    return outcome;
  }

 private:
  int jobs_;
};

// ---- running a Slurm client command ------------------------------------------------------

struct Command {
  bool started = false;  // false: the program is not on PATH (or cannot be executed)
  int exit_code = -1;
  std::string out, err;
};

// Runs argv (looked up on PATH) to completion, capturing stdout and stderr.
Command RunCommand(const std::vector<std::string>& args) {
  Command c;
  int po[2], pe[2];
  if (pipe2(po, O_CLOEXEC) != 0) return c;
  if (pipe2(pe, O_CLOEXEC) != 0) {
    close(po[0]);
    close(po[1]);
    return c;
  }
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, po[1], 1);
  posix_spawn_file_actions_adddup2(&fa, pe[1], 2);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  close(po[1]);
  close(pe[1]);
  if (rc == 0) {
    c.started = true;
    pollfd fds[2] = {{po[0], POLLIN, 0}, {pe[0], POLLIN, 0}};
    std::string* sinks[2] = {&c.out, &c.err};
    int open_fds = 2;
    char buf[4096];
    while (open_fds > 0) {
      if (poll(fds, 2, -1) < 0) {
        if (errno == EINTR) continue;
        break;
      }
      for (int i = 0; i < 2; ++i) {
        if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
        const ssize_t n = read(fds[i].fd, buf, sizeof buf);
        if (n > 0) {
          sinks[i]->append(buf, static_cast<std::size_t>(n));
        } else {
          fds[i].fd = -1;
          --open_fds;
        }
      }
    }
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    c.exit_code = ExitCode(status);
  }
  close(po[0]);
  close(pe[0]);
  return c;
}

// ---- slurm -------------------------------------------------------------------------------

std::string ShellQuote(const std::string& s) {
  std::string r = "'";
  for (char c : s) {
    if (c == '\'')
      r += "'\\''";
    else
      r += c;
  }
  return r + "'";
}

// sbatch's #SBATCH lines take double-quoted values (for paths with spaces).
std::string SbatchQuote(const std::string& s, const char* what) {
  if (s.find_first_of("\"\n") != std::string::npos)
    throw InputError(s, what, "a path for Slurm must not contain '\"' or a newline");
  return "\"" + s + "\"";
}

bool IsFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

// 0: not finished, 1: done, 2: failed (exit status recorded).
int TaskState(const SweepTask& t) {
  if (IsFile(t.dir / "summary.json")) return 1;
  if (IsFile(t.out_dir / kExitStatusFile)) return 2;
  return 0;
}

int RecordedExit(const fs::path& tmp) {
  try {
    return std::stoi(Trim(ReadText(tmp / kExitStatusFile)));
  } catch (const std::exception&) {
    return -1;
  }
}

}  // namespace

std::string QueuedSlurmJob(const fs::path& out) {
  const fs::path file = out / "slurm" / "job_id";
  if (!IsFile(file)) return "";
  const std::string id = Trim(ReadText(file));
  if (id.empty()) return "";
  const Command q = RunCommand({"squeue", "-h", "-j", id, "-o", "%i"});
  return q.started && q.exit_code == 0 && !Trim(q.out).empty() ? id : "";
}

namespace {

const char* const kNoSlurm =
    "not found on PATH: --engine slurm needs Slurm's client tools (Debian: slurm-wlm; "
    "tools/slurm-local up starts a one-node cluster, docs/results.md)";

class SlurmEngine : public SweepEngine {
 public:
  // Refuses (before the sweep clears any .tmp directory) while an earlier submission into the
  // same OUT is still queued or running: it would run those tasks twice.
  explicit SlurmEngine(const SlurmOptions& o) : o_(o) {
    // sbatch retries a missing SLURM_CONF for 60 s before it gives up.
    const char* conf = std::getenv("SLURM_CONF");
    if (conf && *conf && !IsFile(conf))
      throw InputError(conf, "SLURM_CONF",
                       "no such file (tools/slurm-local status prints the one to export)");
    RefuseWhileStillQueued(fs::absolute(o_.out) / "slurm");
  }
  std::string Describe() const override {
    return "as one Slurm job array" +
           (o_.array_max > 0 ? " (at most " + std::to_string(o_.array_max) + " at a time)" : std::string());
  }

  EngineOutcome Execute(const std::vector<SweepTask>& todo_in, SweepProgress& progress) override {
    EngineOutcome outcome;
    outcome.waited = o_.wait;
    if (todo_in.empty()) return outcome;
    // Absolute run directories: collect maps them back to array tasks from any directory.
    std::vector<SweepTask> todo = todo_in;
    for (auto& t : todo) {
      t.out_dir = fs::absolute(t.out_dir).lexically_normal();
      t.dir = fs::absolute(t.dir).lexically_normal();
    }
    const fs::path dir = fs::absolute(o_.out) / "slurm";
    fs::remove_all(dir / "logs");
    fs::create_directories(dir / "logs");
    {
      std::ofstream tasks(dir / "tasks.txt");
      for (const auto& t : todo) tasks << SlurmTaskLine(t) << "\n";
    }
    SlurmOptions o = o_;
    o.out = fs::absolute(o_.out);
    std::ofstream(dir / "job.sh") << SlurmJobScript(o, todo.size());
    fs::permissions(dir / "job.sh", fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                    fs::perm_options::add);

    const Command sb = RunCommand({"sbatch", "--parsable", (dir / "job.sh").string()});
    if (!sb.started) throw InputError("", "--engine slurm", std::string("sbatch ") + kNoSlurm);
    if (sb.exit_code != 0)
      throw InputError(
          (dir / "job.sh").string(), "sbatch",
          "failed (exit " + std::to_string(sb.exit_code) + "): " + OneLine(sb.err + " " + sb.out));
    std::string id = Trim(sb.out);
    id = id.substr(0, id.find(';'));  // --parsable: "jobid[;cluster]"
    if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
      throw std::runtime_error("sbatch printed no job id: '" + OneLine(sb.out) + "'");
    std::ofstream(dir / "job_id") << id << "\n";
    outcome.job_id = id;
    const std::string collect = "teleopsim sweep collect " + o_.out.string();
    if (!o_.wait) {
      std::printf("Slurm job %s: %zu array tasks submitted, logs in %s/\nwhen it has finished: %s\n",
                  id.c_str(), todo.size(), (dir / "logs").string().c_str(), collect.c_str());
      std::fflush(stdout);
      return outcome;
    }
    if (!o_.quiet)
      std::fprintf(stderr,
                   "  Slurm job %s: %zu array tasks (interrupting here leaves it running; then: %s)\n",
                   id.c_str(), todo.size(), collect.c_str());
    Wait(todo, id, dir, progress);
    for (const auto& t : todo)
      if (TaskState(t) != 1) ++outcome.failed;
    return outcome;
  }

 private:
  void RefuseWhileStillQueued(const fs::path& dir) const {
    const std::string id = QueuedSlurmJob(dir.parent_path());
    if (!id.empty())
      throw InputError((dir / "job_id").string(), "",
                       "Slurm job " + id + " of an earlier submission is still queued or running; wait for " +
                           "it or scancel " + id + " before submitting this sweep again");
  }

  // Until every task has a result or a recorded failure, or the job has left the queue.
  void Wait(const std::vector<SweepTask>& todo, const std::string& id, const fs::path& dir,
            SweepProgress& progress) const {
    using Clock = std::chrono::steady_clock;
    std::vector<int> state(todo.size(), 0);
    std::size_t finished = 0;
    auto next_squeue = Clock::now() + std::chrono::duration<double>(o_.squeue_s);
    int squeue_errors = 0;
    bool gone = false;
    for (;;) {
      for (std::size_t i = 0; i < todo.size(); ++i) {
        if (state[i] != 0) continue;
        state[i] = TaskState(todo[i]);
        if (state[i] == 0) continue;
        ++finished;
        progress.RunFinished(todo[i].label, state[i] == 1, state[i] == 1 ? 0 : RecordedExit(todo[i].out_dir));
        if (state[i] == 2)
          std::fprintf(stderr, "    log: %s\n",
                       (dir / "logs" / ("task_" + std::to_string(i + 1) + ".err")).string().c_str());
      }
      if (finished == todo.size() || gone) break;
      if (Clock::now() >= next_squeue) {
        next_squeue = Clock::now() + std::chrono::duration<double>(o_.squeue_s);
        const Command q = RunCommand({"squeue", "-h", "-j", id, "-o", "%i"});
        if (q.started && q.exit_code == 0 && Trim(q.out).empty()) {
          gone = true;  // one more look at the directories after the sleep, then stop
        } else if (q.started && q.exit_code != 0 && q.err.find("Invalid job id") != std::string::npos) {
          gone = true;  // already purged from the controller's memory
        } else if (!q.started || q.exit_code != 0) {
          if (++squeue_errors >= 30)
            throw std::runtime_error("squeue failed 30 times in a row: " + OneLine(q.err));
        } else {
          squeue_errors = 0;
        }
      }
      std::this_thread::sleep_for(std::chrono::duration<double>(o_.poll_s));
    }
    if (finished < todo.size())
      std::fprintf(stderr, "  Slurm job %s has left the queue with %zu of %zu tasks unfinished\n", id.c_str(),
                   todo.size() - finished, todo.size());
  }

  SlurmOptions o_;
};

}  // namespace

std::unique_ptr<SweepEngine> MakeLocalEngine(int jobs) { return std::make_unique<LocalEngine>(jobs); }

std::unique_ptr<SweepEngine> MakeSlurmEngine(const SlurmOptions& options) {
  return std::make_unique<SlurmEngine>(options);
}

std::string SlurmTaskLine(const SweepTask& task) {
  std::vector<std::string> words = {task.dir.string(), task.out_dir.string()};
  words.insert(words.end(), task.argv.begin(), task.argv.end());
  std::string line;
  for (const auto& w : words) {
    if (w.find('\n') != std::string::npos)
      throw InputError(w, "", "an argument of a Slurm task must not contain a newline");
    if (!line.empty()) line += ' ';
    line += ShellQuote(w);
  }
  return line;
}

std::vector<std::string> ParseSlurmTaskLine(const std::string& line) {
  std::vector<std::string> words;
  std::string word;
  bool in_word = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == ' ') {
      if (in_word) words.push_back(word);
      word.clear();
      in_word = false;
    } else if (c == '\'') {
      const auto end = line.find('\'', i + 1);
      if (end == std::string::npos) throw std::runtime_error("unterminated quote in a task line");
      word += line.substr(i + 1, end - i - 1);
      in_word = true;
      i = end;
    } else if (c == '\\' && i + 1 < line.size()) {
      word += line[++i];
      in_word = true;
    } else {
      throw std::runtime_error("unexpected character in a task line");
    }
  }
  if (in_word) words.push_back(word);
  return words;
}

std::string SlurmJobScript(const SlurmOptions& o, std::size_t n_tasks) {
  const fs::path dir = o.out / "slurm";
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# Written by teleopsim sweep --engine slurm. Array task i runs line i of tasks.txt: a\n"
    << "# `teleopsim run` into its .tmp directory, renamed to the run directory on success; on\n"
    << "# failure the exit code is left in .tmp/exit_status (docs/results.md, \"Sweep engines\").\n"
    << "#SBATCH --job-name=teleopsim-sweep\n"
    << "#SBATCH --array=1-" << n_tasks;
  if (o.array_max > 0) s << "%" << o.array_max;
  s << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=1\n"
    << "#SBATCH --output=" << SbatchQuote((dir / "logs" / "task_%a.out").string(), "--out") << "\n"
    << "#SBATCH --error=" << SbatchQuote((dir / "logs" / "task_%a.err").string(), "--out") << "\n"
    << "#SBATCH --chdir=" << SbatchQuote(o.workdir.string(), "working directory") << "\n";
  if (!o.partition.empty()) s << "#SBATCH --partition=" << o.partition << "\n";
  if (!o.time.empty()) s << "#SBATCH --time=" << o.time << "\n";
  for (const auto& e : o.extra) s << "#SBATCH " << e << "\n";
  s << "set -u\n"
    << "line=$(sed -n \"${SLURM_ARRAY_TASK_ID}p\" " << ShellQuote((dir / "tasks.txt").string()) << ")\n"
    << "if [ -z \"$line\" ]; then echo \"job.sh: no line $SLURM_ARRAY_TASK_ID in tasks.txt\" >&2; exit 2; "
       "fi\n"
    << "eval \"set -- $line\"\n"
    << "final=$1 tmp=$2\n"
    << "shift 2\n"
    << "# SIGTERM (time limit, scancel) also reaches the run; record its exit status, then stop.\n"
    << "trap 'echo \"job.sh: SIGTERM\" >&2' TERM\n"
    << "rm -rf -- \"$tmp\"\n"
    << "mkdir -p -- \"$(dirname -- \"$tmp\")\"\n"
    << "\"$@\"\n"
    << "rc=$?\n"
    << "if [ \"$rc\" -eq 0 ]; then\n"
    << "  rm -rf -- \"$final\" && mv -- \"$tmp\" \"$final\" && exit 0\n"
    << "  rc=$?\n"
    << "fi\n"
    << "mkdir -p -- \"$tmp\" && echo \"$rc\" >\"$tmp/exit_status\"\n"
    << "exit \"$rc\"\n";
  return s.str();
}

void WriteSweepSpec(const SweepSpec& spec, const fs::path& out) {
  ordered_json j;
  j["scenario"] = spec.scenario;
  j["modes"] = spec.modes;
  j["seeds"] = spec.seeds;
  ordered_json vary = ordered_json::array();
  for (const auto& axis : spec.axes) vary.push_back({{"key", axis.key}, {"values", axis.values}});
  j["vary"] = vary;
  ordered_json sets = ordered_json::array();
  for (const auto& set : spec.sets) sets.push_back({{"key", set.key}, {"value", set.value}});
  j["set"] = sets;
  j["engine"] = spec.engine;
  fs::create_directories(out);
  std::ofstream(out / "sweep_spec.json") << j.dump(2) << "\n";
}

SweepSpec ReadSweepSpec(const fs::path& out) {
  const fs::path path = out / "sweep_spec.json";
  std::ifstream in(path);
  if (!in)
    throw InputError(path.string(), "",
                     "cannot open (not a sweep directory, or written before sweep_spec.json)");
  SweepSpec s;
  std::string field;
  try {
    const auto j = nlohmann::json::parse(in);
    field = "scenario";
    s.scenario = j.at("scenario").get<std::string>();
    field = "modes";
    s.modes = j.at("modes").get<std::string>();
    field = "seeds";
    s.seeds = j.at("seeds").get<std::vector<long long>>();
    field = "vary";
    for (const auto& axis : j.at("vary"))
      s.axes.push_back(
          {axis.at("key").get<std::string>(), axis.at("values").get<std::vector<std::string>>()});
    field = "set";
    for (const auto& set : j.at("set"))
      s.sets.push_back({set.at("key").get<std::string>(), set.at("value").get<std::string>()});
    field = "engine";
    s.engine = j.value("engine", std::string("local"));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path.string(), field, std::string("malformed: ") + e.what());
  }
  if (s.seeds.empty()) throw InputError(path.string(), "seeds", "no seeds");
  return s;
}

std::vector<RunStatus> SweepStatus(const SweepSpec& spec, const fs::path& out) {
  // The latest Slurm submission: run directory -> array task index.
  std::map<std::string, std::size_t> array_index;
  {
    std::ifstream tasks(out / "slurm" / "tasks.txt");
    std::string line;
    for (std::size_t i = 1; std::getline(tasks, line); ++i) {
      try {
        const auto words = ParseSlurmTaskLine(line);
        if (!words.empty()) array_index[fs::path(words[0]).lexically_normal().string()] = i;
      } catch (const std::runtime_error&) {
        // not a line this engine wrote: no log to point to
      }
    }
  }
  std::vector<RunStatus> status;
  for (const auto& point : MakeGrid(spec.axes)) {
    for (long long seed : spec.seeds) {
      RunStatus r;
      r.index = status.size() + 1;
      r.label = (point.label.empty() ? "" : point.label + " ") + "seed " + std::to_string(seed);
      r.dir = SweepRunDir(out, point.label, seed);
      const fs::path tmp = r.dir.string() + ".tmp";
      if (IsFile(r.dir / "summary.json")) {
        r.state = RunState::kDone;
      } else if (IsFile(tmp / kExitStatusFile)) {
        r.state = RunState::kFailed;
        r.exit_code = RecordedExit(tmp);
      } else {
        std::error_code ec;
        r.state = fs::is_directory(tmp, ec) ? RunState::kUnfinished : RunState::kMissing;
      }
      const auto it = array_index.find(fs::absolute(r.dir).lexically_normal().string());
      if (r.state != RunState::kDone && it != array_index.end()) {
        const fs::path log = out / "slurm" / "logs" / ("task_" + std::to_string(it->second) + ".err");
        if (IsFile(log)) r.log = log.string();
      }
      status.push_back(r);
    }
  }
  return status;
}

std::string StatusReport(const std::vector<RunStatus>& status) {
  std::ostringstream os;
  int failed = 0, unfinished = 0, missing = 0;
  for (const auto& r : status) {
    if (r.state == RunState::kDone) continue;
    os << "  run " << r.index << "/" << status.size() << " (" << r.label << "): ";
    switch (r.state) {
      case RunState::kFailed:
        ++failed;
        os << "failed, exit " << r.exit_code;
        break;
      case RunState::kUnfinished:
        ++unfinished;
        os << "unfinished (" << r.dir.filename().string()
           << ".tmp has no exit_status: still running, or killed)";
        break;
      default:
        ++missing;
        os << "missing (not started)";
        break;
    }
    if (!r.log.empty()) os << "; log " << r.log;
    os << "\n";
  }
  if (failed + unfinished + missing == 0) return "";
  os << "teleopsim sweep: " << status.size() - failed - unfinished - missing << "/" << status.size()
     << " runs done, " << failed << " failed, " << unfinished << " unfinished, " << missing << " missing\n";
  return os.str();
}

int CollectSweep(const SweepSpec& spec, const fs::path& out, bool quiet) {
  const std::vector<SweepPoint> grid = MakeGrid(spec.axes);
  const SweepAggregate agg = AggregateSweep(grid, spec.seeds, out);
  WriteSweepResults(agg, spec.scenario, out);
  if (!spec.axes.empty()) WriteGridResults(AggregateGrid(spec.axes, grid, spec.seeds, out), out);
  if (!quiet)
    std::cout << agg.markdown << "\nresults in " << out.string()
              << "/ (sweep.json, sweep.md, rms_by_section.png"
              << (spec.axes.empty() ? "" : ", grid.csv, map_*.png") << ")\n";
  std::cout.flush();
  const auto status = SweepStatus(spec, out);
  std::cerr << StatusReport(status);
  const std::string queued = QueuedSlurmJob(out);
  if (!queued.empty())
    std::cerr << "teleopsim sweep: Slurm job " << queued
              << " is still queued or running; collect again when it has finished\n";
  int missing = 0;
  for (const auto& r : status) missing += r.state == RunState::kDone ? 0 : 1;
  return missing;
}

}  // namespace teleopsim::sim
