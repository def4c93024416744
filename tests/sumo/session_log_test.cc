// SUMO's messages (src/sumo/session.h): a session prints nothing on the terminal, appends
// SUMO's messages to the SUMO log under a header naming its purpose, and counts the warnings.
// On SUMO's shipped DRT network (Berlin-Adlershof OSM import). The expected warning counts are
// what the `sumo` binary prints on the terminal for the same net and options (measured:
// `sumo -n DRT/osm.net.xml --end 1 | grep -c ^Warning` = 1, an actuated signal without
// detectors; with --tls.all-off true 74: also 73 "Invalid 'off'-state" links); exact, since
// both are the same SUMO 1.15 loading the same file.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>

#include "common/errors.h"
#include "src/sumo/session.h"

namespace teleopsim::sumo {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kDrtNet = std::string(TELEOPSIM_SUMO_HOME) + "/tools/game/DRT/osm.net.xml";

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// What `f` writes on file descriptors 1 and 2 (the terminal, in a run).
std::string Terminal(const std::function<void()>& f) {
  const std::string path =
      (fs::temp_directory_path() / ("teleopsim_terminal_" + std::to_string(::getpid()))).string();
  std::cout.flush();
  std::fflush(stdout);
  std::fflush(stderr);
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  const int out = ::dup(1), err = ::dup(2);
  ::dup2(fd, 1);
  ::dup2(fd, 2);
  ::close(fd);
  try {
    f();
  } catch (...) {
    std::fflush(stdout);
    ::dup2(out, 1);
    ::dup2(err, 2);
    ::close(out);
    ::close(err);
    throw;
  }
  std::cout.flush();
  std::fflush(stdout);
  std::fflush(stderr);
  ::dup2(out, 1);
  ::dup2(err, 2);
  ::close(out);
  ::close(err);
  const std::string text = Read(path);
  fs::remove(path);
  return text;
}

class SessionLog : public ::testing::Test {
 protected:
  void SetUp() override {
    log_ =
        (fs::temp_directory_path() / ("teleopsim_sumo_log_" + std::to_string(::getpid()) + ".log")).string();
    fs::remove(log_);
    SetSumoLogFile(log_);
  }
  void TearDown() override {
    SetSumoLogFile("");
    fs::remove(log_);
  }
  std::string log_;
};

TEST_F(SessionLog, MessagesGoToTheLogWithAHeaderAndNothingToTheTerminal) {
  int warnings = -1;
  const std::string terminal = Terminal([&] {
    const SumoLogPurpose purpose("test: DRT geometry");
    SumoSession session(kDrtNet, {}, {});
    warnings = session.Close();
  });
  EXPECT_EQ(terminal, "");
  EXPECT_EQ(warnings, 1);
  const std::string log = Read(log_);
  EXPECT_EQ(log.rfind("== teleopsim: test: DRT geometry: SUMO on " + kDrtNet + ", 1 warning ==\n", 0), 0u)
      << log;
  EXPECT_THAT(
      log, HasSubstr("Warning: At actuated tlLogic 'joinedS_2', linkIndex 1 has no controlling detector."));
  EXPECT_THAT(log, HasSubstr("Loading net-file from '" + kDrtNet + "'"));
}

TEST_F(SessionLog, SessionsAppendAndPurposesNest) {
  const std::string terminal = Terminal([&] {
    const SumoLogPurpose outer("outer");
    {
      const SumoLogPurpose inner("inner");
      // A user's own --no-warnings must not clash with the session's.
      SumoSession session(kDrtNet, {}, {"--no-warnings", "true", "--tls.all-off", "true"});
      EXPECT_EQ(session.Close(), 74);
      EXPECT_EQ(session.Close(), 74);  // once closed, the same count
    }
    SumoSession again(kDrtNet, {}, {});  // the destructor closes and logs
  });
  EXPECT_EQ(terminal, "");
  const std::string log = Read(log_);
  const auto inner = log.find("== teleopsim: inner: SUMO on " + kDrtNet + ", 74 warnings ==");
  const auto outer = log.find("== teleopsim: outer: SUMO on " + kDrtNet + ", 1 warning ==");
  ASSERT_NE(inner, std::string::npos) << log;
  ASSERT_NE(outer, std::string::npos) << log;
  EXPECT_LT(inner, outer);
}

TEST_F(SessionLog, LoadFailureIsOneLineAndLogged) {
  std::string what;
  const std::string terminal = Terminal([&] {
    try {
      SumoSession session(kDrtNet, {}, {"--no-such-option", "1"});
    } catch (const InputError& e) {
      what = e.what();
    }
  });
  EXPECT_EQ(terminal, "");  // SUMO printed its option error before opening its logs: captured
  EXPECT_THAT(what, HasSubstr("SUMO could not load the simulation"));
  EXPECT_THAT(what, HasSubstr("no-such-option"));
  EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  EXPECT_THAT(Read(log_), HasSubstr("SUMO on " + kDrtNet + " did not load =="));
  EXPECT_FALSE(SumoSession::Active());
}

TEST_F(SessionLog, WithoutALogFileMessagesAreDropped) {
  SetSumoLogFile("");
  int warnings = -1;
  const std::string terminal = Terminal([&] {
    SumoSession session(kDrtNet, {}, {});
    warnings = session.Close();
  });
  EXPECT_EQ(terminal, "");
  EXPECT_EQ(warnings, 1);  // still counted
  EXPECT_FALSE(fs::exists(log_));
}

}  // namespace
}  // namespace teleopsim::sumo
