#include "src/sumo/session.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <utility>

#include "common/errors.h"

namespace teleopsim::sumo {
namespace {

std::atomic<bool> g_active{false};
SumoSession* g_current = nullptr;
std::string g_log_file;                  // SetSumoLogFile; "" = drop
std::string g_purpose = "SUMO session";  // SumoLogPurpose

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

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int CountWarnings(const std::string& log) {
  int n = 0;
  for (std::size_t i = 0; i < log.size();) {
    if (log.compare(i, 8, "Warning:") == 0) ++n;
    const std::size_t e = log.find('\n', i);
    if (e == std::string::npos) break;
    i = e + 1;
  }
  return n;
}

// libsumo reports command-line errors (a bad sumo.options entry) and early parse errors on
// stderr itself, before it opens its log files, and prints on stdout with --verbose. While a
// libsumo simulation loads or closes, file descriptors 1 and 2 go to a file; Release()
// restores them and returns what was written meanwhile (an error message, or text for the log).
class OutputCapture {
 public:
  explicit OutputCapture(std::string path) : path_(std::move(path)) {
    Flush();
    const int fd = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (fd < 0) return;
    saved_out_ = ::dup(1);
    saved_err_ = ::dup(2);
    if (saved_out_ >= 0 && saved_err_ >= 0 && ::dup2(fd, 1) >= 0 && ::dup2(fd, 2) >= 0) {
      active_ = true;
    } else {
      Restore();
    }
    ::close(fd);
  }
  OutputCapture(const OutputCapture&) = delete;
  OutputCapture& operator=(const OutputCapture&) = delete;
  ~OutputCapture() { Release(); }
  std::string Release() {
    if (!active_) return "";
    active_ = false;
    Flush();
    Restore();
    std::string s = ReadAll(path_);
    std::error_code ec;
    std::filesystem::remove(path_, ec);
    return s;
  }

 private:
  static void Flush() {
    std::cout.flush();
    std::cerr.flush();
    std::fflush(stdout);
    std::fflush(stderr);
  }
  void Restore() {
    if (saved_out_ >= 0) {
      ::dup2(saved_out_, 1);
      ::close(saved_out_);
    }
    if (saved_err_ >= 0) {
      ::dup2(saved_err_, 2);
      ::close(saved_err_);
    }
    saved_out_ = saved_err_ = -1;
  }
  std::string path_;
  int saved_out_ = -1, saved_err_ = -1;
  bool active_ = false;
};

bool NamesOption(const std::vector<std::string>& options, const char* long_name, const char* short_name) {
  for (const auto& o : options) {
    const std::string n = SumoOptionName(o);
    if (n == long_name || n == short_name) return true;
  }
  return false;
}

std::string Joined(const std::vector<std::string>& files) {
  std::string r;
  for (const auto& f : files) r += (r.empty() ? "" : ",") + f;
  return r;
}

}  // namespace

void SetSumoLogFile(const std::string& path) { g_log_file = path; }

const std::string& SumoLogFile() { return g_log_file; }

void AppendToSumoLog(const std::string& text) {
  if (g_log_file.empty() || text.empty()) return;
  std::ofstream out(g_log_file, std::ios::app | std::ios::binary);
  out << text;
  if (text.back() != '\n') out << '\n';
}

SumoLogPurpose::SumoLogPurpose(std::string purpose)
    : previous_(std::exchange(g_purpose, std::move(purpose))) {}

SumoLogPurpose::~SumoLogPurpose() { g_purpose = std::move(previous_); }

SumoSession::SumoSession(const std::string& net_file, const std::vector<std::string>& demand_files,
                         const std::vector<std::string>& options, const SumoLaunch& launch)
    : SumoSession(SumoFiles{net_file, demand_files, {}}, options, launch) {}

SumoSession::SumoSession(const SumoFiles& files, const std::vector<std::string>& options,
                         const SumoLaunch& launch)
    : purpose_(g_purpose), net_file_(files.net_file), use_traci_(launch.use_traci) {
  TELEOPSIM_CHECK(!g_active.exchange(true), "a libsumo simulation is already loaded in this process");
  try {
    CheckNetFile(files.net_file, "net");
    for (std::size_t i = 0; i < files.demand_files.size(); ++i)
      CheckDemandFile(files.demand_files[i], "demand[" + std::to_string(i) + "]");
    for (std::size_t i = 0; i < files.additional_files.size(); ++i)
      CheckAdditionalFile(files.additional_files[i], "additional[" + std::to_string(i) + "]");
  } catch (...) {
    g_active = false;
    throw;
  }
  static std::atomic<int> counter{0};
  log_path_ = (std::filesystem::temp_directory_path() /
               ("teleopsim_sumo_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ".log"))
                  .string();
  std::vector<std::string> args = {"-n", files.net_file};
  if (!files.demand_files.empty()) args.insert(args.end(), {"-r", Joined(files.demand_files)});
  if (!files.additional_files.empty()) args.insert(args.end(), {"-a", Joined(files.additional_files)});
  args.insert(args.end(),
              {"--no-step-log", "true", "--xml-validation", "never", "--xml-validation.net", "never",
               "--message-log", log_path_, "--error-log", log_path_, "--duration-log.disable", "true"});
  if (!NamesOption(options, "no-warnings", "W")) args.insert(args.end(), {"--no-warnings", "true"});
  if (launch.use_traci && launch.binary.find("gui") != std::string::npos) {
    args.insert(args.end(), {"--start", "true", "--quit-on-end", "true"});
  }
  args.insert(args.end(), options.begin(), options.end());
  backend_ = launch.use_traci ? MakeLibtraciBackend(launch.binary) : MakeLibsumoBackend();
  // libtraci: SUMO is a child process that inherits fds 1 and 2 for its whole life; not captured.
  std::optional<OutputCapture> capture;
  if (!launch.use_traci) capture.emplace(log_path_ + ".out");
  try {
    backend_->Load(args);
  } catch (const std::exception& e) {
    const std::string early = capture ? capture->Release() : "";
    const std::string log = ErrorLog();
    std::error_code ec;
    std::filesystem::remove(log_path_, ec);
    g_active = false;
    closed_ = true;
    const std::string what = log.empty() ? std::string(e.what()) : log;
    const std::string message = early.empty() ? what : OneLine(early) + "; " + what;
    AppendToSumoLog("== teleopsim: " + purpose_ + ": SUMO on " + net_file_ + " did not load ==\n" + early +
                    what + "\n");
    throw InputError(files.net_file, "", "SUMO could not load the simulation: " + message);
  }
  if (capture) captured_ = capture->Release();
  g_current = this;
}

SumoSession::~SumoSession() { Close(); }

int SumoSession::Close() {
  if (closed_) return warnings_;
  closed_ = true;
  g_current = nullptr;
  std::string printed;
  {
    std::optional<OutputCapture> capture;
    if (!use_traci_) capture.emplace(log_path_ + ".out");
    try {
      backend_->Close();
    } catch (const std::exception&) {
      // Closing an already failed simulation: nothing more to release.
    }
    if (capture) printed = capture->Release();
  }
  const std::string log = ReadAll(log_path_);
  warnings_ = CountWarnings(log);
  std::string entry = "== teleopsim: " + purpose_ + ": SUMO on " + net_file_ + ", " +
                      std::to_string(warnings_) + (warnings_ == 1 ? " warning" : " warnings") + " ==\n";
  if (!captured_.empty() || !printed.empty())
    entry += "(printed by SUMO on stdout/stderr:)\n" + captured_ + printed;
  entry += log;
  if (!notes_.empty()) entry += (entry.back() == '\n' ? "" : "\n") + notes_;
  AppendToSumoLog(entry);
  std::error_code ec;
  std::filesystem::remove(log_path_, ec);
  g_active = false;
  return warnings_;
}

bool SumoSession::Active() { return g_active; }

SumoSession& SumoSession::Current() {
  TELEOPSIM_CHECK(g_current != nullptr, "no SUMO simulation is loaded");
  return *g_current;
}

std::string SumoSession::ErrorLog() const { return OneLine(ReadAll(log_path_)); }

}  // namespace teleopsim::sumo
