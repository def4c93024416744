// `teleopsim --version` names the build and the NMPC's KKT path, and that path is the one
// the configure-time Ipopt ABI probe (cmake/IpoptAbiProbe.cmake) decided. The expectation is
// read from the build's CMakeCache.txt (TELEOPSIM_IPOPT_ABI, TELEOPSIM_IPOPT_ABI_SUMMARY,
// CMAKE_PROJECT_VERSION), not from the generated header the binary was compiled with, so a
// stale or mis-generated header fails here.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/cli/cli_support.h"

namespace {

const std::string kBinaryDir = TELEOPSIM_BINARY_DIR;

struct Output {
  int exit_code = -1;
  std::string out;  // stdout
};

Output RunTeleopsim(const std::string& args) {
  const teleopsim::cli_test::CliRun r = teleopsim::cli_test::RunTeleopsim(args, "2>/dev/null");
  return Output{r.exit_code, r.text};
}

// The value of `name` in CMakeCache.txt ("NAME:TYPE=value"); fails the test if absent.
std::string CacheValue(const std::string& name) {
  std::ifstream in(kBinaryDir + "/CMakeCache.txt");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(name + ":", 0) == 0) return line.substr(line.find('=') + 1);
  ADD_FAILURE() << name << " not in " << kBinaryDir << "/CMakeCache.txt";
  return "";
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream is(text);
  for (std::string l; std::getline(is, l);) lines.push_back(l);
  return lines;
}

TEST(CliVersion, NamesVersionBuildAndTheProbedKktPath) {
  const Output r = RunTeleopsim("--version");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const std::vector<std::string> lines = Lines(r.out);
  ASSERT_EQ(lines.size(), 4u) << r.out;
  EXPECT_EQ(lines[0], "teleopsim " + CacheValue("CMAKE_PROJECT_VERSION"));
  EXPECT_EQ(lines[1].rfind("build: " + CacheValue("CMAKE_BUILD_TYPE") + ", ", 0), 0u) << lines[1];
  EXPECT_NE(lines[1].find("Ipopt " + CacheValue("IPOPT_VERSION")), std::string::npos) << lines[1];

  const std::string summary = CacheValue("TELEOPSIM_IPOPT_ABI_SUMMARY");
  if (CacheValue("TELEOPSIM_IPOPT_ABI") == "1") {
    ASSERT_EQ(summary.rfind("passed: ", 0), 0u) << summary;
    EXPECT_EQ(lines[2], "kkt: riccati (Ipopt ABI probe passed at configure time)");
  } else {
    ASSERT_EQ(summary.rfind("failed: ", 0), 0u) << summary;
    EXPECT_EQ(lines[2], "kkt: mumps only (probe failed: " + summary.substr(8) + ")");
  }
  EXPECT_EQ(lines[3], "ipopt abi probe: " + summary);
}

}  // namespace
