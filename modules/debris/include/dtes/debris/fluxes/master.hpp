#pragma once
// "kind": "master": an ESA MASTER-8 size spectrum (*.dia, master.hpp reads it; MODEL.md §16), its sources picked by
// header name, each a flux source of its own, with the companion 1-σ file (.sigm) if asked for. Flat in altitude
// (the spectrum is MASTER's at the altitude it was run for).
#include "dtes/debris/flux_kind.hpp"

namespace dtes::debris {

struct MasterFlux {
  static constexpr std::string_view kName = "master";
  static constexpr std::string_view kSummary = "an ESA MASTER-8 .dia spectrum";
  static constexpr std::array<std::string_view, 8> kKeys = {
      "file", "geometry", "quantity", "sources", "meteoroid_sources", "label", "uncertainty", "sigma_file"};

  static std::vector<FluxSource> parse(JsonObject& o, const FluxContext& ctx);
};

}  // namespace dtes::debris
