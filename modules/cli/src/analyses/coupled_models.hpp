#pragma once
// The mission's analyses as the coupling layer (modules/coupling) reads them.
#include "dtes/cli/mission.hpp"
#include "dtes/coupling/reentry_exposure.hpp"

namespace dtes::cli {

inline coupling::MissionModels coupled_models(const Mission& m) {
  return {m.common, m.debris ? &*m.debris : nullptr, m.survivability ? &*m.survivability : nullptr,
          m.lifetime ? &*m.lifetime : nullptr};
}

}  // namespace dtes::cli
