#include "vehicle/param_file.h"

#include <cstdio>

namespace teleopsim::vehicle::param_file {

std::string Num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

YAML::Node LoadMapping(const std::string& path, const std::string& what) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(path, "", "cannot open " + what);
  } catch (const YAML::ParserException& e) {
    throw InputError(path,
                     "line " + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1),
                     "YAML syntax error: " + e.msg);
  }
  if (!root.IsMap()) throw InputError(path, "", "must be a YAML mapping of parameter: value");
  return root;
}

void CheckKeys(const YAML::Node& root, const std::set<std::string>& known, const std::string& path) {
  std::set<std::string> seen;
  for (const auto& kv : root) {
    // A non-scalar key (`[a]: 1`) would throw a yaml-cpp conversion error instead of an
    // InputError; a repeated key would silently shadow the other value.
    if (!kv.first.IsScalar()) {
      throw InputError(path, "line " + std::to_string(kv.first.Mark().line + 1), "keys must be plain names");
    }
    const std::string key = kv.first.Scalar();
    if (!known.count(key)) throw InputError(path, key, "unknown parameter (misspelt?)");
    if (!seen.insert(key).second) throw InputError(path, key, "given more than once");
  }
}

double ReadNumber(const YAML::Node& root, const std::string& key, const std::string& path) {
  const YAML::Node n = root[key];
  if (!n) throw InputError(path, key, "missing");
  if (!n.IsScalar()) throw InputError(path, key, "must be a number");
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    throw InputError(path, key, "must be a number (got '" + n.Scalar() + "')");
  }
}

void CheckRange(double v, double lo, bool allow_equal_lo, double hi, const std::string& key,
                const std::string& file) {
  if (!std::isfinite(v)) throw InputError(file, key, "must be a finite number");
  const bool lo_ok = allow_equal_lo ? v >= lo : v > lo;
  if (!lo_ok) {
    throw InputError(
        file, key,
        "must be " + std::string(allow_equal_lo ? ">= " : "> ") + Num(lo) + " (got " + Num(v) + ")");
  }
  if (v > hi) throw InputError(file, key, "must be <= " + Num(hi) + " (got " + Num(v) + ")");
}

}  // namespace teleopsim::vehicle::param_file
