// libtraci backend: a separate sumo / sumo-gui process over TraCI (backend.h). Used for the
// optional live view (SumoBridge::Config::gui); same calls as the libsumo backend.
#include <libsumo/libtraci.h>

#include "src/sumo/backend.h"

#define BACKEND_CLASS LibtraciBackend
#define BACKEND_NAME "libtraci"
#define BACKEND_EXTRA                                                           \
  explicit LibtraciBackend(std::string binary) : binary_(std::move(binary)) {}  \
  void Load(const std::vector<std::string>& args) override {                    \
    std::vector<std::string> cmd = {binary_};                                   \
    cmd.insert(cmd.end(), args.begin(), args.end());                            \
    api::Simulation::start(cmd, -1, 10); /* 10 connection retries, 1 s apart */ \
  }                                                                             \
                                                                                \
 private:                                                                       \
  std::string binary_;
#include "src/sumo/backend_impl.inc"

namespace teleopsim::sumo {
std::unique_ptr<Backend> MakeLibtraciBackend(const std::string& binary) {
  return std::make_unique<LibtraciBackend>(binary);
}
}  // namespace teleopsim::sumo
