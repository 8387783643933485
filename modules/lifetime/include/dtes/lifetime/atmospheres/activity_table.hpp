#pragma once
// "kind": "activity_table": the density-by-activity table at one solar-activity level (MODEL.md §10).
#include "dtes/lifetime/atmosphere_kind.hpp"

namespace dtes::lifetime {

struct ActivityTableSpec {
  static constexpr std::string_view kName = "activity_table";
  static constexpr std::array<std::string_view, 1> kKeys = {"level"};
  ActivityLevel level = ActivityLevel::moderate;

  static ActivityTableSpec parse(JsonObject& a, const AtmosphereContext& ctx);
  std::unique_ptr<Atmosphere> make(const AtmosphereTables& tables) const;
  // The high short-term level is a short-term extreme: the headline's long-term decay uses the high long-term one.
  std::optional<ActivityTableSpec> long_term() const;
  std::optional<std::string> long_term_basis() const;
};

}  // namespace dtes::lifetime
