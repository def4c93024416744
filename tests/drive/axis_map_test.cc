#include "src/drive/axis_map.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "common/errors.h"
#include "src/drive/virtual_joystick.h"

namespace teleopsim::drive {
namespace {

namespace fs = std::filesystem;

// The mappings are exact rational maps of integers; 1e-12 is double rounding only.
constexpr double kExact = 1e-12;

TEST(AxisMap, SteerEndsAndCentre) {
  const SteerAxis a{0, false};
  EXPECT_NEAR(MapSteer(a, 32767), 1.0, kExact);
  EXPECT_NEAR(MapSteer(a, -32768), -1.0, kExact);
  EXPECT_NEAR(MapSteer(a, 0), 0.0, kExact);
  EXPECT_NEAR(MapSteer(a, 16384), 16384.0 / 32767, kExact);
  EXPECT_NEAR(MapSteer(a, -16384), -0.5, kExact);
}

TEST(AxisMap, SteerInvert) {
  const SteerAxis a{0, true};
  EXPECT_NEAR(MapSteer(a, 32767), -1.0, kExact);  // SDL: + right -> teleop: - (right)
  EXPECT_NEAR(MapSteer(a, -32768), 1.0, kExact);
  EXPECT_NEAR(MapSteer(a, 0), 0.0, kExact);
}

TEST(AxisMap, PedalRanges) {
  // G29-like pedal: 32767 at rest, -32768 fully pressed.
  const PedalAxis wheel{2, 32767, -32768};
  EXPECT_NEAR(MapPedal(wheel, 32767), 0.0, kExact);
  EXPECT_NEAR(MapPedal(wheel, -32768), 1.0, kExact);
  EXPECT_NEAR(MapPedal(wheel, 0), 32767.0 / 65535, kExact);
  // Trigger: 0 at rest .. 32767; below rest clamps to 0.
  const PedalAxis trigger{5, 0, 32767};
  EXPECT_NEAR(MapPedal(trigger, 32767), 1.0, kExact);
  EXPECT_NEAR(MapPedal(trigger, 0), 0.0, kExact);
  EXPECT_NEAR(MapPedal(trigger, -1000), 0.0, kExact);
  // Stick half (the built-in joystick's throttle: up is negative).
  const PedalAxis up = BuiltinJoystick().throttle, down = BuiltinJoystick().brake;
  EXPECT_NEAR(MapPedal(up, -32768), 1.0, kExact);
  EXPECT_NEAR(MapPedal(up, 32767), 0.0, kExact);
  EXPECT_NEAR(MapPedal(down, 32767), 1.0, kExact);
  EXPECT_NEAR(MapPedal(down, -16384), 0.0, kExact);
  EXPECT_NEAR(MapPedal(up, 0), 0.0, kExact);
  EXPECT_NEAR(MapPedal(down, 0), 0.0, kExact);
}

TEST(AxisMap, InversesQuantiseWithinHalfAStep) {
  // The virtual joystick writes SteerToRaw / PedalToRaw; reading back must give the value
  // within half an int16 step of the map (0.5 / 32767 steer, 0.5 / 65535 full-range pedal).
  const AxisMapEntry& v = BuiltinVirtualJoystick();
  for (double u = -1; u <= 1.0 + 1e-9; u += 0.001) {
    EXPECT_NEAR(MapSteer(v.steer, SteerToRaw(v.steer, u)), u, 0.5 / 32767 + kExact) << u;
    EXPECT_NEAR(MapSteer({0, true}, SteerToRaw({0, true}, u)), u, 0.5 / 32767 + kExact) << u;
  }
  for (double p = 0; p <= 1.0 + 1e-9; p += 0.001) {
    EXPECT_NEAR(MapPedal(v.throttle, PedalToRaw(v.throttle, p)), std::min(p, 1.0), 0.5 / 65535 + kExact) << p;
  }
}

TEST(AxisMap, ApplyAndMissingAxes) {
  teleop::OperatorInput in;
  ApplyAxisMap(BuiltinGameController(), {-32768, 0, 0, 0, 32767, 16384}, &in);
  EXPECT_NEAR(in.steer, 1.0, kExact);  // stick full left
  EXPECT_NEAR(in.throttle, 16384.0 / 32767, kExact);
  EXPECT_NEAR(in.brake, 1.0, kExact);
  ApplyAxisMap(BuiltinGameController(), {-32768}, &in);  // no trigger axes: released
  EXPECT_EQ(in.throttle, 0.0);
  EXPECT_EQ(in.brake, 0.0);
}

class AxisMapFile : public ::testing::Test {
 protected:
  std::string Write(const std::string& text) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = (fs::temp_directory_path() /
             ("teleopsim_devices_" + std::to_string(::getpid()) + "_" + info->name() + ".yaml"))
                .string();
    std::ofstream(path_) << text;
    return path_;
  }
  void TearDown() override {
    if (!path_.empty()) fs::remove(path_);
  }
  // The error of loading `text`: one line naming the file and `field`.
  void ExpectError(const std::string& text, const std::string& field, const std::string& why) {
    const std::string p = Write(text);
    try {
      LoadAxisMaps(p);
      ADD_FAILURE() << "no error for " << field;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
      EXPECT_EQ(what.rfind(p + ": " + field + ": ", 0), 0u) << what;
      EXPECT_NE(what.find(why), std::string::npos) << what;
    }
  }
  std::string path_;
};

constexpr const char* kGood = R"(devices:
  - match: "G29"
    steer: {axis: 0, invert: true}
    throttle: {axis: 2, released: 32767, pressed: -32768}
    brake: {axis: 3, released: 32767, pressed: -32768}
  - match: "030000005e0400008e02000014010000"
    axes: controller
    steer: {axis: 0}
    throttle: {axis: 5, released: 0, pressed: 32767}
    brake: {axis: 4, released: 0, pressed: 32767}
  - match: "logitech"
    steer: {axis: 1}
    throttle: {axis: 0, released: 0, pressed: 1}
    brake: {axis: 0, released: 0, pressed: -1}
)";

TEST_F(AxisMapFile, LoadsAndMatchesFirst) {
  const AxisMaps m = LoadAxisMaps(Write(kGood));
  ASSERT_EQ(m.devices.size(), 3u);
  const AxisMapEntry* g = m.Match("Logitech G29 Driving Force Racing Wheel", "");
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g, &m.devices[0]);  // "logitech" (entry 2) matches too: the first wins
  EXPECT_TRUE(g->steer.invert);
  EXPECT_EQ(g->throttle.axis, 2);
  EXPECT_EQ(g->brake.released, 32767);
  EXPECT_EQ(g->brake.pressed, -32768);
  EXPECT_EQ(m.Match("logitech g29", ""), &m.devices[0]);  // case-insensitive
  const AxisMapEntry* x = m.Match("Some Pad", "030000005E0400008E02000014010000");
  ASSERT_NE(x, nullptr);
  EXPECT_EQ(x, &m.devices[1]);
  EXPECT_TRUE(x->controller);
  EXPECT_FALSE(x->steer.invert);
  EXPECT_EQ(m.Match("Other Pad", "0300"), nullptr);  // a GUID must be equal, not a prefix
  EXPECT_EQ(m.Match(kVirtualJoystickName, ""), &BuiltinVirtualJoystick());
  EXPECT_EQ(&m.Resolve("Other Pad", "", true), &BuiltinGameController());
  EXPECT_EQ(&m.Resolve("Other Stick", "", false), &BuiltinJoystick());
}

TEST_F(AxisMapFile, ShippedExampleLoads) {
  const AxisMaps m = LoadAxisMaps(std::string(TELEOPSIM_SOURCE_DIR) + "/scenarios/devices.yaml");
  ASSERT_GE(m.devices.size(), 2u);
  const AxisMapEntry* g = m.Match("Logitech G29 Driving Force Racing Wheel", "");
  ASSERT_NE(g, nullptr);
  // Wheel turned fully left (SDL: -32768) is +1; throttle pedal fully down is 1.
  teleop::OperatorInput in;
  ApplyAxisMap(*g, {-32768, 32767, -32768, 32767}, &in);
  EXPECT_NEAR(in.steer, 1.0, kExact);
  EXPECT_NEAR(in.throttle, 1.0, kExact);
  EXPECT_NEAR(in.brake, 0.0, kExact);
  EXPECT_NE(m.Match("Xbox Series X Controller", ""), nullptr);
}

TEST_F(AxisMapFile, NoFileIsBuiltinsOnly) {
  const AxisMaps m = LoadAxisMaps("");
  EXPECT_TRUE(m.devices.empty());
  EXPECT_EQ(&m.Resolve("Any", "", false), &BuiltinJoystick());
}

TEST_F(AxisMapFile, Errors) {
  ExpectError(
      "devices:\n  - match: G29\n    steer: {axis: 0}\n    throttle: {axis: 2, released: 0}\n"
      "    brake: {axis: 3, released: 0, pressed: 1}\n",
      "devices[0].throttle.pressed", "missing");
  ExpectError("devices:\n  - match: G29\n    steer: {axis: 0, inverted: true}\n", "devices[0].steer.inverted",
              "unknown field");
  ExpectError(
      "devices:\n  - match: G29\n    steer: {axis: 0}\n    throttle: {axis: 2, released: 0, pressed: "
      "40000}\n",
      "devices[0].throttle.pressed", "out of range");
  ExpectError("devices:\n  - match: G29\n    steer: {axis: x}\n", "devices[0].steer.axis",
              "expected an integer");
  ExpectError(
      "devices:\n  - match: G29\n    steer: {axis: 0}\n    throttle: {axis: 2, released: 5, pressed: 5}\n",
      "devices[0].throttle.pressed", "must differ");
  ExpectError("devices:\n  - match: \"\"\n", "devices[0].match", "must not be empty");
  ExpectError("devices:\n  - match: a\n    axes: gamepad\n", "devices[0].axes",
              "neither joystick nor controller");
  ExpectError(
      "devices:\n  - match: a\n    axes: controller\n    steer: {axis: 7}\n"
      "    throttle: {axis: 5, released: 0, pressed: 1}\n    brake: {axis: 4, released: 0, pressed: 1}\n",
      "devices[0].axes", "controller axes are 0..5");
  ExpectError("devices: {match: a}\n", "devices", "expected a list");
  ExpectError("device:\n  - match: a\n", "device", "unknown field");
  ExpectError("devices:\n  - match: [a\n", "line 3, column 1", "");  // YAML syntax: where it ended
}

TEST_F(AxisMapFile, MissingFile) {
  try {
    LoadAxisMaps("/nonexistent/devices.yaml");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/devices.yaml: cannot open the device axis map file");
  }
}

}  // namespace
}  // namespace teleopsim::drive
