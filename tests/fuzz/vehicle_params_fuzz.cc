// libFuzzer target: the vehicle parameter loader vehicle::LoadVehicleParams (vehicle/params.cc):
// YAML syntax, unknown and missing keys, types, ranges and the tyre/table shapes. It either
// returns a validated VehicleParams or throws InputError (tests/fuzz/fuzz_util.h).
#include <cstdint>

#include "tests/fuzz/fuzz_util.h"
#include "vehicle/params.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = teleopsim::fuzz::WorkDir() + "/params.yaml";
  teleopsim::fuzz::WriteBytes(path, data, size);
  teleopsim::fuzz::ExpectCleanLoad([&] { (void)teleopsim::vehicle::LoadVehicleParams(path); });
  return 0;
}
