#pragma once
// Shared by the libFuzzer targets (tests/fuzz/, docs/hardening.md): the loaders take a path,
// so each input is written to a file in a per-process directory under /dev/shm (tmpfs, no
// disk traffic), loaded, and judged:
//   - the loader returns a value, or throws teleopsim::InputError: fine (that is its contract);
//   - anything else escaping the loader (std::exception of another type, e.g. a yaml-cpp
//     conversion error) is a finding: the CLI would print it as an internal error with exit
//     code 1 instead of naming the file and field with exit code 2. We abort so libFuzzer
//     records the input;
//   - crashes, hangs, ASan/UBSan reports are findings by themselves.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <typeinfo>

#include "common/errors.h"

namespace teleopsim::fuzz {

// The per-process work directory, created on first use.
inline const std::string& WorkDir() {
  static const std::string dir = [] {
    const std::string d = "/dev/shm/teleopsim_fuzz_" + std::to_string(::getpid());
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline void WriteBytes(const std::string& path, const uint8_t* data, size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

// Runs `load`; aborts on any exception that is not an InputError.
template <class F>
void ExpectCleanLoad(F&& load) {
  try {
    load();
  } catch (const InputError&) {
    // The contract: one line naming the file and the field.
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz finding: %s escaped the loader: %s\n", typeid(e).name(), e.what());
    std::abort();
  }
}

}  // namespace teleopsim::fuzz
