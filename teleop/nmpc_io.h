#pragma once
// NMPC problem records as JSON lines: what `SrptConfig::record_path` writes during a run and
// `teleopsim bench nmpc --problems FILE` replays (docs/nmpc.md). Not part of the solver: the
// NMPC itself (teleop/nmpc.h) neither reads nor writes files.
//
// Record: {"x0":[9 numbers, St9 order],"target":[x,y,yaw],"v_ref":..,"mu_cons":..}, one per
// line, plus "reset":true on the first problem after the controller reset the NMPC's warm
// start (a stop below its low-speed threshold: that solve starts cold), so that a replay
// starts cold where the run did; numbers are written with nlohmann-json's shortest
// round-trip form, so a record read back is bit-identical to the problem that was written.
#include <string>
#include <vector>

#include "teleop/nmpc_problem.h"

namespace teleopsim::teleop {

struct NmpcRecord {
  NmpcProblem problem;
  bool reset_before = false;  // the warm start was reset before this solve
};

// JSON-lines record: {"x0":[9 numbers],"target":[x,y,yaw],"v_ref":..,"mu_cons":..[,"reset":true]}.
std::string ToJsonLine(const NmpcProblem& p, bool reset_before = false);
// Throws teleopsim::InputError(source, "line N: field", message) on malformed input.
NmpcRecord NmpcRecordFromJsonLine(const std::string& line, const std::string& source = "",
                                  int line_number = 0);
NmpcProblem NmpcProblemFromJsonLine(const std::string& line, const std::string& source = "",
                                    int line_number = 0);
std::vector<NmpcRecord> ReadNmpcRecords(const std::string& path);    // blank lines skipped
std::vector<NmpcProblem> ReadNmpcProblems(const std::string& path);  // the records' problems

}  // namespace teleopsim::teleop
