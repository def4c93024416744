// `run --set KEY=VALUE` (src/sim/scenario_override.h): the path into the YAML tree, and
// LoadScenario with overrides on the shipped paper track.
#include "src/sim/scenario_override.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/errors.h"

namespace teleopsim::sim {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const std::string kPaperTrack = std::string(TELEOPSIM_SOURCE_DIR) + "/scenarios/paper_track.yaml";

YAML::Node Tree() {
  return YAML::Load(
      "speed_kmh: 20\n"
      "network: {uplink: {model: constant, ms: 60}}\n"
      "sections:\n"
      "  - {id: A, name: bend, start_m: 0, end_m: 10}\n"
      "  - {id: F, name: slalom, start_m: 20, end_m: 90, maneuver: {type: slalom, wavelength_m: 30}}\n");
}

TEST(Override, ParsesKeyEqualsValue) {
  const ScenarioOverride o = ParseOverride("network.downlink.mu_ms=150");
  EXPECT_EQ(o.key, "network.downlink.mu_ms");
  EXPECT_EQ(o.value, "150");
  EXPECT_EQ(ParseOverride("a=b=c").value, "b=c");  // split at the first '='
  EXPECT_THAT([] { ParseOverride("speed_kmh"); },
              ThrowsMessage<InputError>(HasSubstr("--set: expected KEY=VALUE")));
  EXPECT_THAT([] { ParseOverride("=3"); }, ThrowsMessage<InputError>(HasSubstr("--set")));
}

TEST(Override, NestedKeysAreSetAndMissingMappingsCreated) {
  YAML::Node root = Tree();
  EXPECT_EQ(ApplyOverride(root, "f.yaml", {"network.uplink.ms", "80"}), "network.uplink.ms");
  EXPECT_EQ(root["network"]["uplink"]["ms"].as<double>(), 80.0);
  EXPECT_EQ(root["network"]["uplink"]["model"].as<std::string>(), "constant");  // siblings kept
  EXPECT_EQ(ApplyOverride(root, "f.yaml", {"network.downlink.mu_ms", "150"}), "network.downlink.mu_ms");
  EXPECT_EQ(root["network"]["downlink"]["mu_ms"].as<double>(), 150.0);
  EXPECT_EQ(ApplyOverride(root, "f.yaml", {"speed_kmh", "35"}), "speed_kmh");
  EXPECT_EQ(root["speed_kmh"].as<double>(), 35.0);
}

TEST(Override, SectionsByIdNameOrIndex) {
  YAML::Node root = Tree();
  EXPECT_EQ(ApplyOverride(root, "f.yaml", {"sections[F].maneuver.wavelength_m", "32"}),
            "sections[1].maneuver.wavelength_m");
  EXPECT_EQ(root["sections"][1]["maneuver"]["wavelength_m"].as<double>(), 32.0);
  EXPECT_EQ(root["sections"][1]["maneuver"]["type"].as<std::string>(), "slalom");
  EXPECT_EQ(ApplyOverride(root, "f.yaml", {"sections[bend].end_m", "12"}), "sections[0].end_m");
  EXPECT_EQ(root["sections"][0]["end_m"].as<double>(), 12.0);
  EXPECT_EQ(ApplyOverride(root, "f.yaml", {"sections[1].mu_cons", "0.5"}), "sections[1].mu_cons");
  EXPECT_EQ(root["sections"][1]["mu_cons"].as<double>(), 0.5);
  EXPECT_EQ(root["sections"].size(), 2u);  // no item created
}

TEST(Override, PathsThatCannotBeFollowedNameFileAndKey) {
  YAML::Node root = Tree();
  EXPECT_THAT(
      [&] {
        ApplyOverride(root, "f.yaml", {"sections[G].end_m", "1"});
      },
      ThrowsMessage<InputError>("f.yaml: --set sections[G].end_m: no section named 'G' (sections: A, F)"));
  EXPECT_THAT(
      [&] {
        ApplyOverride(root, "f.yaml", {"sections[2].end_m", "1"});
      },
      ThrowsMessage<InputError>(HasSubstr("sections has 2 items (indices from 0): no [2]")));
  EXPECT_THAT(
      [&] {
        ApplyOverride(root, "f.yaml", {"wind[0].speed_kmh", "1"});
      },
      ThrowsMessage<InputError>(HasSubstr("the scenario has no list wind")));
  EXPECT_THAT(
      [&] {
        ApplyOverride(root, "f.yaml", {"speed_kmh.x", "1"});
      },
      ThrowsMessage<InputError>(HasSubstr("speed_kmh is not a mapping")));
  EXPECT_THAT(
      [&] {
        ApplyOverride(root, "f.yaml", {"network[0].x", "1"});
      },
      ThrowsMessage<InputError>(HasSubstr("network is not a list")));
  for (const char* bad : {"a..b", "a.", ".a", "a[", "a[]", "a[0]b"})
    EXPECT_THAT(
        [&] {
          ApplyOverride(root, "f.yaml", {bad, "1"});
        },
        ThrowsMessage<InputError>(HasSubstr("f.yaml: --set " + std::string(bad) + ":")))
        << bad;
}

TEST(Override, LoadScenarioAppliesThemBeforeTheChecks) {
  const Scenario sc = LoadScenario(kPaperTrack, {{"network.downlink.mu_ms", "150"},
                                                 {"sections[F].maneuver.wavelength_m", "32"},
                                                 {"speed_kmh", "25"},
                                                 {"end.max_time_s", "60"}});
  EXPECT_EQ(sc.link.downlink.mu_ms, 150.0);
  EXPECT_EQ(sc.sections.at(5).maneuver.wavelength_m, 32.0);
  EXPECT_EQ(sc.speed_kmh, 25.0);
  EXPECT_EQ(sc.max_time_s, 60.0);
  ASSERT_EQ(sc.overrides.size(), 4u);
  EXPECT_EQ(sc.overrides[1].key, "sections[F].maneuver.wavelength_m");
  // Untouched fields keep the file's values.
  EXPECT_EQ(sc.link.downlink.xi, 0.29);
  EXPECT_EQ(sc.sections.at(5).maneuver.amplitude_m, 1.25);
}

TEST(Override, BadValuesFailTheLoadersOwnChecks) {
  EXPECT_THAT(
      [] {
        LoadScenario(kPaperTrack, {{"sections[F].maneuver.wavelength_m", "-3"}});
      },
      ThrowsMessage<InputError>(kPaperTrack +
                                ": sections[5].maneuver.wavelength_m: must be positive, got -3.000000 (from "
                                "--set sections[F].maneuver.wavelength_m=-3)"));
  EXPECT_THAT(
      [] {
        LoadScenario(kPaperTrack, {{"speed_kmh", "fast"}});
      },
      ThrowsMessage<InputError>(HasSubstr("speed_kmh: expected a number, got 'fast'")));
  // A key the schema does not know: the loader's unknown-field error, naming --set.
  EXPECT_THAT(
      [] {
        LoadScenario(kPaperTrack, {{"network.downlink.mean_ms", "3"}});
      },
      ThrowsMessage<InputError>(HasSubstr("network.downlink.mean_ms: unknown field")));
  EXPECT_THAT(
      [] {
        LoadScenario(kPaperTrack, {{"netwrk.x", "3"}});
      },
      ThrowsMessage<InputError>(HasSubstr("(from --set netwrk.x=3)")));
  // A known key that this scenario does not read: the uplink is constant, mu_ms is GEV's.
  EXPECT_THAT(
      [] {
        LoadScenario(kPaperTrack, {{"network.uplink.mu_ms", "100"}});
      },
      ThrowsMessage<InputError>(HasSubstr("--set network.uplink.mu_ms: the scenario does not read")));
  // Section C's manoeuvre is a double lane change: no wavelength.
  EXPECT_THAT(
      [] {
        LoadScenario(kPaperTrack, {{"sections[C].maneuver.wavelength_m", "30"}});
      },
      ThrowsMessage<InputError>(HasSubstr("sections[2].maneuver.wavelength_m: unknown field")));
  EXPECT_THAT(
      [] {
        LoadScenario(kPaperTrack, {{"sections[X].start_m", "1"}});
      },
      ThrowsMessage<InputError>(HasSubstr("--set sections[X].start_m: no section named 'X'")));
}

}  // namespace
}  // namespace teleopsim::sim
