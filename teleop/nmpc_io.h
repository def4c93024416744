#pragma once
// NMPC problem records as JSON lines: what `SrptConfig::record_path` writes during a run and
// `teleopsim bench nmpc --problems FILE` replays (docs/nmpc.md). Not part of the solver: the
// NMPC itself (teleop/nmpc.h) neither reads nor writes files.
//
// Record: {"x0":[9 numbers, St9 order],"target":[x,y,yaw],"v_ref":..,"mu_cons":..}, one per
// line; numbers are written with nlohmann-json's shortest round-trip form, so a record read
// back is bit-identical to the problem that was written.
#include <string>
#include <vector>

#include "teleop/nmpc_problem.h"

namespace teleopsim::teleop {

// JSON-lines record: {"x0":[9 numbers],"target":[x,y,yaw],"v_ref":..,"mu_cons":..}.
std::string ToJsonLine(const NmpcProblem& p);
// Throws teleopsim::InputError(source, "line N: field", message) on malformed input.
NmpcProblem NmpcProblemFromJsonLine(const std::string& line, const std::string& source = "",
                                    int line_number = 0);
std::vector<NmpcProblem> ReadNmpcProblems(const std::string& path);  // blank lines skipped

}  // namespace teleopsim::teleop
