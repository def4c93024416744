#pragma once
// YamlReader: typed, path-aware access to a YAML mapping for the loaders. Every error is an
// InputError naming the file and the dotted field path ("sections[2].end_m") with the YAML
// line, and unknown keys are rejected (a typo must not silently fall back to a default).
#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/choices.h"
#include "common/errors.h"

namespace teleopsim::sim {

// What a load read, shared by a reader and every Child / List item made from it: the field
// paths whose values were taken ("sections[2].maneuver.wavelength_m"; list items as
// "sections[2]"), and the fields whose value came from the command line (`run --set`, named
// in the error so that a bad value is not blamed on the file).
struct YamlReadLog {
  std::set<std::string> read;
  std::map<std::string, std::string> set_by;  // field path -> "--set KEY=VALUE"
};

class YamlReader {
 public:
  YamlReader(std::string file, YAML::Node node, std::string path = "",
             std::shared_ptr<YamlReadLog> log = nullptr);
  // Parses a file; YAML syntax errors become InputError(file, "line L, column C", ...).
  static YamlReader FromFile(const std::string& file);

  bool Has(const std::string& key) const;
  YamlReader Child(const std::string& key) const;              // required mapping
  std::vector<YamlReader> List(const std::string& key) const;  // required sequence (of anything)

  double Number(const std::string& key) const;
  double Number(const std::string& key, double fallback) const;
  int Int(const std::string& key, int fallback) const;
  std::uint64_t UInt64(const std::string& key, std::uint64_t fallback) const;
  bool Bool(const std::string& key, bool fallback) const;
  std::string String(const std::string& key) const;
  std::string String(const std::string& key, const std::string& fallback) const;
  std::string Enum(const std::string& key, const std::vector<std::string>& allowed,
                   const std::string& fallback) const;
  // One of the names in `table` (common/choices.h), parsed into its enum.
  template <class E, std::size_t N>
  E Choose(const std::string& key, const std::array<Choice<E>, N>& table, E fallback) const {
    std::vector<std::string> names;
    for (const auto& c : table) names.push_back(c.name);
    return *ParseChoice(table, Enum(key, names, ChoiceName(table, fallback)));
  }
  std::vector<std::string> Strings(const std::string& key) const;
  std::vector<double> Numbers(const std::string& key) const;  // sequence of numbers

  // Range checks: throw naming the field when !pred.
  double Positive(const std::string& key, std::optional<double> fallback = std::nullopt) const;
  double InRange(const std::string& key, double lo, double hi, std::optional<double> fallback = std::nullopt,
                 bool lo_open = false) const;

  // Rejects keys not in `known`.
  void AllowOnly(const std::set<std::string>& known) const;

  // Records key as read, for a value taken from node() directly rather than through the
  // accessors above (which record what they read themselves).
  void MarkRead(const std::string& key) const { log_->read.insert(Field(key)); }
  const YamlReadLog& log() const { return *log_; }
  // Errors about `field` (a full path) add " (from SOURCE)".
  void MarkSetBy(const std::string& field, const std::string& source) const { log_->set_by[field] = source; }

  const YAML::Node& node() const { return node_; }
  const std::string& file() const { return file_; }
  std::string Field(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const std::string& path() const { return path_; }
  [[noreturn]] void Fail(const std::string& key, const std::string& message) const;

 private:
  YAML::Node Get(const std::string& key) const;
  std::string file_;
  YAML::Node node_;
  std::string path_;
  std::shared_ptr<YamlReadLog> log_;
};

}  // namespace teleopsim::sim
