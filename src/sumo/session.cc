#include "src/sumo/session.h"

#include <unistd.h>

#include <atomic>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "vehicle/errors.h"

namespace teleopsim::sumo {
namespace {

std::atomic<bool> g_active{false};
SumoSession* g_current = nullptr;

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
  namespace fs = std::filesystem;
  std::error_code ec;
  if (path.empty()) throw InputError(path, field, std::string("no ") + what + " file given");
  if (!fs::exists(path, ec)) throw InputError(path, field, std::string(what) + " file does not exist");
  if (!fs::is_regular_file(path, ec)) throw InputError(path, field, std::string(what) + " path is not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, field, std::string(what) + " file is not readable");
  return RootElement(in);
}

}  // namespace

void CheckNetFile(const std::string& path, const std::string& field) {
  const std::string root = CheckXmlFile(path, field, "SUMO network");
  if (root != "net") {
    throw InputError(path, field,
                     "not a SUMO network (root element <" + root + ">, expected <net>; build it with netconvert)");
  }
}

void CheckDemandFile(const std::string& path, const std::string& field) {
  const std::string root = CheckXmlFile(path, field, "SUMO demand");
  if (root != "routes" && root != "additional") {
    throw InputError(path, field, "not a SUMO route/demand file (root element <" + root +
                                      ">, expected <routes> or <additional>)");
  }
}

SumoSession::SumoSession(const std::string& net_file, const std::vector<std::string>& demand_files,
                         const std::vector<std::string>& options, const SumoLaunch& launch) {
  TELEOPSIM_CHECK(!g_active.exchange(true), "a libsumo simulation is already loaded in this process");
  try {
    CheckNetFile(net_file, "net");
    for (std::size_t i = 0; i < demand_files.size(); ++i) {
      CheckDemandFile(demand_files[i], "demand[" + std::to_string(i) + "]");
    }
  } catch (...) {
    g_active = false;
    throw;
  }
  static std::atomic<int> counter{0};
  error_log_path_ = (std::filesystem::temp_directory_path() /
                     ("teleopsim_sumo_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ".log"))
                        .string();
  std::vector<std::string> args = {"-n", net_file};
  if (!demand_files.empty()) {
    std::string r;
    for (const auto& f : demand_files) r += (r.empty() ? "" : ",") + f;
    args.insert(args.end(), {"-r", r});
  }
  args.insert(args.end(), {"--no-step-log", "true", "--xml-validation", "never", "--xml-validation.net", "never",
                           "--error-log", error_log_path_, "--duration-log.disable", "true"});
  if (launch.use_traci && launch.binary.find("gui") != std::string::npos) {
    args.insert(args.end(), {"--start", "true", "--quit-on-end", "true"});
  }
  args.insert(args.end(), options.begin(), options.end());
  backend_ = launch.use_traci ? MakeLibtraciBackend(launch.binary) : MakeLibsumoBackend();
  try {
    backend_->Load(args);
  } catch (const std::exception& e) {
    const std::string log = ErrorLog();
    std::error_code ec;
    std::filesystem::remove(error_log_path_, ec);
    g_active = false;
    throw InputError(net_file, "", "SUMO could not load the simulation: " + (log.empty() ? std::string(e.what()) : log));
  }
  g_current = this;
}

SumoSession::~SumoSession() {
  g_current = nullptr;
  try {
    backend_->Close();
  } catch (const std::exception&) {
    // Closing an already failed simulation: nothing more to release.
  }
  std::error_code ec;
  std::filesystem::remove(error_log_path_, ec);
  g_active = false;
}

bool SumoSession::Active() { return g_active; }

SumoSession& SumoSession::Current() {
  TELEOPSIM_CHECK(g_current != nullptr, "no SUMO simulation is loaded");
  return *g_current;
}

std::string SumoSession::ErrorLog() const {
  std::ifstream in(error_log_path_);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  // One line for the CLI: newlines become "; ".
  std::string out;
  for (char c : s) {
    if (c == '\n') {
      if (!out.empty() && out.back() != ' ') out += "; ";
    } else {
      out += c;
    }
  }
  while (!out.empty() && (out.back() == ' ' || out.back() == ';')) out.pop_back();
  return out;
}

}  // namespace teleopsim::sumo
