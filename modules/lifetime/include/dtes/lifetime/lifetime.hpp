#pragma once
// The lifetime module: how long the tethered system stays in orbit, for each tether length, under a stated
// atmosphere and solar activity (MODEL.md §10). Interface as modules/README.md: the model and run() are in
// model.hpp; this header adds what reads and writes JSON and the report section.
#include <nlohmann/json.hpp>

#include <optional>
#include <string>

#include "dtes/json_reader.hpp"
#include "dtes/lifetime/model.hpp"
#include "dtes/mission_common.hpp"
#include "dtes/report.hpp"

namespace dtes::lifetime {

// The mission's /lifetime object. Takes the shipped atmosphere tables and any space-weather file now (each read once
// per process and shared, see shipped_atmosphere_tables); checks that every tether length's initial extent and the
// re-entry altitude lie in the atmosphere's valid range, and that every length feels some drag.
// `mission_days`: the mission's duration given elsewhere (/survivability/mission_days, else /debris/mission_days,
// with its JSON path): the end of the mission defaults to the epoch + that when /lifetime gives neither
// end_of_mission_utc nor mission_duration_days (issue #22 item 5).
struct MissionDays {
  double days = 0;
  std::string path;
};
Settings parse_settings(JsonObject& section, const Common& common,
                        const std::optional<MissionDays>& mission_days = std::nullopt);

// {"lifetime_days", "tether_length_m", "atmosphere", "by_length": [{"length_m","lifetime_days"}], "bands": [...],
//  "paper_comparison": [...], "monte_carlo": {...} | null, "history": {...}} (modules/lifetime/README.md).
// Members run() did not compute (Result::computed) are left out, not written empty.
nlohmann::json to_json(const Result& r);

// The outputs (Settings::outputs) that reading these members of the result needs (outputs.cpp): each a top-level
// member of to_json's object ("worst_case", "compliance", "severed" …); "" (the whole result) or a member it does not
// have asks for everything. The one place that says which output a result name needs (issue #24 item 1).
Outputs outputs_for(const std::vector<std::string>& members);
// The outputs whose members have sweep CSV columns (numeric leaves outside arrays).
Outputs column_outputs();

void add_report_section(report::Document& doc, const Common& common, const Settings& s, const Result& r);
// The report's opening "Compliance" section (report_compliance.cpp): every verdict, intact and severed, with its
// basis. Adds nothing when the result has no compliance entries.
void add_compliance_section(report::Document& doc, const Result& r);

}  // namespace dtes::lifetime
