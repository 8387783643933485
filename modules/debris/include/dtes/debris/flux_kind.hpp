#pragma once
// What every flux model of /debris/flux provides (issue #23 item 3): one struct per kind with its own parameters, its
// header in fluxes/ and its source in src/fluxes/, listed once in flux_kinds.hpp (the variant FluxModel). Every
// FluxSource carries the spec it was made by (FluxSource::model), so a kind and its parameters cannot disagree; the
// shared code (src/flux_kinds.cpp, altitude.cpp, the report, the output, the CLI) reaches a kind only through
// std::visit and these members.
//
// Required:
//   static constexpr std::string_view kName;                  the JSON "kind"
//   static constexpr std::string_view kSummary;               what it is, for the meaning of "kind" in the schema
//   static constexpr std::array<std::string_view, N> kKeys;   the keys it reads besides "kind" (another kind's key is
//                                                             an error naming the kinds that take it)
//   static std::vector<FluxSource> parse(JsonObject& o, const FluxContext& ctx);
//       its keys with their bounds and its files (read here: run() does no I/O), and what it makes: the flux
//       source(s), each tabulated as a CumulativeFlux in its declared geometry with `model` set to the spec (one
//       per picked column for a spectrum). The shared code sets json_path and applies /debris/flux_scale.
// Optional (the default in brackets; src/flux_kinds.cpp):
//   static constexpr bool kAnalytic                 its table is generated from a model: the report lists it and
//                                                   `--flux-out` writes it [false: a table read from the mission]
//   void retabulate(FluxSource& src, double altitude_km) const
//                                                   its table (and geometry factor) at another altitude, from the
//                                                   spec's inputs (survival until re-entry) [flat in altitude]
//   static std::vector<FluxSource> standard_model(const FluxContext& ctx, const std::string& json_path)
//                                                   it is one of the standard models, at the mission's conditions
//                                                   (standard_model_settings: the row beside a mission's own
//                                                   tables) [not a standard model]
#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace dtes {
class JsonObject;  // dtes/json_reader.hpp
struct Common;     // dtes/mission_common.hpp
}  // namespace dtes

namespace dtes::debris {

struct FluxSource;  // model.hpp

// What a kind's parser may read besides its keys: the mission's orbit and bodies, and the /debris section's
// altitude and extrapolation rule; warnings (a model used past its fit) go to `warnings`.
struct FluxContext {
  const Common& common;
  double altitude_km = 0;           // /debris/altitude_km, or the orbit-averaged height
  const std::string& altitude_source;  // its JSON path, or how it was found
  bool allow_extrapolation = false;    // /debris/allow_extrapolation
  std::vector<std::string>& warnings;
};

// The log-spaced diameters an analytic model is tabulated at (tabulate(), flux.hpp), from its keys
// table_min_diameter_m, table_max_diameter_m and points_per_decade (detail::parse_grid); kept in the spec so the
// model can be re-tabulated at another altitude on the same grid.
struct TabulationGrid {
  double min_diameter_m = 0, max_diameter_m = 0;
  int points_per_decade = 0;
};

}  // namespace dtes::debris
