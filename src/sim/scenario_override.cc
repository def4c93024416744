#include "src/sim/scenario_override.h"

#include <cctype>

#include "common/errors.h"

namespace teleopsim::sim {
namespace {

bool IsIndex(const std::string& s) {
  if (s.empty() || s.size() > 9) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

// "sections" -> "section", for the messages; other lists are named as they are.
std::string ItemNoun(const std::string& list_key) {
  return list_key == "sections" ? "section" : "item of " + list_key;
}

// The item's id, else its name ("" when it has neither).
std::string ItemName(const YAML::Node& item, const char* key) {
  if (!item.IsMap()) return "";
  const YAML::Node n = item[key];
  return n && n.IsScalar() ? n.Scalar() : "";
}

}  // namespace

ScenarioOverride ParseOverride(const std::string& spec) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("", "--set", "expected KEY=VALUE (e.g. network.downlink.mu_ms=150), got '" + spec + "'");
  return {spec.substr(0, eq), spec.substr(eq + 1)};
}

std::vector<OverridePathPart> ParseOverridePath(const std::string& file, const std::string& key) {
  const std::string field = "--set " + key;
  std::vector<OverridePathPart> parts;
  std::size_t i = 0;
  while (true) {
    OverridePathPart p;
    while (i < key.size() && key[i] != '.' && key[i] != '[') p.key += key[i++];
    if (p.key.empty())
      throw InputError(file, field, "empty key in the path (expected e.g. network.downlink.mu_ms)");
    while (i < key.size() && key[i] == '[') {
      const auto close = key.find(']', i);
      if (close == std::string::npos) throw InputError(file, field, "'[' without its ']'");
      const std::string sel = key.substr(i + 1, close - i - 1);
      if (sel.empty()) throw InputError(file, field, "empty [] (give an index or a section's id)");
      p.selectors.push_back(sel);
      i = close + 1;
    }
    parts.push_back(std::move(p));
    if (i == key.size()) break;
    if (key[i] != '.') throw InputError(file, field, "expected '.' or '[' after ']'");
    ++i;
    if (i == key.size()) throw InputError(file, field, "the path ends in '.'");
  }
  return parts;
}

std::string ApplyOverride(YAML::Node root, const std::string& file, const ScenarioOverride& o) {
  const std::string field = "--set " + o.key;
  const std::vector<OverridePathPart> parts = ParseOverridePath(file, o.key);
  // `cur` is rebound with reset(): assigning one YAML::Node handle to another would copy the
  // node's contents into the tree instead of moving the handle.
  YAML::Node cur;
  cur.reset(root);
  std::string path;
  for (std::size_t pi = 0; pi < parts.size(); ++pi) {
    const OverridePathPart& part = parts[pi];
    const bool last = pi + 1 == parts.size();
    if (!cur.IsMap())
      throw InputError(file, field, (path.empty() ? "the top level" : path) + " is not a mapping");
    path += (path.empty() ? "" : ".") + part.key;
    if (!cur[part.key] || cur[part.key].IsNull()) {
      if (!part.selectors.empty()) throw InputError(file, field, "the scenario has no list " + path);
      if (last) {
        cur[part.key] = o.value;
        return path;
      }
      cur[part.key] = YAML::Node(YAML::NodeType::Map);
    }
    YAML::Node next = cur[part.key];
    cur.reset(next);
    for (const std::string& sel : part.selectors) {
      if (!cur.IsSequence()) throw InputError(file, field, path + " is not a list");
      std::size_t index = cur.size();
      if (IsIndex(sel)) {
        index = std::stoul(sel);
        if (index >= cur.size())
          throw InputError(
              file, field,
              path + " has " + std::to_string(cur.size()) + " items (indices from 0): no [" + sel + "]");
      } else {
        for (std::size_t k = 0; k < cur.size() && index == cur.size(); ++k)
          if (ItemName(cur[k], "id") == sel) index = k;
        for (std::size_t k = 0; k < cur.size() && index == cur.size(); ++k)
          if (ItemName(cur[k], "name") == sel) index = k;
        if (index == cur.size()) {
          std::string ids;
          for (std::size_t k = 0; k < cur.size(); ++k) {
            const std::string id = ItemName(cur[k], "id");
            if (!id.empty()) ids += (ids.empty() ? "" : ", ") + id;
          }
          throw InputError(file, field,
                           "no " + ItemNoun(part.key) + " named '" + sel + "'" +
                               (ids.empty() ? "" : " (" + part.key + ": " + ids + ")"));
        }
      }
      path.append("[").append(std::to_string(index)).append("]");
      YAML::Node item = cur[index];
      cur.reset(item);
    }
    if (last) {
      // A list item or a mapping replaced by a scalar: the loader's own check names it.
      cur = o.value;
      return path;
    }
  }
  return path;
}

}  // namespace teleopsim::sim
