#include "assemble/backend.h"

#include <array>

#include "assemble/hardware_rig.h"
#include "common/errors.h"

namespace blaberus::assemble {

const Backend& backend_for(const dsl::LoadedScenario& loaded) {
  static const std::array<Backend, 3> backends{kinematic_backend(), bullet_backend(), hardware_backend()};
  const dsl::BackendKind kind = loaded.scenario.backend;
  for (const auto& b : backends)
    if (b.kind == kind) return b;
  throw InputError(dsl::source_of(loaded, "backend"), "backend",
                   "the " + std::string(dsl::enum_name(kind)) + " backend is not built yet; this engine runs on kinematic or bullet",
                   "backend: bullet");
}

}  // namespace blaberus::assemble
