// Sweep engines (src/sim/sweep_engine.h) without Slurm: the task-file line and its inverse,
// the job script's text, the job script itself run by bash as one array task would be (a task
// is a /bin/sh command standing in for `teleopsim run`), the local engine on the same kind of
// tasks, the sweep spec, and collect's report on a synthetic sweep directory.
#include "src/sim/sweep_engine.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/errors.h"

namespace teleopsim::sim {
namespace {

namespace fs = std::filesystem;

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class SweepEngineTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("teleopsim_sweep_engine_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A task whose command is `sh -c SCRIPT TMP` (the script sees the tmp dir as $0).
  SweepTask ShellTask(const std::string& name, const std::string& script) const {
    SweepTask t;
    t.dir = dir_ / name;
    t.out_dir = dir_ / (name + ".tmp");
    t.argv = {"/bin/sh", "-c", script, t.out_dir.string()};
    t.label = name;
    return t;
  }

  fs::path dir_;
};

const char* const kWritesSummary = "mkdir -p \"$0\" && echo '{}' >\"$0/summary.json\"";

TEST_F(SweepEngineTest, TaskLineQuotesEveryWordAndParsesBack) {
  SweepTask t;
  t.dir = "out/seed_1";
  t.out_dir = "out/seed_1.tmp";
  t.argv = {"/bin/teleopsim", "run", "--scenario", "my dir/it's.yaml"};
  const std::string line = SlurmTaskLine(t);
  EXPECT_EQ(line,
            R"('out/seed_1' 'out/seed_1.tmp' '/bin/teleopsim' 'run' '--scenario' 'my dir/it'\''s.yaml')");
  const std::vector<std::string> words = {"out/seed_1", "out/seed_1.tmp", "/bin/teleopsim",
                                          "run",        "--scenario",     "my dir/it's.yaml"};
  EXPECT_EQ(ParseSlurmTaskLine(line), words);
  t.argv.push_back("two\nlines");
  EXPECT_THROW(SlurmTaskLine(t), InputError);
  EXPECT_THROW(ParseSlurmTaskLine("'unterminated"), std::runtime_error);
  EXPECT_THROW(ParseSlurmTaskLine("bare"), std::runtime_error);
}

TEST_F(SweepEngineTest, JobScriptCarriesTheArrayAndTheOptions) {
  SlurmOptions o;
  o.out = "/data/sweep";
  o.workdir = "/home/me/teleopsim";
  std::string s = SlurmJobScript(o, 40);
  EXPECT_NE(s.find("#SBATCH --array=1-40\n"), std::string::npos) << s;
  EXPECT_NE(s.find("#SBATCH --output=\"/data/sweep/slurm/logs/task_%a.out\"\n"), std::string::npos) << s;
  EXPECT_NE(s.find("#SBATCH --error=\"/data/sweep/slurm/logs/task_%a.err\"\n"), std::string::npos) << s;
  EXPECT_NE(s.find("#SBATCH --chdir=\"/home/me/teleopsim\"\n"), std::string::npos) << s;
  EXPECT_NE(s.find("sed -n \"${SLURM_ARRAY_TASK_ID}p\" '/data/sweep/slurm/tasks.txt'"), std::string::npos)
      << s;
  EXPECT_EQ(s.find("--partition"), std::string::npos) << s;
  EXPECT_EQ(s.find("--time"), std::string::npos) << s;
  o.partition = "short";
  o.time = "0:20:00";
  o.array_max = 8;
  o.extra = {"--mem=2G", "--qos=low"};
  s = SlurmJobScript(o, 40);
  EXPECT_NE(s.find("#SBATCH --array=1-40%8\n"), std::string::npos) << s;
  EXPECT_NE(
      s.find("#SBATCH --partition=short\n#SBATCH --time=0:20:00\n#SBATCH --mem=2G\n#SBATCH --qos=low\n"),
      std::string::npos)
      << s;
  o.workdir = "/has\"quote";
  EXPECT_THROW(SlurmJobScript(o, 1), InputError);
}

// job.sh run by bash with SLURM_ARRAY_TASK_ID set, as Slurm would: task 1 succeeds (tmp is
// renamed), task 2 exits 3 (tmp keeps exit_status 3), task 3 has no line.
TEST_F(SweepEngineTest, JobScriptRenamesOnSuccessAndRecordsTheExitStatus) {
  const std::vector<SweepTask> tasks = {ShellTask("ok", kWritesSummary),
                                        ShellTask("bad", "mkdir -p \"$0\"; exit 3")};
  fs::create_directories(dir_ / "slurm");
  {
    std::ofstream f(dir_ / "slurm" / "tasks.txt");
    for (const auto& t : tasks) f << SlurmTaskLine(t) << "\n";
  }
  SlurmOptions o;
  o.out = dir_;
  o.workdir = dir_;
  std::ofstream(dir_ / "slurm" / "job.sh") << SlurmJobScript(o, tasks.size());
  auto run = [&](int index) {
    const std::string cmd = "cd " + dir_.string() + " && SLURM_ARRAY_TASK_ID=" + std::to_string(index) +
                            " bash " + (dir_ / "slurm" / "job.sh").string() + " 2>/dev/null";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  fs::create_directories(dir_ / "ok.tmp" / "stale");  // from an earlier, interrupted try
  EXPECT_EQ(run(1), 0);
  EXPECT_TRUE(fs::exists(dir_ / "ok" / "summary.json"));
  EXPECT_FALSE(fs::exists(dir_ / "ok" / "stale"));
  EXPECT_FALSE(fs::exists(dir_ / "ok.tmp"));
  EXPECT_EQ(run(2), 3);
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
  EXPECT_EQ(ReadFile(dir_ / "bad.tmp" / "exit_status"), "3\n");
  EXPECT_EQ(run(3), 2);
}

TEST_F(SweepEngineTest, LocalEngineRenamesOnSuccessAndRecordsTheExitStatus) {
  const std::vector<SweepTask> tasks = {ShellTask("a", kWritesSummary), ShellTask("b", "exit 4"),
                                        ShellTask("c", kWritesSummary)};
  std::FILE* log = std::tmpfile();
  ASSERT_NE(log, nullptr);
  SweepProgress progress(3, 0, /*quiet=*/true, /*tty=*/false, log);
  const EngineOutcome outcome = MakeLocalEngine(2)->Execute(tasks, progress);
  std::rewind(log);
  std::string err;
  for (int c; (c = std::fgetc(log)) != EOF;) err += static_cast<char>(c);
  std::fclose(log);
  EXPECT_EQ(outcome.failed, 1);
  EXPECT_TRUE(outcome.waited);
  EXPECT_TRUE(fs::exists(dir_ / "a" / "summary.json"));
  EXPECT_TRUE(fs::exists(dir_ / "c" / "summary.json"));
  EXPECT_EQ(ReadFile(dir_ / "b.tmp" / "exit_status"), "4\n");
  EXPECT_NE(err.find("] b FAILED (exit 4)\n"), std::string::npos)
      << err;  // the progress reports it, quiet or not
}

TEST_F(SweepEngineTest, SpecRoundTripsAndABadOneNamesTheFile) {
  const SweepSpec spec{"scenarios/paper_track.yaml",
                       "smith,srpt",
                       {1, 2, 5},
                       {{"speed_kmh", {"12", "20.0"}}, {"network.downlink.mu_ms", {"150"}}},
                       {{"ego.end_m", "150"}},
                       "slurm"};
  WriteSweepSpec(spec, dir_);
  const SweepSpec back = ReadSweepSpec(dir_);
  EXPECT_EQ(back.scenario, spec.scenario);
  EXPECT_EQ(back.modes, spec.modes);
  EXPECT_EQ(back.seeds, spec.seeds);
  ASSERT_EQ(back.axes.size(), 2u);
  EXPECT_EQ(back.axes[0].key, "speed_kmh");
  EXPECT_EQ(back.axes[0].values, (std::vector<std::string>{"12", "20.0"}));  // as typed
  EXPECT_EQ(back.axes[1].key, "network.downlink.mu_ms");
  ASSERT_EQ(back.sets.size(), 1u);
  EXPECT_EQ(back.sets[0].key, "ego.end_m");
  EXPECT_EQ(back.sets[0].value, "150");
  EXPECT_EQ(back.engine, "slurm");
  std::ofstream(dir_ / "sweep_spec.json")
      << R"({"scenario": "x", "modes": "all", "seeds": "1-3", "vary": [], "set": []})";
  try {
    ReadSweepSpec(dir_);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (dir_ / "sweep_spec.json").string());
    EXPECT_EQ(e.field(), "seeds");
  }
  EXPECT_THROW(ReadSweepSpec(dir_ / "nonexistent"), InputError);
}

// Two grid points x two seeds, one run in each state; run 3 was array task 2 of the latest
// submission and has its log.
TEST_F(SweepEngineTest, StatusReportsEveryRunWithoutAResultByIndex) {
  const SweepSpec spec{"s.yaml", "all", {1, 2}, {{"speed_kmh", {"12", "20"}}}, {}, "slurm"};
  auto touch = [](const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
  };
  touch(dir_ / "speed_kmh=12" / "seed_1" / "summary.json", "{}");        // 1: done
  fs::create_directories(dir_ / "speed_kmh=12" / "seed_2.tmp");          // 2: unfinished
  touch(dir_ / "speed_kmh=20" / "seed_1.tmp" / "exit_status", "139\n");  // 3: failed
  // 4 (speed_kmh=20 seed 2): missing
  SweepTask t3;
  t3.dir = fs::absolute(dir_ / "speed_kmh=20" / "seed_1");
  t3.out_dir = t3.dir.string() + ".tmp";
  t3.argv = {"teleopsim", "run"};
  SweepTask t4 = t3;
  t4.dir = fs::absolute(dir_ / "speed_kmh=20" / "seed_2");
  touch(dir_ / "slurm" / "tasks.txt", SlurmTaskLine(t4) + "\n" + SlurmTaskLine(t3) + "\n");
  touch(dir_ / "slurm" / "logs" / "task_2.err", "Segmentation fault\n");

  const auto status = SweepStatus(spec, dir_);
  ASSERT_EQ(status.size(), 4u);
  EXPECT_EQ(status[0].state, RunState::kDone);
  EXPECT_EQ(status[1].state, RunState::kUnfinished);
  EXPECT_EQ(status[2].state, RunState::kFailed);
  EXPECT_EQ(status[2].exit_code, 139);
  EXPECT_EQ(status[3].state, RunState::kMissing);
  EXPECT_EQ(status[3].log, "");  // array task 1 has no log file
  const std::string log = (dir_ / "slurm" / "logs" / "task_2.err").string();
  EXPECT_EQ(StatusReport(status),
            "  run 2/4 (speed_kmh=12 seed 2): unfinished (seed_2.tmp has no exit_status: still running, or "
            "killed)\n"
            "  run 3/4 (speed_kmh=20 seed 1): failed, exit 139; log " +
                log +
                "\n"
                "  run 4/4 (speed_kmh=20 seed 2): missing (not started)\n"
                "teleopsim sweep: 1/4 runs done, 1 failed, 1 unfinished, 1 missing\n");
}

TEST_F(SweepEngineTest, StatusReportIsEmptyWhenEveryRunIsDone) {
  const SweepSpec spec{"s.yaml", "all", {3}, {}, {}, "local"};
  fs::create_directories(dir_ / "seed_3");
  std::ofstream(dir_ / "seed_3" / "summary.json") << "{}";
  EXPECT_EQ(StatusReport(SweepStatus(spec, dir_)), "");
}

}  // namespace
}  // namespace teleopsim::sim
