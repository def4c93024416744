#include "src/sim/yaml_reader.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace teleopsim::sim {

namespace {
std::string LineOf(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return "";
  return " (line " + std::to_string(m.line + 1) + ")";
}
}  // namespace

YamlReader::YamlReader(std::string file, YAML::Node node, std::string path, std::shared_ptr<YamlReadLog> log)
    : file_(std::move(file)),
      node_(std::move(node)),
      path_(std::move(path)),
      log_(log ? std::move(log) : std::make_shared<YamlReadLog>()) {}

YamlReader YamlReader::FromFile(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file, "", "cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  YAML::Node root;
  try {
    root = YAML::Load(ss.str());
  } catch (const YAML::Exception& e) {
    throw InputError(
        file, "line " + std::to_string(e.mark.line + 1) + ", column " + std::to_string(e.mark.column + 1),
        "YAML syntax error: " + e.msg);
  }
  if (!root.IsMap()) throw InputError(file, "", "expected a YAML mapping at the top level");
  return YamlReader(file, root, "");
}

void YamlReader::Fail(const std::string& key, const std::string& message) const {
  const YAML::Node n = (!key.empty() && node_.IsMap() && node_[key]) ? node_[key] : node_;
  const std::string field = key.empty() ? path_ : Field(key);
  const auto set = log_->set_by.find(field);
  throw InputError(file_, field,
                   message + (set == log_->set_by.end() ? LineOf(n) : " (from " + set->second + ")"));
}

bool YamlReader::Has(const std::string& key) const {
  return node_.IsMap() && node_[key] && !node_[key].IsNull();
}

YAML::Node YamlReader::Get(const std::string& key) const {
  if (!Has(key)) Fail(key, "missing required field");
  MarkRead(key);
  return node_[key];
}

YamlReader YamlReader::Child(const std::string& key) const {
  YAML::Node n = Get(key);
  if (!n.IsMap()) Fail(key, "expected a mapping");
  return YamlReader(file_, n, Field(key), log_);
}

std::vector<YamlReader> YamlReader::List(const std::string& key) const {
  YAML::Node n = Get(key);
  if (!n.IsSequence()) Fail(key, "expected a list");
  std::vector<YamlReader> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    out.emplace_back(file_, n[i], Field(key) + "[" + std::to_string(i) + "]", log_);
    log_->read.insert(out.back().path());
  }
  return out;
}

double YamlReader::Number(const std::string& key) const {
  YAML::Node n = Get(key);
  double v = 0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v))
    Fail(key, "expected a number, got '" + (n.IsScalar() ? n.Scalar() : std::string("non-scalar")) + "'");
  if (!std::isfinite(v)) Fail(key, "must be finite");
  return v;
}

double YamlReader::Number(const std::string& key, double fallback) const {
  return Has(key) ? Number(key) : fallback;
}

int YamlReader::Int(const std::string& key, int fallback) const {
  if (!Has(key)) return fallback;
  MarkRead(key);
  YAML::Node n = node_[key];
  int v = 0;
  if (!n.IsScalar() || !YAML::convert<int>::decode(n, v)) Fail(key, "expected an integer");
  return v;
}

std::uint64_t YamlReader::UInt64(const std::string& key, std::uint64_t fallback) const {
  if (!Has(key)) return fallback;
  MarkRead(key);
  YAML::Node n = node_[key];
  long long v = 0;
  if (!n.IsScalar() || !YAML::convert<long long>::decode(n, v) || v < 0)
    Fail(key, "expected a non-negative integer");
  return static_cast<std::uint64_t>(v);
}

bool YamlReader::Bool(const std::string& key, bool fallback) const {
  if (!Has(key)) return fallback;
  MarkRead(key);
  YAML::Node n = node_[key];
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) Fail(key, "expected true or false");
  return v;
}

std::string YamlReader::String(const std::string& key) const {
  YAML::Node n = Get(key);
  if (!n.IsScalar()) Fail(key, "expected a string");
  return n.Scalar();
}

std::string YamlReader::String(const std::string& key, const std::string& fallback) const {
  return Has(key) ? String(key) : fallback;
}

std::string YamlReader::Enum(const std::string& key, const std::vector<std::string>& allowed,
                             const std::string& fallback) const {
  const std::string v = String(key, fallback);
  for (const auto& a : allowed)
    if (a == v) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  Fail(key, "'" + v + "' is not one of: " + list);
}

std::vector<std::string> YamlReader::Strings(const std::string& key) const {
  YAML::Node n = Get(key);
  if (!n.IsSequence()) Fail(key, "expected a list of strings");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsScalar())
      YamlReader(file_, n, Field(key)).Fail("", "item " + std::to_string(i) + " is not a string");
    out.push_back(n[i].Scalar());
    log_->read.insert(Field(key) + "[" + std::to_string(i) + "]");
  }
  return out;
}

std::vector<double> YamlReader::Numbers(const std::string& key) const {
  YAML::Node n = Get(key);
  if (!n.IsSequence()) Fail(key, "expected a list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    double v = 0;
    if (!n[i].IsScalar() || !YAML::convert<double>::decode(n[i], v) || !std::isfinite(v))
      Fail(key, "item " + std::to_string(i) + " is not a finite number");
    out.push_back(v);
    log_->read.insert(Field(key) + "[" + std::to_string(i) + "]");
  }
  return out;
}

double YamlReader::Positive(const std::string& key, std::optional<double> fallback) const {
  const double v = (fallback && !Has(key)) ? *fallback : Number(key);
  if (!(v > 0)) Fail(key, "must be positive, got " + std::to_string(v));
  return v;
}

double YamlReader::InRange(const std::string& key, double lo, double hi, std::optional<double> fallback,
                           bool lo_open) const {
  const double v = (fallback && !Has(key)) ? *fallback : Number(key);
  const bool ok_lo = lo_open ? v > lo : v >= lo;
  if (!ok_lo || v > hi) {
    std::ostringstream os;
    os << "must be in " << (lo_open ? "(" : "[") << lo << ", " << hi << "], got " << v;
    Fail(key, os.str());
  }
  return v;
}

void YamlReader::AllowOnly(const std::set<std::string>& known) const {
  if (!node_.IsMap()) return;
  std::set<std::string> seen;
  for (const auto& kv : node_) {
    // A key that is a list or mapping (`[a]: 1`) would make as<std::string>() throw a
    // yaml-cpp conversion error (exit code 1, no field); a repeated key would silently
    // shadow the other value (yaml-cpp keeps both, lookups find one).
    if (!kv.first.IsScalar())
      throw InputError(file_, path_.empty() ? "(top level)" : path_,
                       "keys must be plain names" + LineOf(kv.first));
    const std::string k = kv.first.Scalar();
    if (!seen.insert(k).second) throw InputError(file_, Field(k), "given more than once" + LineOf(kv.first));
    if (!known.count(k)) {
      std::string list;
      for (const auto& a : known) list += (list.empty() ? "" : ", ") + a;
      // A key made by `run --set` (a misspelt path) says so instead of giving a line.
      std::string from = LineOf(kv.first);
      for (const auto& [field, source] : log_->set_by)
        if (field.rfind(Field(k), 0) == 0 && (field.size() == Field(k).size() ||
                                              field[Field(k).size()] == '.' || field[Field(k).size()] == '['))
          from = " (from " + source + ")";
      throw InputError(file_, Field(k), "unknown field (known: " + list + ")" + from);
    }
  }
}

}  // namespace teleopsim::sim
