#include "src/sim/sweep_progress.h"

#include <algorithm>
#include <cmath>

namespace teleopsim::sim {

std::string FormatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  char buf[32];
  if (s < 60)
    std::snprintf(buf, sizeof buf, "%lds", s);
  else if (s < 3600)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  return buf;
}

double EtaSeconds(int finished, int remaining, double elapsed_s) {
  if (finished <= 0) return std::nan("");
  return remaining * elapsed_s / finished;
}

std::string ProgressBar(int done, int total, double elapsed_s, double eta_s, int bar_width) {
  const int filled = total > 0 ? std::clamp(done * bar_width / total, 0, bar_width) : bar_width;
  std::string s(1, '[');
  s.append(static_cast<std::size_t>(filled), '#').append(static_cast<std::size_t>(bar_width - filled), '-');
  s += "] ";
  s += std::to_string(done) + "/" + std::to_string(total) + " runs  elapsed " + FormatDuration(elapsed_s) +
       "  ETA " + FormatDuration(eta_s);
  return s;
}

SweepProgress::SweepProgress(int total, int already_done, bool quiet, bool tty, std::FILE* out)
    : total_(total),
      done_(already_done),
      quiet_(quiet),
      tty_(tty),
      out_(out),
      start_(std::chrono::steady_clock::now()) {
  if (!quiet_ && tty_ && done_ < total_) Draw();
}

double SweepProgress::Elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void SweepProgress::Draw() {
  const double t = Elapsed();
  std::fprintf(out_, "\r\033[K%s",
               ProgressBar(done_, total_, t, EtaSeconds(finished_, total_ - done_, t)).c_str());
  std::fflush(out_);
}

void SweepProgress::RunFinished(const std::string& label, bool ok, int exit_code) {
  ++done_;
  ++finished_;
  const double t = Elapsed();
  if (!ok) {
    std::fprintf(out_, "%s  [%d/%d] %s FAILED (exit %d)\n", tty_ && !quiet_ ? "\r\033[K" : "", done_, total_,
                 label.c_str(), exit_code);
  } else if (!quiet_ && !tty_) {
    std::fprintf(out_, "  [%d/%d] %s done (elapsed %s, ETA %s)\n", done_, total_, label.c_str(),
                 FormatDuration(t).c_str(), FormatDuration(EtaSeconds(finished_, total_ - done_, t)).c_str());
  }
  if (!quiet_ && tty_) Draw();
}

void SweepProgress::End() {
  if (!quiet_ && tty_ && finished_ > 0) std::fprintf(out_, "\n");
  std::fflush(out_);
}

}  // namespace teleopsim::sim
