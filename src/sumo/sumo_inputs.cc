#include "src/sumo/sumo_inputs.h"

#include <array>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

#include "common/errors.h"
#include "src/sumo/xml_scan.h"

namespace teleopsim::sumo {
namespace fs = std::filesystem;

namespace {

// First element name of an XML file (skipping the declaration, comments and whitespace);
// empty if none is found in the first 64 kB.
std::string RootElement(std::istream& in) {
  std::string buf(65536, '\0');
  in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
  buf.resize(static_cast<std::size_t>(in.gcount()));
  std::size_t i = 0;
  while ((i = buf.find('<', i)) != std::string::npos) {
    if (buf.compare(i, 4, "<!--") == 0) {
      const std::size_t e = buf.find("-->", i + 4);
      if (e == std::string::npos) return "";
      i = e + 3;
    } else if (buf.compare(i, 2, "<?") == 0 || buf.compare(i, 2, "<!") == 0) {
      i += 2;
    } else {
      std::size_t e = i + 1;
      while (e < buf.size() && (std::isalnum(static_cast<unsigned char>(buf[e])) || buf[e] == '_')) ++e;
      return buf.substr(i + 1, e - i - 1);
    }
  }
  return "";
}

std::string CheckXmlFile(const std::string& path, const std::string& field, const char* what) {
  std::error_code ec;
  if (path.empty()) throw InputError(path, field, std::string("no ") + what + " file given");
  if (!fs::exists(path, ec)) throw InputError(path, field, std::string(what) + " file does not exist");
  if (!fs::is_regular_file(path, ec))
    throw InputError(path, field, std::string(what) + " path is not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, field, std::string(what) + " file is not readable");
  return RootElement(in);
}

std::string Resolve(const std::string& base_file, const std::string& rel) {
  const fs::path p(rel);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (fs::path(base_file).parent_path() / p).lexically_normal().string();
}

// Splits a list value at commas and whitespace; empty items are dropped.
std::vector<std::string> SplitList(const std::string& value, bool commas) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : value) {
    if (std::isspace(static_cast<unsigned char>(c)) || (commas && c == ',')) {
      if (!cur.empty()) out.push_back(std::move(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(std::move(cur));
  return out;
}

std::string Join(const std::vector<std::string>& items, const char* sep) {
  std::string s;
  for (const auto& i : items) s += (s.empty() ? "" : sep) + i;
  return s;
}

std::string FileName(const std::string& path) { return fs::path(path).filename().string(); }

std::string ReadWhole(const std::string& path, const std::string& field) {
  auto text = ReadTextFile(path);
  if (!text) throw InputError(path, field, "file is not readable");
  return std::move(*text);
}

// --- .sumocfg ----------------------------------------------------------------------------------

enum class InputKind { kNet, kRoutes, kAdditional };

std::optional<InputKind> InputOption(std::string_view name) {
  if (name == "net-file" || name == "net" || name == "n") return InputKind::kNet;
  if (name == "route-files" || name == "routes" || name == "r") return InputKind::kRoutes;
  if (name == "additional-files" || name == "additional" || name == "a") return InputKind::kAdditional;
  return std::nullopt;
}

// Options of <processing> / <routing> that teleopsim sets itself (src/sumo/bridge.cc).
bool SetByTeleopsim(std::string_view name) { return name == "collision.action"; }

// --- outputs in additional files ---------------------------------------------------------------

// The attribute naming the file an element makes SUMO write ("" if it writes none).
std::string_view OutputAttribute(std::string_view element) {
  static const std::array<std::string_view, 13> kFile = {
      "edgeData",   "laneData",          "edgeRelations",       "tazRelations", "vTypeProbe",
      "routeProbe", "e1Detector",        "inductionLoop",       "e2Detector",   "laneAreaDetector",
      "e3Detector", "entryExitDetector", "instantInductionLoop"};
  if (element == "timedEvent") return "dest";
  if (element == "calibrator") return "output";
  for (auto e : kFile)
    if (e == element) return "file";
  return "";
}

// Top-level elements that only define outputs: a file of nothing else leaves the simulation as
// it is.
bool OutputOnly(std::string_view element) {
  static const std::array<std::string_view, 6> kOnly = {"edgeData",     "laneData",   "edgeRelations",
                                                        "tazRelations", "timedEvent", "vTypeProbe"};
  for (auto e : kOnly)
    if (e == element) return true;
  return false;
}

bool IsNullDevice(const std::string& f) { return f == "NUL" || f == "nul" || f == "/dev/null"; }

// --- demand scan -------------------------------------------------------------------------------

bool IsDefaultType(const std::string& t) {
  static const std::array<std::string_view, 6> kDefaults = {"DEFAULT_VEHTYPE",  "DEFAULT_PEDTYPE",
                                                            "DEFAULT_BIKETYPE", "DEFAULT_TAXITYPE",
                                                            "DEFAULT_RAILTYPE", "DEFAULT_CONTAINERTYPE"};
  for (auto d : kDefaults)
    if (d == t) return true;
  return false;
}

struct Use {
  std::string what;  // "vehicle 'veh0'"
  std::string value;
  std::size_t line = 0;
};

// What one demand or additional file defines and uses.
struct FileScan {
  std::vector<std::string> types_defined;
  std::vector<Use> type_uses;  // the first use of each type in the file
  std::unordered_set<std::string> edges_named;
  std::unordered_set<std::string> edges_unknown;
  std::optional<Use> first_unknown_edge;
  std::vector<std::string> top_level;                        // distinct top-level element names, in order
  std::vector<std::pair<std::string, std::string>> outputs;  // element, file
};

FileScan ScanDemandText(const std::string& path, const std::string& text,
                        const std::unordered_set<std::string>* net_edges) {
  FileScan fs_;
  std::unordered_set<std::string> types_used;
  struct Owner {
    std::string what;
    int depth;
  };
  std::vector<Owner> owners;  // the open <vehicle>/<flow>/<trip> elements
  auto name_edge = [&](const std::string& edge, const std::string& what, std::size_t line) {
    fs_.edges_named.insert(edge);
    if (!net_edges || net_edges->count(edge)) return;
    if (fs_.edges_unknown.insert(edge).second && !fs_.first_unknown_edge)
      fs_.first_unknown_edge = Use{what, edge, line};
  };
  ScanXml(
      text,
      [&](const XmlTag& t) {
        if (t.depth == 1) {
          const std::string n(t.name);
          bool seen = false;
          for (const auto& e : fs_.top_level) seen |= e == n;
          if (!seen) fs_.top_level.push_back(n);
        }
        if (const std::string_view attr = OutputAttribute(t.name); !attr.empty()) {
          if (auto f = t.Get(attr); f && !f->empty() && !IsNullDevice(*f))
            fs_.outputs.emplace_back(std::string(t.name), Resolve(path, *f));
        }
        if (t.name == "vType" || t.name == "vTypeDistribution") {
          if (auto id = t.Get("id")) fs_.types_defined.push_back(*id);
          return;
        }
        const bool vehicle = t.name == "vehicle" || t.name == "flow" || t.name == "trip";
        if (vehicle) {
          const std::string what = std::string(t.name) + " '" + t.Get("id").value_or("") + "'";
          if (auto type = t.Get("type"); type && !type->empty() && types_used.insert(*type).second)
            fs_.type_uses.push_back({what, *type, t.line});
          if (t.name != "vehicle") {
            for (const char* a : {"from", "to"})
              if (auto e = t.Get(a); e && !e->empty()) name_edge(*e, what, t.line);
            if (auto via = t.Get("via"))
              for (const auto& e : SplitList(*via, false)) name_edge(e, what, t.line);
          }
          if (!t.self_closing) owners.push_back({what, t.depth});
          return;
        }
        if (t.name == "route") {
          const std::string what =
              owners.empty() ? "route '" + t.Get("id").value_or("") + "'" : owners.back().what;
          if (auto edges = t.Get("edges"))
            for (const auto& e : SplitList(*edges, false)) name_edge(e, what, t.line);
        }
      },
      [&](std::string_view name, int depth) {
        if (!owners.empty() && owners.back().depth == depth &&
            (name == "vehicle" || name == "flow" || name == "trip"))
          owners.pop_back();
      });
  return fs_;
}

}  // namespace

void CheckNetFile(const std::string& path, const std::string& field) {
  const std::string root = CheckXmlFile(path, field, "SUMO network");
  if (root != "net") {
    throw InputError(
        path, field,
        "not a SUMO network (root element <" + root + ">, expected <net>; build it with netconvert)");
  }
}

void CheckDemandFile(const std::string& path, const std::string& field) {
  const std::string root = CheckXmlFile(path, field, "SUMO demand");
  if (root != "routes" && root != "additional") {
    throw InputError(
        path, field,
        "not a SUMO route/demand file (root element <" + root + ">, expected <routes> or <additional>)");
  }
}

void CheckAdditionalFile(const std::string& path, const std::string& field) {
  const std::string root = CheckXmlFile(path, field, "SUMO additional");
  if (root != "additional" && root != "add" && root != "routes") {
    throw InputError(
        path, field,
        "not a SUMO additional file (root element <" + root + ">, expected <additional>, <add> or <routes>)");
  }
}

std::string SumoOptionName(const std::string& arg) {
  if (arg.size() < 2 || arg[0] != '-') return "";
  const std::size_t b = arg[1] == '-' ? 2 : 1;
  const std::size_t eq = arg.find('=', b);
  return arg.substr(b, eq == std::string::npos ? std::string::npos : eq - b);
}

SumoConfigFile ReadSumoConfig(const std::string& path) {
  const std::string root = CheckXmlFile(path, "", "SUMO configuration");
  if (root != "configuration" && root != "sumoConfiguration")
    throw InputError(path, "",
                     "not a SUMO configuration (root element <" + root + ">, expected <configuration>)");
  SumoConfigFile cfg;
  cfg.file = path;
  const std::string text = ReadWhole(path, "");
  struct Entry {
    std::string section, name, value;
    std::size_t line;
    bool has_value;
  };
  std::vector<Entry> entries;
  std::string section;
  ScanXml(text, [&](const XmlTag& t) {
    if (t.depth == 1) section = std::string(t.name);
    if (t.depth == 1 && !InputOption(t.name) && !t.Get("value")) return;  // a section
    if (t.depth == 0) return;
    const auto v = t.Get("value");
    entries.push_back(
        {t.depth == 1 ? "" : section, std::string(t.name), v.value_or(""), t.line, v.has_value()});
  });

  std::vector<std::pair<std::string, std::vector<std::string>>> ignored;  // section -> option names
  auto ignore = [&](const std::string& sec, const std::string& name) {
    for (auto& [s, names] : ignored)
      if (s == sec) {
        names.push_back(name);
        return;
      }
    ignored.push_back({sec, {name}});
  };
  bool net_seen = false;
  for (const Entry& e : entries) {
    const auto kind = InputOption(e.name);
    if (e.section == "input" || (e.section.empty() && kind)) {
      const std::string field = "input." + e.name;
      if (!kind)
        throw InputError(path, field,
                         "teleopsim reads only net-file, route-files and additional-files from <input>; "
                         "give other input options in the scenario's sumo.options");
      if (!e.has_value) throw InputError(path, field, "has no value attribute");
      const std::vector<std::string> files = SplitList(e.value, true);
      for (const std::string& f : files) {
        const std::string p = Resolve(path, f);
        std::error_code ec;
        if (!fs::is_regular_file(p, ec))
          throw InputError(path, field, "file not found: " + p + " (line " + std::to_string(e.line) + ")");
        switch (*kind) {
          case InputKind::kNet:
            if (net_seen || files.size() != 1) throw InputError(path, field, "names more than one network");
            net_seen = true;
            cfg.net_file = p;
            break;
          case InputKind::kRoutes:
            cfg.route_files.push_back(p);
            break;
          case InputKind::kAdditional:
            cfg.additional_files.push_back(p);
            break;
        }
      }
      continue;
    }
    if (e.section == "processing" || e.section == "routing") {
      if (!e.has_value) throw InputError(path, e.section + "." + e.name, "has no value attribute");
      if (SetByTeleopsim(e.name)) {
        ignore(e.section, e.name + " (teleopsim sets it)");
        continue;
      }
      cfg.options.push_back("--" + e.name);
      cfg.options.push_back(e.value);
      continue;
    }
    ignore(e.section.empty() ? "configuration" : e.section, e.name);
  }
  if (!net_seen) throw InputError(path, "input.net-file", "the configuration names no network");
  for (const auto& [sec, names] : ignored) {
    std::string why;
    if (sec == "time")
      why = " (teleopsim sets begin, end and step length itself: sumo.step_s, the run's length)";
    if (sec == "random_number") why = " (teleopsim sets the seed itself: the scenario's seed)";
    if (sec == "output") why = " (teleopsim writes no SUMO outputs)";
    cfg.notes.push_back(FileName(path) + ": <" + sec + "> not carried over: " + Join(names, ", ") + why);
  }
  return cfg;
}

SumoInputCheck CheckSumoInputs(const std::string& net_file, const std::vector<InputFile>& demand,
                               const std::vector<InputFile>& additional) {
  CheckNetFile(net_file, "");
  for (const auto& f : demand) CheckDemandFile(f.path, f.origin);
  for (const auto& f : additional) CheckAdditionalFile(f.path, f.origin);

  // The network's edges (internal ones excluded), if the network scans to its end.
  std::unordered_set<std::string> edges;
  bool net_complete = false;
  {
    const std::string text = ReadWhole(net_file, "");
    const XmlScanResult r = ScanXml(text, [&](const XmlTag& t) {
      if (t.depth != 1 || t.name != "edge") return;
      const auto id = t.Get("id");
      if (!id || id->empty() || (*id)[0] == ':' || t.Get("function").value_or("") == "internal") return;
      edges.insert(*id);
    });
    net_complete = r.complete;
  }
  const std::unordered_set<std::string>* net_edges = net_complete ? &edges : nullptr;

  struct Scanned {
    const InputFile* file;
    bool additional;
    FileScan scan;
  };
  std::vector<Scanned> files;
  std::unordered_set<std::string> types;
  for (int pass = 0; pass < 2; ++pass)
    for (const auto& f : pass == 0 ? demand : additional) {
      files.push_back({&f, pass == 1, ScanDemandText(f.path, ReadWhole(f.path, f.origin), net_edges)});
      for (const auto& t : files.back().scan.types_defined) types.insert(t);
    }

  for (const Scanned& s : files) {
    if (s.scan.first_unknown_edge) {
      const Use& u = *s.scan.first_unknown_edge;
      throw InputError(s.file->path, "line " + std::to_string(u.line),
                       u.what + ": edge '" + u.value + "' is not in the network " + net_file + "; " +
                           std::to_string(s.scan.edges_unknown.size()) + " of the " +
                           std::to_string(s.scan.edges_named.size()) +
                           " edges this file names are not in it (the demand of another network?)");
    }
    for (const Use& u : s.scan.type_uses)
      if (!types.count(u.value) && !IsDefaultType(u.value))
        throw InputError(s.file->path, "line " + std::to_string(u.line),
                         u.what + " has type '" + u.value +
                             "', which no <vType> or <vTypeDistribution> in the demand or additional "
                             "files defines (and it is not one of SUMO's DEFAULT_* types)");
  }

  SumoInputCheck out;
  for (const Scanned& s : files) {
    if (!s.additional) continue;
    const auto& top = s.scan.top_level;
    bool only = !top.empty();
    for (const auto& e : top) only &= OutputOnly(e);
    std::vector<std::string> written;
    for (const auto& [element, file] : s.scan.outputs) {
      bool seen = false;
      for (const auto& w : written) seen |= w == file;
      if (!seen) written.push_back(file);
    }
    if (only) {
      out.notes.push_back(s.file->path + ": not loaded: it only defines SUMO outputs (" + Join(top, ", ") +
                          "), which SUMO would write next to it: " + Join(written, ", "));
      continue;
    }
    out.additional_files.push_back(s.file->path);
    if (!written.empty())
      out.notes.push_back(s.file->path + ": SUMO writes " + Join(written, ", ") + " while it runs");
  }
  return out;
}

}  // namespace teleopsim::sumo
