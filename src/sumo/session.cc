#include "src/sumo/session.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "common/errors.h"

namespace teleopsim::sumo {
namespace {

std::atomic<bool> g_active{false};
SumoSession* g_current = nullptr;

// One line for the CLI: newlines become "; ".
std::string OneLine(const std::string& s) {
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

// libsumo reports command-line errors (a bad sumo.options entry) and early parse errors on
// stderr itself, before it opens --error-log, so the CLI's one-line error would follow
// SUMO's own lines. While a libsumo simulation loads, file descriptor 2 goes to a file:
// on failure its text joins the InputError; on success it is replayed to stderr unchanged.
class StderrCapture {
 public:
  explicit StderrCapture(std::string path) : path_(std::move(path)) {
    std::cerr.flush();
    std::fflush(stderr);
    saved_ = ::dup(2);
    const int fd = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (saved_ >= 0 && fd >= 0 && ::dup2(fd, 2) >= 0) active_ = true;
    if (fd >= 0) ::close(fd);
    if (!active_ && saved_ >= 0) ::close(saved_);
  }
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture& operator=(const StderrCapture&) = delete;
  ~StderrCapture() {
    const std::string s = Release();
    if (!s.empty()) std::fputs(s.c_str(), stderr);
  }
  // Restores stderr and returns what was written to it meanwhile.
  std::string Release() {
    if (!active_) return "";
    active_ = false;
    std::cerr.flush();
    std::fflush(stderr);
    ::dup2(saved_, 2);
    ::close(saved_);
    std::ifstream in(path_);
    std::stringstream ss;
    ss << in.rdbuf();
    std::error_code ec;
    std::filesystem::remove(path_, ec);
    return ss.str();
  }

 private:
  std::string path_;
  int saved_ = -1;
  bool active_ = false;
};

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
  if (!fs::is_regular_file(path, ec))
    throw InputError(path, field, std::string(what) + " path is not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, field, std::string(what) + " file is not readable");
  return RootElement(in);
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
  error_log_path_ =
      (std::filesystem::temp_directory_path() /
       ("teleopsim_sumo_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ".log"))
          .string();
  std::vector<std::string> args = {"-n", net_file};
  if (!demand_files.empty()) {
    std::string r;
    for (const auto& f : demand_files) r += (r.empty() ? "" : ",") + f;
    args.insert(args.end(), {"-r", r});
  }
  args.insert(args.end(), {"--no-step-log", "true", "--xml-validation", "never", "--xml-validation.net",
                           "never", "--error-log", error_log_path_, "--duration-log.disable", "true"});
  if (launch.use_traci && launch.binary.find("gui") != std::string::npos) {
    args.insert(args.end(), {"--start", "true", "--quit-on-end", "true"});
  }
  args.insert(args.end(), options.begin(), options.end());
  backend_ = launch.use_traci ? MakeLibtraciBackend(launch.binary) : MakeLibsumoBackend();
  // libtraci: SUMO is a child process that inherits fd 2 for its whole life; not captured.
  std::optional<StderrCapture> capture;
  if (!launch.use_traci) capture.emplace(error_log_path_ + ".stderr");
  try {
    backend_->Load(args);
  } catch (const std::exception& e) {
    const std::string early = capture ? OneLine(capture->Release()) : "";
    const std::string log = ErrorLog();
    std::error_code ec;
    std::filesystem::remove(error_log_path_, ec);
    g_active = false;
    const std::string what = log.empty() ? std::string(e.what()) : log;
    throw InputError(net_file, "",
                     "SUMO could not load the simulation: " + (early.empty() ? what : early + "; " + what));
  }
  capture.reset();  // replays anything SUMO printed while loading (warnings)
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
  return OneLine(ss.str());
}

}  // namespace teleopsim::sumo
