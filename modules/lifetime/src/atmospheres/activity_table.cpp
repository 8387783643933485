// "kind": "activity_table" (atmospheres/activity_table.hpp).
#include "dtes/lifetime/atmospheres/activity_table.hpp"

#include <fmt/format.h>

#include "dtes/json_reader.hpp"
#include "../settings_doc.hpp"

namespace dtes::lifetime {

ActivityTableSpec ActivityTableSpec::parse(JsonObject& a, const AtmosphereContext&) {
  std::vector<std::string> levels;
  for (int l = 0; l < kActivityLevels; ++l) levels.emplace_back(level_name(static_cast<ActivityLevel>(l)));
  const std::string chosen = a.choice("level", levels, doc::level);
  ActivityTableSpec spec;
  spec.level = static_cast<ActivityLevel>(std::find(levels.begin(), levels.end(), chosen) - levels.begin());
  return spec;
}

std::unique_ptr<Atmosphere> ActivityTableSpec::make(const AtmosphereTables& tables) const {
  return std::make_unique<BandedAtmosphere>(
      tables.activity[static_cast<int>(level)],
      fmt::format("density-by-activity table (CIRA-2012-style, provenance unconfirmed), {} activity (F10.7 ≈ {:g})",
                  level_label(level), level_f107_sfu(level)));
}

std::optional<ActivityTableSpec> ActivityTableSpec::long_term() const {
  if (level != ActivityLevel::high_short_term) return std::nullopt;
  ActivityTableSpec l;
  l.level = ActivityLevel::high_long_term;
  return l;
}

std::optional<std::string> ActivityTableSpec::long_term_basis() const {
  return fmt::format("{} activity (activity table, F10.7 ≈ {:g} sfu), long-term", level_label(level),
                     level_f107_sfu(level));
}

}  // namespace dtes::lifetime
