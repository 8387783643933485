#pragma once
// The registration of the atmosphere kinds (/lifetime/atmosphere/kind): the one list. A kind is its struct
// (atmosphere_kind.hpp says what it provides), its header in atmospheres/ and its source in src/atmospheres/; adding
// one is a line here, its sources in CMakeLists.txt and its row in the README (README "Adding an atmosphere").
// The order is the order `dtes help` and the error messages list the kinds in.
#include <variant>

#include "dtes/lifetime/atmospheres/activity_table.hpp"
#include "dtes/lifetime/atmospheres/exponential.hpp"
#include "dtes/lifetime/atmospheres/f107.hpp"
#include "dtes/lifetime/atmospheres/harris_priester.hpp"
#include "dtes/lifetime/atmospheres/nrlmsise00.hpp"
#include "dtes/lifetime/atmospheres/vallado.hpp"

namespace dtes::lifetime {

using AtmosphereModel =
    std::variant<ActivityTableSpec, ValladoSpec, HarrisPriesterSpec, F107Spec, ExponentialSpec, Nrlmsise00Spec>;

}  // namespace dtes::lifetime
