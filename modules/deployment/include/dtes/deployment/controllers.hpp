#pragma once
// The registration of the closed-loop deployment laws (/deployment/law/kind besides the open-loop kinds of law.hpp):
// the one list. A kind is its struct (controller.hpp says what it provides), its header in controllers/ and its reel
// in src/reel_<kind>.cpp; adding one is a line here, its source in CMakeLists.txt and its row in the README (README
// "Adding a closed-loop law").
#include <variant>

#include "dtes/deployment/controllers/length_rate_control.hpp"
#include "dtes/deployment/controllers/passive_deployer.hpp"
#include "dtes/deployment/controllers/reference_tracking.hpp"
#include "dtes/deployment/controllers/tension_control.hpp"

namespace dtes::deployment {

using ControllerLaw = std::variant<TensionControlLaw, LengthRateControlLaw, PassiveDeployerLaw, ReferenceTrackingLaw>;

}  // namespace dtes::deployment
