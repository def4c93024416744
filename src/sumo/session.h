#pragma once
// One loaded libsumo simulation, RAII. libsumo is a process-wide singleton: at most one
// simulation is loaded per process at any time, so a SumoSession may exist only while no other
// one does (a programmer error otherwise, checked). Several sessions one after another in one
// process are fine: the destructor closes the simulation (libsumo::Simulation::close).
//
// Files are validated before SUMO sees them (missing, unreadable, or not the expected SUMO
// XML root element -> InputError naming the file), and a SUMO load failure becomes an
// InputError carrying SUMO's own message (read back from its --error-log), so no user
// mistake reaches SUMO's fatal-error path.
#include <memory>
#include <string>
#include <vector>

#include "src/sumo/backend.h"

namespace teleopsim::sumo {

// How SUMO runs: in-process through libsumo (default) or as a separate process through
// libtraci (e.g. sumo-gui for a live view; "sumo" works too and is what the tests use).
struct SumoLaunch {
  bool use_traci = false;
  std::string binary = "sumo-gui";  // with use_traci: the program launched
};

// Throws InputError(path, field, ...) unless path is a readable file whose first XML element
// is <net> (a SUMO network). field names the config/scenario field the path came from.
void CheckNetFile(const std::string& path, const std::string& field = "");
// Same for demand: the root element must be <routes> or <additional>.
void CheckDemandFile(const std::string& path, const std::string& field = "");

class SumoSession {
 public:
  // Loads SUMO with `net_file`, `demand_files` and `options` (SUMO command-line options,
  // e.g. {"--step-length", "0.02"}). Always adds --no-step-log, --xml-validation never
  // (the duarouter output names a schema that SUMO would otherwise try to fetch; see
  // docs/networks.md) and --error-log to a private file. Throws InputError on bad files or
  // on any SUMO load error.
  // With launch.use_traci and a sumo-gui binary, also adds --start and --quit-on-end.
  SumoSession(const std::string& net_file, const std::vector<std::string>& demand_files,
              const std::vector<std::string>& options, const SumoLaunch& launch = {});
  ~SumoSession();
  SumoSession(const SumoSession&) = delete;
  SumoSession& operator=(const SumoSession&) = delete;

  // True while a SumoSession exists in this process.
  static bool Active();
  // The session that exists now (programmer error if none).
  static SumoSession& Current();
  Backend& Api() { return *backend_; }
  // Contents of SUMO's error log so far (warnings and errors), for error messages.
  std::string ErrorLog() const;

 private:
  std::string error_log_path_;
  std::unique_ptr<Backend> backend_;
};

}  // namespace teleopsim::sumo
