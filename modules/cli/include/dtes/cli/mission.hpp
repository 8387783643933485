#pragma once
// The mission description, parsed and validated once at the edge (schema "dtes-mission/1"), and the analyses the
// CLI, the combined report and sweeps run on it. This is the one place where JSON sections map to module Settings.
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "dtes/cli/analysis_list.hpp"
#include "dtes/mission_common.hpp"
#include "dtes/report.hpp"
#include "dtes/run_context.hpp"

namespace dtes::cli {

struct Mission {
  std::string source;         // file name (for messages)
  nlohmann::json document;    // after --set overrides
  Common common;
  // Per analysis of dtes/cli/analysis_list.hpp, its section as parsed (m.deployment: std::optional of the
  // deployment module's Settings; m.stability: whether the mission has /deployment/stability).
#define DTES_CLI_MISSION_MEMBER(name, section_type, result_type) section_type name{};
  DTES_CLI_ANALYSES(DTES_CLI_MISSION_MEMBER)
#undef DTES_CLI_MISSION_MEMBER
  // Under an ErrorCollector (dtes validate): sections not checked because an error in a part they read came first.
  std::vector<std::string> unchecked_sections;
};

// Parse + validate. Throws InputError naming the JSON path (prefixed with the source name).
Mission parse_mission(nlohmann::json document, const std::string& source, const std::string& mission_dir);
// `overrides` are --set PTR=VALUE strings; an error about a field one of them set (or below it) names that --set,
// not the mission file: "--set /tether/diameter_m=-1: /tether/diameter_m: expected a number > 0, got -1".
Mission load_mission(const std::string& file, const std::vector<std::string>& overrides);
// What `dtes validate` prints: every error it finds (the first of each independent part: orbit, each body, tether,
// each analysis section, the cross-section checks), each blamed like load_mission's, and the sections it could not
// check because of them. `mission` is set when there is no error.
struct MissionCheck {
  std::vector<InputError> errors;
  std::vector<std::string> unchecked_sections;
  std::optional<Mission> mission;
};
MissionCheck check_mission(const std::string& file, const std::vector<std::string>& overrides);
// The error `e` of a mission read from `file` with `overrides` applied, blamed on the last --set that wrote the
// field it names (or a parent of it, or an object it created on its way: a field the file does not have); `e`
// unchanged when no --set did.
InputError blame_overrides(const InputError& e, const std::string& file, const std::vector<std::string>& overrides);
// The index in `overrides` of that --set, or none.
std::optional<std::size_t> blamed_override(const InputError& e, const std::string& file,
                                           const std::vector<std::string>& overrides);

// One enumerator per analysis, in report order (dtes/cli/analysis_list.hpp).
#define DTES_CLI_ENUMERATOR(name, section_type, result_type) name,
enum class Analysis { DTES_CLI_ANALYSES(DTES_CLI_ENUMERATOR) };
#undef DTES_CLI_ENUMERATOR
const char* name_of(Analysis a);
std::optional<Analysis> analysis_from_name(const std::string& name);

struct Results {
  // Per analysis of dtes/cli/analysis_list.hpp, its result when it ran (r.lifetime: std::optional of the lifetime
  // module's Result; r.survivability also holds the settings it ran with).
#define DTES_CLI_RESULT_MEMBER(name, section_type, result_type) std::optional<result_type> name;
  DTES_CLI_ANALYSES(DTES_CLI_RESULT_MEMBER)
#undef DTES_CLI_RESULT_MEMBER
  std::vector<Analysis> supporting;  // ran only as another analysis's input (debris for survivability): not reported
};

// Which analyses the mission describes (sections present), in report order.
std::vector<Analysis> available_analyses(const Mission& m);
// Runs the requested analyses; an analysis whose section is missing is an InputError naming the section.
// `ctx` says how (threads, quiet): the results never depend on it.
Results run_analyses(const Mission& m, const std::vector<Analysis>& which, const RunContext& ctx = {});

// {"schema", "mission", "<analysis>": {...}} for every analysis run.
nlohmann::json results_json(const Mission& m, const Results& r);
// The combined report: summary, findings, one section per analysis, assumptions. `combined` false gives only the
// analyses' own sections (the text a single-analysis command prints).
report::Document mission_report(const Mission& m, const Results& r, bool combined = true);
// What the reader must see first (slack while stable, a mission longer than the orbit lasts, a model outside its
// fit, ...): the report's Warnings section and the JSON's `warnings` (src/warnings.cpp).
std::vector<report::Warning> mission_warnings(const Mission& m, const Results& r);

}  // namespace dtes::cli
