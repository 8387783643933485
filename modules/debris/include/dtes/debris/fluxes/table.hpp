#pragma once
// "kind": "table": a cumulative or per-bin flux table from a file (CSV, or a whitespace MASTER / ORDEM export) or
// inline in the mission, in its declared geometry (MODEL.md §8). Flat in altitude.
#include "dtes/debris/flux_kind.hpp"

namespace dtes::debris {

struct TableFlux {
  static constexpr std::string_view kName = "table";
  static constexpr std::string_view kSummary = "a file or inline";
  static constexpr std::array<std::string_view, 11> kKeys = {
      "source",          "geometry",    "quantity",        "file",        "inline",           "format",
      "diameter_unit",   "label",       "diameter_column", "flux_column", "upper_edge_column"};

  static std::vector<FluxSource> parse(JsonObject& o, const FluxContext& ctx);
};

}  // namespace dtes::debris
