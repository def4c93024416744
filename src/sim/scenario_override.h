#pragma once
// `teleopsim run --set KEY=VALUE`: a value put into the scenario's YAML tree before it is read
// (LoadScenario), so that every field of the schema (scenarios/README.md) can be varied by a
// sweep without a copy of the file per value.
//
// KEY is a path of mapping keys joined by '.', each optionally followed by [SEL] to pick an
// item of a list: SEL is an index (0-based) or the item's `id` (or else its `name`), e.g.
//   speed_kmh   network.downlink.mu_ms   sections[F].maneuver.wavelength_m   friction[0].mu
// Missing mapping keys along the path are created (end.max_time_s on a scenario without an
// end block; the new block's other fields take the schema's defaults); list items are never
// created. VALUE is stored as a YAML scalar
// (the loader then reads it as a number, a boolean or a string, as the field wants).
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "src/sim/scenario.h"

namespace teleopsim::sim {

// "KEY=VALUE" (split at the first '='); InputError("", "--set", ...) without a '=' or a key.
ScenarioOverride ParseOverride(const std::string& spec);

// The path's parts: "sections[F].maneuver" -> {{"sections", {"F"}}, {"maneuver", {}}}.
struct OverridePathPart {
  std::string key;
  std::vector<std::string> selectors;
};
// InputError(file, "--set KEY", ...) for an empty part or an unclosed '['.
std::vector<OverridePathPart> ParseOverridePath(const std::string& file, const std::string& key);

// Puts o.value at o.key in root (a mapping). Returns the field path the loader will name
// ("sections[5].maneuver.wavelength_m": selectors resolved to indices). Throws
// InputError(file, "--set KEY", ...) when the path cannot be followed: a list item that is not
// there ("no section named 'X' (sections: A, B)"), a scalar where the path goes on.
std::string ApplyOverride(YAML::Node root, const std::string& file, const ScenarioOverride& o);

}  // namespace teleopsim::sim
