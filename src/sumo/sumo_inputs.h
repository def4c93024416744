#pragma once
// SUMO's input files, checked before SUMO sees them (docs/networks.md, "Real SUMO scenarios"):
//  - the root element of a network, demand or additional file (CheckNetFile, ...);
//  - a .sumocfg (ReadSumoConfig): the files its <input> names and the options of its
//    <processing> and <routing> sections, which teleopsim carries over; the rest is noted;
//  - the load-time demand checks (CheckSumoInputs): every vehicle type used is defined, every
//    edge a route or trip names is in the network; additional files that only define SUMO
//    outputs are left out.
// Every problem is an InputError naming the file, the field or line, and what is wrong. Plain
// file scans (src/sumo/xml_scan.h), no libsumo: the scenario loader (and its fuzz target) run
// them without SUMO.
#include <string>
#include <vector>

namespace teleopsim::sumo {

// Throw InputError(path, field, ...) unless `path` is a readable regular file whose first XML
// element is the expected one. `field` names where the path came from (a scenario field).
void CheckNetFile(const std::string& path, const std::string& field = "");     // <net>
void CheckDemandFile(const std::string& path, const std::string& field = "");  // <routes>, <additional>
// <additional>, <add> (older SUMO files, e.g. $SUMO_HOME/tools/game/input_additional.add.xml)
// or <routes> (vehicle types kept in a routes file): SUMO reads any of them as additional.
void CheckAdditionalFile(const std::string& path, const std::string& field = "");

// A .sumocfg as teleopsim uses it in place of `sumo -c FILE`.
struct SumoConfigFile {
  std::string file;                           // the .sumocfg
  std::string net_file;                       // <input> net-file, resolved
  std::vector<std::string> route_files;       // <input> route-files, resolved, in order
  std::vector<std::string> additional_files;  // <input> additional-files, resolved, in order
  std::vector<std::string> options;           // <processing> and <routing>: {"--NAME", "VALUE", ...}
  std::vector<std::string> notes;             // what was not carried over, one line each
};

// Reads `path` (root <configuration>). Values of <input> entries are lists separated by commas
// or spaces, relative to the .sumocfg's directory. Throws InputError(path, "input.ELEMENT", ...)
// for a file it names that does not exist, an <input> entry other than net-file, route-files
// and additional-files, a missing net-file, or a file that is no SUMO configuration.
// <processing> and <routing> options become SUMO command-line options, except those teleopsim
// sets itself (collision.action); <time>, <random_number>, <report>, <output>, <gui_only> and
// any other section are not carried over (a note names them).
SumoConfigFile ReadSumoConfig(const std::string& path);

// The option an argument names: "--time-to-teleport" -> "time-to-teleport",
// "--a=b" -> "a", "-W" -> "W"; "" if `arg` is not an option (a value).
std::string SumoOptionName(const std::string& arg);

// A demand or additional file and where it was named (for the root-element errors), e.g.
// {"/x/a.rou.xml", "sumo.demand[0]"} or {"/g/A10KW/osm.truck.rou.xml", "A10KW.sumocfg: input.route-files"}.
struct InputFile {
  std::string path;
  std::string origin;
};

struct SumoInputCheck {
  std::vector<std::string> additional_files;  // the ones to load: output-only files left out
  std::vector<std::string> notes;             // for the SUMO log: what was left out, what SUMO will write
};

// The load-time checks, in this order, each an InputError on the first problem:
//  - the root element of the net, of each demand and of each additional file;
//  - edges: every edge of a <route edges="...">, and the from/to/via of a <trip> or <flow>,
//    in a demand or additional file must be an <edge> of the network (not an internal one);
//    the error names the file, the line, the vehicle (or route), the first unknown edge and
//    how many of the distinct edges the file names are unknown. Skipped if the network does
//    not scan to its end (SUMO then reports where it is malformed);
//  - types: the type="X" of every <vehicle>, <flow> and <trip> must be a <vType id="X"> or
//    <vTypeDistribution id="X"> in some demand or additional file, or one of SUMO's default
//    types (DEFAULT_VEHTYPE, DEFAULT_PEDTYPE, DEFAULT_BIKETYPE, DEFAULT_TAXITYPE,
//    DEFAULT_RAILTYPE, DEFAULT_CONTAINERTYPE); the error names the file, the line, the vehicle and the type.
// An additional file whose top-level elements all define SUMO outputs (edgeData, laneData,
// edgeRelations, tazRelations, timedEvent, vTypeProbe) changes nothing in the simulation and
// would make SUMO write files next to it: it is left out, with a note. Other files that
// define outputs (detectors with file=...) are loaded; a note names what SUMO will write.
SumoInputCheck CheckSumoInputs(const std::string& net_file, const std::vector<InputFile>& demand,
                               const std::vector<InputFile>& additional);

}  // namespace teleopsim::sumo
