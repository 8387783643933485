#pragma once
// The registration of the open-loop deployment laws (/deployment/law/kind besides the closed-loop kinds of
// controllers.hpp): the one list. A kind is its struct (law_kind.hpp says what it provides), its header in laws/ and
// its source in src/law_<kind>.cpp; adding one is a line here, its source in CMakeLists.txt and its row in the
// README (README "Adding an open-loop law"). The order is the order the choice lists, `dtes help` and the
// /deployment/law doc list the kinds in. Not a kind: DeploymentLaw::fixed_length (law.hpp), a held length with no
// JSON name.
#include <variant>

#include "dtes/deployment/laws/constant_then_brake.hpp"
#include "dtes/deployment/laws/table.hpp"
#include "dtes/deployment/laws/three_phase.hpp"

namespace dtes::deployment {

using OpenLoopLaw = std::variant<ConstantThenBrakeLaw, ThreePhaseLaw, TableLaw>;

}  // namespace dtes::deployment
