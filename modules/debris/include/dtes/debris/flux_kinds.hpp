#pragma once
// The registration of the flux models (/debris/flux/kind, /debris/environment/alternative/kind): the one list. A kind
// is its struct (flux_kind.hpp says what it provides), its header in fluxes/ and its source in src/fluxes/; adding
// one is a line here, its source in CMakeLists.txt and its row in the README (README "Adding a flux model").
// The order is the order the schema, `dtes help` and the error messages list the kinds in.
#include <variant>

#include "dtes/debris/fluxes/grun.hpp"
#include "dtes/debris/fluxes/kessler.hpp"
#include "dtes/debris/fluxes/master.hpp"
#include "dtes/debris/fluxes/table.hpp"

namespace dtes::debris {

using FluxModel = std::variant<TableFlux, KesslerFlux, GrunFlux, MasterFlux>;

}  // namespace dtes::debris
