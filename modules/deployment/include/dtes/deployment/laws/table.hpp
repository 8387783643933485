#pragma once
// "kind": "table" (src/law_table.cpp): any exit-velocity profile, rows (t, l0') inline or from a CSV file, linear
// interpolation; t[0] = 0, strictly increasing times, l0' >= 0, last l0' = 0 (on station after the last knot). l0
// integrates the table exactly.
#include "dtes/deployment/law_kind.hpp"

namespace dtes::deployment {

struct TableLaw {
  static constexpr std::string_view kName = "table";
  double initial_length_m = 1;
  std::vector<double> time_s, exit_velocity_m_s;  // the rows (read from the file at parse time)

  static TableLaw parse(JsonObject& o, const LawContext& ctx);
  // Throws std::invalid_argument unless >= 2 rows, t[0] = 0, times increasing, l0' >= 0 ending at 0, l_init > 0.
  LawPhases phases() const;
};

}  // namespace dtes::deployment
