#pragma once
// The progress of `teleopsim sweep` on stderr (docs/results.md "Sweeps"): on a terminal one
// bar redrawn in place, "[######------] 12/40 runs  elapsed 1m02s  ETA 2m25s"; elsewhere (a
// log file, a pipe) one plain line per finished run. Runs already done when the sweep
// started count as done; the ETA is the remaining runs times the mean wall time per run
// finished so far in this sweep (which includes the parallelism of --jobs). A failed run is
// reported on a line of its own even under --quiet.
#include <chrono>
#include <cstdio>
#include <string>

namespace teleopsim::sim {

// "12s", "1m02s", "2h05m".
std::string FormatDuration(double seconds);
// Seconds left: remaining x elapsed / finished; NaN before the first run finishes.
double EtaSeconds(int finished, int remaining, double elapsed_s);
// "[######------] 12/40 runs  elapsed 1m02s  ETA 2m25s" (ETA "?" while unknown), bar_width
// characters between the brackets.
std::string ProgressBar(int done, int total, double elapsed_s, double eta_s, int bar_width = 30);

class SweepProgress {
 public:
  // total: every run of the sweep; already_done: those skipped because they were done.
  SweepProgress(int total, int already_done, bool quiet, bool tty, std::FILE* out = stderr);
  void RunFinished(const std::string& label, bool ok, int exit_code);
  void End();  // ends the bar's line

 private:
  void Draw();
  double Elapsed() const;
  int total_, done_, finished_ = 0;
  bool quiet_, tty_;
  std::FILE* out_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace teleopsim::sim
