// libsumo backend: SUMO in this process (backend.h).
#include <libsumo/libsumo.h>

#include "src/sumo/backend.h"

#define BACKEND_CLASS LibsumoBackend
#define BACKEND_NAME "libsumo"
#define BACKEND_EXTRA \
  void Load(const std::vector<std::string>& args) override { api::Simulation::load(args); }
#include "src/sumo/backend_impl.inc"

namespace teleopsim::sumo {
std::unique_ptr<Backend> MakeLibsumoBackend() { return std::make_unique<LibsumoBackend>(); }
}  // namespace teleopsim::sumo
