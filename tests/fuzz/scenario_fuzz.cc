// libFuzzer target: the scenario loader sim::LoadScenario (src/sim/scenario.cc, yaml_reader.cc,
// compiled into this target directly so it needs neither libsumo nor OpenCV).
// The input is written as WORK/scenarios/fuzz.yaml, with WORK/sumo_net, WORK/vehicle and WORK/tests
// symlinked to the source tree, so the relative paths of the seed scenarios
// (../sumo_net/..., ../vehicle/params/...) resolve and the loader gets past the file checks
// into every section.
#include <cstdint>
#include <filesystem>

#include "src/sim/scenario.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

const std::string& ScenarioPath() {
  static const std::string path = [] {
    namespace fs = std::filesystem;
    const std::string work = teleopsim::fuzz::WorkDir();
    fs::create_directories(work + "/scenarios");
    for (const char* d : {"sumo_net", "vehicle", "tests"}) {
      std::error_code ec;
      fs::create_directory_symlink(std::string(TELEOPSIM_SOURCE_DIR) + "/" + d, work + "/" + d, ec);
    }
    return work + "/scenarios/fuzz.yaml";
  }();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string& path = ScenarioPath();
  teleopsim::fuzz::WriteBytes(path, data, size);
  teleopsim::fuzz::ExpectCleanLoad([&] {
    const teleopsim::sim::Scenario sc = teleopsim::sim::LoadScenario(path);
    // Use what was loaded the way BuildWorld does, so a value that passed validation but
    // breaks the arithmetic (e.g. a zero-length manoeuvre) shows up under UBSan.
    for (const auto& s : sc.sections) (void)s.maneuver.Offset(0.5 * (s.end_m - s.start_m));
    for (const auto& z : sc.wind) (void)z.Velocity();
    for (const auto& m : teleopsim::kModeNames) (void)sc.SpeedKmh(m.value);
  });
  return 0;
}
