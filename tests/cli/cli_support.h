#pragma once
// Runs the built `teleopsim` binary for the CLI tests: one place for the popen loop, the
// 60 s guard and the exit-code decoding they all need.
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace teleopsim::cli_test {

inline const std::string kTeleopsim = std::string(TELEOPSIM_BINARY_DIR) + "/teleopsim";

struct CliRun {
  int exit_code = -1;  // 128 + signal if it was killed (124: the 60 s timeout)
  std::string text;    // what `redirect` sent into the pipe
};

// `teleopsim ARGS REDIRECT` under `timeout TIMEOUT_S` (60 s by default); REDIRECT picks the
// captured stream, e.g. "2>/dev/null" (stdout) or "2>&1 >/dev/null" (stderr).
inline CliRun RunTeleopsim(const std::string& args, const std::string& redirect, int timeout_s = 60) {
  const std::string cmd =
      "timeout " + std::to_string(timeout_s) + " " + kTeleopsim + " " + args + " " + redirect;
  CliRun r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.text.append(buf, n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

}  // namespace teleopsim::cli_test
