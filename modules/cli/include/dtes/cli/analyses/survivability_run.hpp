#pragma once
// What the survivability analysis leaves in the mission's Results (src/analyses/survivability.cpp).
#include "dtes/survivability/survivability.hpp"

namespace dtes::cli {

// The survivability result with the settings it ran with: the mission's section with q and the large-particle rate
// filled from the debris result when the section does not give them, and the exposure until re-entry from the
// lifetime result. The report section and the lifetime's Warnings read those settings.
struct SurvivabilityRun : survivability::Result {
  survivability::Settings settings;  // as run
};

}  // namespace dtes::cli
