// LoadVehicleParams: the shipped file loads and equals the struct defaults (one parameter
// set, not two that drift apart), and every kind of bad file is rejected by a message that
// names the file and the field.
#include "vehicle/params.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "common/errors.h"
#include "vehicle/paper_table1.h"

namespace teleopsim::vehicle {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const std::string kShipped = DefaultParamsPath(TELEOPSIM_SOURCE_DIR);

std::string ReadShipped() {
  std::ifstream in(kShipped);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Writes text to a file in the build tree and returns its path.
std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = std::string(TELEOPSIM_BINARY_DIR) + "/params_test_" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

// The shipped file with the line of `key` replaced by `replacement` (or removed if empty).
std::string WithLine(const std::string& key, const std::string& replacement) {
  const std::regex line("(^|\n)" + key + ":[^\n]*");
  return std::regex_replace(ReadShipped(), line, replacement.empty() ? "$1" : "$1" + replacement);
}

TEST(VehicleParamsTest, ShippedFileLoadsAndEqualsDefaults) {
  const VehicleParams p = LoadVehicleParams(kShipped);
  const VehicleParams d;
  EXPECT_EQ(p.name, "small_fwd_car");
  // Exact equality: both are the same decimal literals parsed to double.
  EXPECT_EQ(p.mass_kg, 1180.0);
  EXPECT_EQ(p.yaw_inertia_kgm2, 2066.0);
  EXPECT_EQ(p.lf_m, 1.515);
  EXPECT_EQ(p.lr_m, 1.504);
  EXPECT_EQ(p.brake_bias_front, 0.6);
  EXPECT_EQ(p.cg_height_m, d.cg_height_m);
  EXPECT_EQ(p.spring_rate_front_n_per_m, d.spring_rate_front_n_per_m);
  EXPECT_EQ(p.arb_rear_nm_per_rad, d.arb_rear_nm_per_rad);
  EXPECT_EQ(p.tyre_cornering_stiffness_pky1, d.tyre_cornering_stiffness_pky1);
  EXPECT_EQ(p.tyre_relaxation_lateral_m, d.tyre_relaxation_lateral_m);
  EXPECT_EQ(p.side_force_table_deg, d.side_force_table_deg);
  EXPECT_EQ(p.side_force_table_coeff, d.side_force_table_coeff);
  EXPECT_EQ(p.cruise_kp_per_s, d.cruise_kp_per_s);
  EXPECT_EQ(p.steer_servo_gain_per_s, d.steer_servo_gain_per_s);
  EXPECT_NO_THROW(ValidateVehicleParams(d));
}

// The shipped file repeats the paper's Table I values (users edit that file); every line of
// it whose comment cites "Table I" must hold the number of vehicle/paper_table1.h, and every
// VehicleParams field that takes its default from Table I must be such a line. A new
// "Table I" claim without an entry below fails, as does a value that drifted.
TEST(VehicleParamsTest, TableILinesAgreeWithPaperTable1) {
  namespace t1 = paper_table1;
  const std::map<std::string, std::pair<double VehicleParams::*, double>> table1 = {
      {"mass_kg", {&VehicleParams::mass_kg, t1::kMassKg}},
      {"yaw_inertia_kgm2", {&VehicleParams::yaw_inertia_kgm2, t1::kYawInertiaKgm2}},
      {"lf_m", {&VehicleParams::lf_m, t1::kLfM}},
      {"lr_m", {&VehicleParams::lr_m, t1::kLrM}},
      {"aero_drag_n_per_mps2", {&VehicleParams::aero_drag_n_per_mps2, t1::kAeroDragNPerMps2}},
      {"rolling_resistance", {&VehicleParams::rolling_resistance, t1::kRollingResistance}},
      {"brake_bias_front", {&VehicleParams::brake_bias_front, t1::kBrakeBiasFront}},
      {"tyre_relaxation_lateral_m", {&VehicleParams::tyre_relaxation_lateral_m, t1::kRelaxationLengthM}},
  };
  const VehicleParams p = LoadVehicleParams(kShipped);
  const std::regex claim("^([a-z0-9_]+):[^#]*#.*Table I([^I]|$)");
  std::set<std::string> claimed;
  std::istringstream in(ReadShipped());
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (!std::regex_search(line, m, claim)) continue;
    const std::string key = m[1];
    claimed.insert(key);
    const auto it = table1.find(key);
    ASSERT_NE(it, table1.end()) << key << " cites Table I but is not in vehicle/paper_table1.h";
    EXPECT_EQ(p.*(it->second.first), it->second.second) << key;
  }
  for (const auto& [key, unused] : table1) EXPECT_TRUE(claimed.count(key)) << key << " does not cite Table I";
  EXPECT_EQ(claimed.size(), 8u);
}

TEST(VehicleParamsTest, MissingFieldNamed) {
  const std::string path = WriteTemp("missing", WithLine("mass_kg", ""));
  EXPECT_THAT([&] { LoadVehicleParams(path); },
              ThrowsMessage<InputError>(AllOf(HasSubstr(path), HasSubstr("mass_kg"), HasSubstr("missing"))));
}

TEST(VehicleParamsTest, WrongTypeNamed) {
  const std::string path = WriteTemp("type", WithLine("damper_rear_ns_per_m", "damper_rear_ns_per_m: soft"));
  EXPECT_THAT(
      [&] { LoadVehicleParams(path); },
      ThrowsMessage<InputError>(AllOf(HasSubstr("damper_rear_ns_per_m"), HasSubstr("must be a number"))));
}

TEST(VehicleParamsTest, NegativeMassRejected) {
  const std::string path = WriteTemp("negmass", WithLine("mass_kg", "mass_kg: -1180"));
  EXPECT_THAT([&] { LoadVehicleParams(path); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("mass_kg"), HasSubstr("> 0"))));
}

TEST(VehicleParamsTest, NonPositiveLfRejected) {
  const std::string path = WriteTemp("lf", WithLine("lf_m", "lf_m: 0.0"));
  EXPECT_THAT([&] { LoadVehicleParams(path); }, ThrowsMessage<InputError>(HasSubstr("lf_m")));
}

TEST(VehicleParamsTest, BrakeBiasAboveOneRejected) {
  const std::string path = WriteTemp("bias", WithLine("brake_bias_front", "brake_bias_front: 1.2"));
  EXPECT_THAT([&] { LoadVehicleParams(path); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("brake_bias_front"), HasSubstr("<= 1"))));
}

TEST(VehicleParamsTest, UnknownKeyRejected) {
  const std::string path = WriteTemp("unknown", ReadShipped() + "\nmas_kg: 3\n");
  EXPECT_THAT([&] { LoadVehicleParams(path); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("mas_kg"), HasSubstr("unknown"))));
}

TEST(VehicleParamsTest, TableLengthMismatchRejected) {
  const std::string path =
      WriteTemp("table", WithLine("side_force_table_coeff", "side_force_table_coeff: [0, 0.5, 0]"));
  EXPECT_THAT([&] { LoadVehicleParams(path); },
              ThrowsMessage<InputError>(HasSubstr("side_force_table_coeff")));
}

TEST(VehicleParamsTest, MissingFileRejected) {
  EXPECT_THAT([] { LoadVehicleParams("/nonexistent/car.yaml"); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("/nonexistent/car.yaml"), HasSubstr("cannot open"))));
}

TEST(VehicleParamsTest, SyntaxErrorGivesLine) {
  // Line 3 opens a flow sequence that never closes.
  const std::string path = WriteTemp("syntax", "name: x\nmass_kg: 1180\nlf_m: [1.5\n");
  EXPECT_THAT([&] { LoadVehicleParams(path); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("line "), HasSubstr("YAML syntax"))));
}

TEST(VehicleParamsTest, ValidateCatchesCodeBuiltParams) {
  VehicleParams p;
  p.unsprung_mass_front_kg = 400.0;  // 4 corners > half the car
  EXPECT_THAT([&] { ValidateVehicleParams(p, "code"); },
              ThrowsMessage<InputError>(HasSubstr("unsprung_mass_front_kg")));
}

}  // namespace
}  // namespace teleopsim::vehicle
