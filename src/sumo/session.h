#pragma once
// One loaded libsumo simulation, RAII. libsumo is a process-wide singleton: at most one
// simulation is loaded per process at any time, so a SumoSession may exist only while no other
// one does (a programmer error otherwise, checked). Several sessions one after another in one
// process are fine: Close() or the destructor closes the simulation (libsumo::Simulation::close).
//
// Files are validated before SUMO sees them (missing, unreadable, or not the expected SUMO
// XML root element -> InputError naming the file; src/sumo/sumo_inputs.h), and a SUMO load
// failure becomes an InputError carrying SUMO's own message (read back from its log), so no
// user mistake reaches SUMO's fatal-error path.
//
// SUMO's messages (docs/networks.md, "SUMO's messages"): every session passes
// --message-log and --error-log to a private file and --no-warnings true, which together keep
// SUMO 1.15 silent on the terminal (measured: its warnings go only to the files, its errors
// become exceptions); file descriptors 1 and 2 are redirected to a file while SUMO loads and
// closes, since option errors are printed before SUMO opens its logs. SUMO writes its log
// files when the simulation closes; Close() then appends them to the process's SUMO log
// (SetSumoLogFile; `teleopsim run` sets OUT/sumo.log), after a header line naming the
// session's purpose (SumoLogPurpose), and counts the warnings. Without a SUMO log file (the
// default: tests, benchmarks) the messages are dropped.
#include <memory>
#include <string>
#include <vector>

#include "src/sumo/backend.h"
#include "src/sumo/sumo_inputs.h"

namespace teleopsim::sumo {

// How SUMO runs: in-process through libsumo (default) or as a separate process through
// libtraci (e.g. sumo-gui for a live view; "sumo" works too and is what the tests use).
struct SumoLaunch {
  bool use_traci = false;
  std::string binary = "sumo-gui";  // with use_traci: the program launched
};

// The process's SUMO log: sessions append to `path` ("" = drop SUMO's messages, the default).
void SetSumoLogFile(const std::string& path);
const std::string& SumoLogFile();
// Appends `text` (a newline is added if it has none) to the SUMO log, if one is set.
void AppendToSumoLog(const std::string& text);

// While it lives, the sessions opened name `purpose` in their header line in the SUMO log,
// e.g. "world: lane geometry" or "mode srpt"; nests (the previous purpose comes back).
class SumoLogPurpose {
 public:
  explicit SumoLogPurpose(std::string purpose);
  ~SumoLogPurpose();
  SumoLogPurpose(const SumoLogPurpose&) = delete;
  SumoLogPurpose& operator=(const SumoLogPurpose&) = delete;

 private:
  std::string previous_;
};

// What one SUMO simulation loads.
struct SumoFiles {
  std::string net_file;
  std::vector<std::string> demand_files;      // -r
  std::vector<std::string> additional_files;  // -a
};

class SumoSession {
 public:
  // Loads SUMO with the files and `options` (SUMO command-line options, e.g.
  // {"--step-length", "0.02"}). Always adds --no-step-log, --xml-validation never (the
  // duarouter output names a schema that SUMO would otherwise try to fetch; see
  // docs/networks.md), --message-log and --error-log to a private file and --no-warnings true
  // (unless `options` name --no-warnings). Throws InputError on bad files or on any SUMO load error.
  // With launch.use_traci and a sumo-gui binary, also adds --start and --quit-on-end.
  SumoSession(const SumoFiles& files, const std::vector<std::string>& options, const SumoLaunch& launch = {});
  SumoSession(const std::string& net_file, const std::vector<std::string>& demand_files,
              const std::vector<std::string>& options, const SumoLaunch& launch = {});
  ~SumoSession();  // Close()
  SumoSession(const SumoSession&) = delete;
  SumoSession& operator=(const SumoSession&) = delete;

  // Closes the simulation (another session may follow), files SUMO's messages in the SUMO log
  // and returns the number of SUMO warnings ("Warning:" lines) of this session. Once closed,
  // Api() must not be used; later calls return the same count.
  int Close();

  // True while a SumoSession exists in this process and is not closed.
  static bool Active();
  // The session that exists now (programmer error if none).
  static SumoSession& Current();
  Backend& Api() { return *backend_; }
  // A line of teleopsim's about this session (e.g. SUMO's exception that ended a run, which
  // SUMO itself does not log), written after SUMO's messages in the session's block.
  void AddNote(const std::string& line) { notes_ += line + "\n"; }
  // Contents of SUMO's error log so far (SUMO writes it at close: empty while the simulation
  // runs), on one line, for error messages.
  std::string ErrorLog() const;

 private:
  std::string log_path_;  // SUMO's private --message-log / --error-log
  std::string purpose_, net_file_;
  std::string captured_;  // what SUMO printed on fds 1 and 2 while loading
  std::string notes_;     // AddNote
  std::unique_ptr<Backend> backend_;
  bool use_traci_ = false;
  bool closed_ = false;
  int warnings_ = 0;
};

}  // namespace teleopsim::sumo
