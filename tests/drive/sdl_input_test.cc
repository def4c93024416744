// SdlInput on SDL's virtual joystick and pushed events, headless (SDL_VIDEODRIVER=dummy; the
// joystick subsystem needs no display).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "common/errors.h"
#include "src/drive/input_device.h"
#include "src/drive/virtual_joystick.h"

namespace teleopsim::drive {
namespace {

namespace fs = std::filesystem;

// The script's values go through int16 axes: half a step of the full range (1 / 65535 of the
// pedals' span, 0.5 / 32767 of steer); the brief's bound 1 / 32767 holds with margin.
constexpr double kQuant = 1.0 / 32767;

class SdlTest : public ::testing::Test {
 protected:
  void SetUp() override { setenv("SDL_VIDEODRIVER", "dummy", 1); }
};

bool Contains(const std::vector<std::string>& v, const std::string& s) {
  return std::any_of(v.begin(), v.end(),
                     [&](const std::string& m) { return m.find(s) != std::string::npos; });
}

TEST_F(SdlTest, VirtualJoystickMovesTheSample) {
  ScriptedVirtualJoystick vj(
      {{0, 0, 0, 0, true}, {1, 0.25, 0.6, 0, true}, {2, -1, 0, 1, true}, {3, 1, 1, 0.333, true}});
  vj.Apply(0);
  const AxisMaps maps;
  SdlInput input(maps, "teleopsim virtual");
  EXPECT_EQ(input.DeviceName(), kVirtualJoystickName);
  EXPECT_EQ(input.Map(), &BuiltinVirtualJoystick());
  EXPECT_TRUE(Contains(input.TakeMessages(), "teleopsim virtual joystick connected"));
  const double times[] = {0.0, 0.5, 1.0, 1.7, 2.0, 3.0, 9.0};
  for (double t : times) {
    vj.Apply(t);
    input.Pump();
    const teleop::OperatorInput in = input.Sample(FromSeconds(t));
    const ScriptRow* row = nullptr;  // the row in force: the last with t_s <= t
    for (const auto& r : vj.rows()) {
      if (r.t_s <= t) row = &r;
    }
    ASSERT_NE(row, nullptr);
    EXPECT_TRUE(in.connected);
    EXPECT_FALSE(in.end);
    EXPECT_EQ(in.device, kVirtualJoystickName);
    ASSERT_EQ(in.raw_axes.size(), 3u);
    EXPECT_NEAR(in.steer, row->steer, kQuant) << "t=" << t;
    EXPECT_NEAR(in.throttle, row->throttle, kQuant) << "t=" << t;
    EXPECT_NEAR(in.brake, row->brake, kQuant) << "t=" << t;
  }
}

TEST_F(SdlTest, UnplugAndReplug) {
  ScriptedVirtualJoystick vj({{0, 0.5, 0.2, 0, true}, {1, 0, 0, 0, false}, {2, -0.5, 0.4, 0, true}});
  vj.Apply(0);
  const AxisMaps maps;
  SdlInput input(maps, "");
  input.Pump();
  EXPECT_TRUE(input.Sample(0).connected);
  input.TakeMessages();

  vj.Apply(1.0);
  EXPECT_FALSE(vj.Attached());
  input.Pump();
  const teleop::OperatorInput off = input.Sample(FromSeconds(1));
  EXPECT_FALSE(off.connected);
  EXPECT_FALSE(input.Connected());
  EXPECT_EQ(off.steer, 0.0);
  EXPECT_TRUE(off.raw_axes.empty());
  EXPECT_TRUE(Contains(input.TakeMessages(), "teleopsim virtual joystick unplugged"));

  vj.Apply(2.0);
  input.Pump();
  const teleop::OperatorInput on = input.Sample(FromSeconds(2));
  EXPECT_TRUE(on.connected);
  EXPECT_NEAR(on.steer, -0.5, kQuant);
  EXPECT_NEAR(on.throttle, 0.4, kQuant);
  EXPECT_TRUE(Contains(input.TakeMessages(), "teleopsim virtual joystick connected again"));
}

TEST_F(SdlTest, SigintEndsTheSessionAndTheHandlerIsRestored) {
  static volatile sig_atomic_t outer;
  outer = 0;
  struct sigaction mine {
  }, before{};
  mine.sa_handler = [](int) { outer = 1; };
  sigemptyset(&mine.sa_mask);
  sigaction(SIGINT, &mine, &before);
  {
    const AxisMaps maps;
    SdlInput input(maps, "keyboard");
    EXPECT_FALSE(input.Sample(0).end);
    std::raise(SIGINT);
    const teleop::OperatorInput in = input.Sample(1000);
    EXPECT_TRUE(in.end);
    EXPECT_EQ(in.end_reason, "interrupt (Ctrl-C)");
    EXPECT_EQ(outer, 0);  // SdlInput's handler took it, not the one before
  }
  std::raise(SIGINT);
  EXPECT_EQ(outer, 1);  // restored
  sigaction(SIGINT, &before, nullptr);
}

TEST_F(SdlTest, QuitAndWindowCloseEndTheSession) {
  const AxisMaps maps;
  {
    SdlInput input(maps, "keyboard");
    SDL_Event ev{};
    ev.type = SDL_QUIT;
    ASSERT_EQ(SDL_PushEvent(&ev), 1) << SDL_GetError();
    input.Pump();
    const teleop::OperatorInput in = input.Sample(0);
    EXPECT_TRUE(in.end);
    EXPECT_EQ(in.end_reason, "window closed");
  }
  {
    SdlInput input(maps, "keyboard");
    input.Pump();
    EXPECT_FALSE(input.Sample(0).end);
    SDL_Event ev{};
    ev.type = SDL_WINDOWEVENT;
    ev.window.event = SDL_WINDOWEVENT_CLOSE;
    ASSERT_EQ(SDL_PushEvent(&ev), 1) << SDL_GetError();
    input.Pump();
    EXPECT_EQ(input.Sample(1000).end_reason, "window closed");
  }
}

void PushKey(SDL_Keycode key, bool down) {
  SDL_Event ev{};
  ev.type = down ? SDL_KEYDOWN : SDL_KEYUP;
  ev.key.state = down ? SDL_PRESSED : SDL_RELEASED;
  ev.key.keysym.sym = key;
  ASSERT_EQ(SDL_PushEvent(&ev), 1) << SDL_GetError();
}

TEST_F(SdlTest, KeyboardRamps) {
  const AxisMaps maps;
  SdlInput input(maps, "keyboard");
  EXPECT_TRUE(input.UsingKeyboard());
  EXPECT_EQ(input.Sample(0).device, "keyboard");
  PushKey(SDLK_LEFT, true);
  PushKey(SDLK_w, true);
  input.Pump();
  // 0.2 s held since the sample at 0: steer 1.5 / s x 0.2 = 0.3, throttle 1 / s x 0.2 = 0.2
  // (exact arithmetic up to double rounding: 1e-12).
  teleop::OperatorInput in = input.Sample(FromSeconds(0.2));
  EXPECT_EQ(in.buttons, 1u | 4u);
  EXPECT_NEAR(in.steer, 0.3, 1e-12);
  EXPECT_NEAR(in.throttle, 0.2, 1e-12);
  EXPECT_EQ(in.brake, 0.0);
  in = input.Sample(FromSeconds(1.4));  // 1.2 s more: both saturate at 1
  EXPECT_NEAR(in.steer, 1.0, 1e-12);
  EXPECT_NEAR(in.throttle, 1.0, 1e-12);
  PushKey(SDLK_LEFT, false);
  PushKey(SDLK_w, false);
  PushKey(SDLK_DOWN, true);
  input.Pump();
  in = input.Sample(FromSeconds(1.6));  // released: steer back at 3 / s, throttle at 2 / s; brake 2 / s
  EXPECT_NEAR(in.steer, 1.0 - 0.6, 1e-12);
  EXPECT_NEAR(in.throttle, 1.0 - 0.4, 1e-12);
  EXPECT_NEAR(in.brake, 0.4, 1e-12);
  EXPECT_EQ(in.buttons, 8u);
  PushKey(SDLK_d, true);  // reversing: through centre at the return rate, then the hold rate
  input.Pump();
  in = input.Sample(FromSeconds(1.7));
  EXPECT_NEAR(in.steer, 0.4 - 0.3, 1e-12);
}

TEST_F(SdlTest, SelectorThatMatchesNothing) {
  const AxisMaps maps;
  try {
    SdlInput input(maps, "no such wheel");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("drive: --device: no joystick's name contains 'no such wheel'", 0),
              0u)
        << e.what();
  }
  // A failed construction leaves SIGINT alone and allows the next SdlInput.
  SdlInput ok(maps, "keyboard");
  EXPECT_TRUE(ok.Connected());
}

class ScriptFile : public SdlTest {
 protected:
  std::string Write(const std::string& text) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = (fs::temp_directory_path() /
             ("teleopsim_script_" + std::to_string(::getpid()) + "_" + info->name() + ".csv"))
                .string();
    std::ofstream(path_) << text;
    return path_;
  }
  void TearDown() override {
    if (!path_.empty()) fs::remove(path_);
  }
  void ExpectError(const std::string& text, const std::string& where, const std::string& why) {
    const std::string p = Write(text);
    try {
      LoadJoystickScript(p);
      ADD_FAILURE() << where;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
      EXPECT_EQ(what.rfind(p + ": " + where + ": ", 0), 0u) << what;
      EXPECT_NE(what.find(why), std::string::npos) << what;
    }
  }
  std::string path_;
};

TEST_F(ScriptFile, Loads) {
  const auto rows =
      LoadJoystickScript(Write("# a comment\nt_s,steer,throttle,brake,plugged\n0,0,0.3,0,1\n\n"
                               "2.5, -0.2 ,0.3,0,1\n4,0,0,1,0\n"));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1].t_s, 2.5);
  EXPECT_EQ(rows[1].steer, -0.2);
  EXPECT_FALSE(rows[2].plugged);
  EXPECT_EQ(rows[2].brake, 1.0);
}

TEST_F(ScriptFile, Errors) {
  ExpectError("t,steer,throttle,brake,plugged\n", "line 1",
              "the header must be t_s,steer,throttle,brake,plugged");
  ExpectError("t_s,steer,throttle,brake,plugged\n0,0,x,0,1\n", "line 2: throttle", "'x' is not a number");
  ExpectError("t_s,steer,throttle,brake,plugged\n0,1.5,0,0,1\n", "line 2: steer", "out of range [-1, 1]");
  ExpectError("t_s,steer,throttle,brake,plugged\n0,0,0,0,1\n0,0,0,0,1\n", "line 3: t_s",
              "strictly increasing");
  ExpectError("t_s,steer,throttle,brake,plugged\n0,0,0,0,2\n", "line 2: plugged", "must be 0 or 1");
  ExpectError("t_s,steer,throttle,brake,plugged\n0,0,0,0\n", "line 2", "expected 5 fields");
  ExpectError("t_s,steer,throttle,brake,plugged\n0,0,0,-0.1,1\n", "line 2: brake", "out of range [0, 1]");
}

}  // namespace
}  // namespace teleopsim::drive
