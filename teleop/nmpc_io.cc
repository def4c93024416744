#include "teleop/nmpc_io.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/errors.h"

namespace teleopsim::teleop {

std::string ToJsonLine(const NmpcProblem& p, bool reset_before) {
  nlohmann::json j;
  j["x0"] = p.x0;
  j["target"] = {p.target_V.x, p.target_V.y, p.target_V.yaw};
  j["v_ref"] = p.v_ref_mps;
  j["mu_cons"] = p.mu_cons;
  if (reset_before) j["reset"] = true;
  return j.dump();
}

NmpcProblem NmpcProblemFromJsonLine(const std::string& line, const std::string& source, int line_number) {
  return NmpcRecordFromJsonLine(line, source, line_number).problem;
}

NmpcRecord NmpcRecordFromJsonLine(const std::string& line, const std::string& source, int line_number) {
  const std::string where = "line " + std::to_string(line_number);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(line);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source, where, std::string("not valid JSON: ") + e.what());
  }
  const auto numbers = [&](const char* key, std::size_t count) {
    if (!j.is_object() || !j.contains(key)) throw InputError(source, where + ": " + key, "missing");
    const nlohmann::json& v = j[key];
    std::vector<double> out;
    if (count == 1) {
      if (!v.is_number()) throw InputError(source, where + ": " + key, "must be a number");
      out.push_back(v.get<double>());
    } else {
      if (!v.is_array() || v.size() != count)
        throw InputError(source, where + ": " + key,
                         "must be an array of " + std::to_string(count) + " numbers");
      for (const auto& e : v) {
        if (!e.is_number()) throw InputError(source, where + ": " + key, "must hold numbers");
        out.push_back(e.get<double>());
      }
    }
    for (double d : out)
      if (!std::isfinite(d)) throw InputError(source, where + ": " + key, "must be finite");
    return out;
  };
  NmpcProblem p;
  const std::vector<double> x0 = numbers("x0", vehicle::kSt9Size);
  std::copy(x0.begin(), x0.end(), p.x0.begin());
  const std::vector<double> t = numbers("target", 3);
  p.target_V = Pose2{t[0], t[1], t[2]};
  p.v_ref_mps = numbers("v_ref", 1)[0];
  p.mu_cons = numbers("mu_cons", 1)[0];
  if (p.mu_cons <= 0 || p.mu_cons > 2) throw InputError(source, where + ": mu_cons", "must be in (0, 2]");
  if (p.v_ref_mps < 0) throw InputError(source, where + ": v_ref", "must be >= 0");
  NmpcRecord r{p};
  if (j.contains("reset")) {
    if (!j["reset"].is_boolean()) throw InputError(source, where + ": reset", "must be true or false");
    r.reset_before = j["reset"].get<bool>();
  }
  return r;
}

std::vector<NmpcRecord> ReadNmpcRecords(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open file");
  std::vector<NmpcRecord> out;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    out.push_back(NmpcRecordFromJsonLine(line, path, n));
  }
  return out;
}

std::vector<NmpcProblem> ReadNmpcProblems(const std::string& path) {
  std::vector<NmpcProblem> out;
  for (const NmpcRecord& r : ReadNmpcRecords(path)) out.push_back(r.problem);
  return out;
}

}  // namespace teleopsim::teleop
