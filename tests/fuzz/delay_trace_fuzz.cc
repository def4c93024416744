// libFuzzer target: the delay trace parser teleop::LoadDelayTrace (teleop/delay.cc). A trace
// it accepts is also replayed by TraceDelay (looping and holding) at a few send times: the
// parser's validation must guarantee a trace the replay can use (no overflow in the period
// or the modulo, delays >= 0).
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "teleop/delay.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = teleopsim::fuzz::WorkDir() + "/trace.csv";
  teleopsim::fuzz::WriteBytes(path, data, size);
  teleopsim::fuzz::ExpectCleanLoad([&] {
    const auto points = teleopsim::teleop::LoadDelayTrace(path);
    for (bool loop : {true, false}) {
      teleopsim::teleop::TraceDelay d(points, loop);
      for (teleopsim::SimTime t : {teleopsim::SimTime{0}, teleopsim::SimTime{33'333}, d.Period(),
                                   d.Period() + 1, teleopsim::SimTime{3'600'000'000}}) {
        if (d.Sample(t) < 0) {
          std::fprintf(stderr, "fuzz finding: negative replayed delay at t = %lld us\n",
                       static_cast<long long>(t));
          std::abort();
        }
      }
    }
  });
  return 0;
}
