#pragma once
// The CLI's analyses, one descriptor per entry of dtes/cli/analysis_list.hpp. Each descriptor adapts one module's
// public functions (parse_settings, run, to_json, report section builders) to the mission, so parsing, running,
// JSON, the combined report, the findings table, sweep figures and the single-analysis commands all loop over the
// registry: a new analysis is one new file in src/analyses/ and one line in analysis_list.hpp (modules/cli/README.md,
// "Adding an analysis"). The command-line help's command lines, the figures' column and field names and the
// report's Warnings are read from the descriptors too.
#include <nlohmann/json.hpp>

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dtes/cli/mission.hpp"

namespace dtes::cli {

// An output file or directory a single-analysis command can write (`dtes deploy --csv FILE`).
struct OutputOption {
  std::string flag;        // "--csv"
  std::string value_name;  // "FILE"
  std::string help;        // one sentence for `dtes <command> --help`
  // Writes the output after every computation succeeded; InputError when there is nothing sensible to write.
  // Returns what it wrote, for the command's "wrote …" line (e.g. "x.csv (4001 rows of the time series)").
  std::function<std::string(const std::string& value, const Mission&, const Results&)> write;
};

// What a result column stands on and the limits it is judged against (AnalysisDescriptor::column_notes): the words
// and reference lines a study's figures of it carry beside the CSV's numbers.
struct ColumnNotes {
  std::string basis;         // one line under a figure's title ("intact system: solar-cycle Monte Carlo median (…)")
  std::string basis_detail;  // for the caption, after the basis ("atmosphere: …")
  std::vector<std::pair<double, std::string>> limits;  // in the column's unit, each with its name
  std::string limits_note;   // for the caption: what the limits are, where they come from
  bool operator==(const ColumnNotes&) const = default;
};

struct AnalysisDescriptor {
  Analysis id{};         // set by the registry, from analysis_list.hpp
  std::string name;     // set by the registry, from analysis_list.hpp: in --analyses/--only, the JSON results
                        // member and the sweep column prefix
  std::string section;  // the mission section it reads ("/deployment")
  std::string command;  // its own command (`dtes deploy`)
  std::string summary;  // one line for the command's help
  std::string usage;    // its line in `dtes --help`, after "COMMAND MISSION.json ": options, then a short summary
  std::vector<OutputOption> outputs;  // options of its command besides --json

  // Parsing. Analyses with `parse_before_common` are parsed first, because one of them may fix the deployed length
  // every other analysis uses (`deployed_length`); the rest are parsed with the common parts at hand.
  bool parse_before_common = false;
  std::function<void(Mission&, JsonObject& root)> parse;
  std::function<std::optional<DeployedLength>(const Mission&)> deployed_length;  // may be empty
  std::function<void(const Mission&)> validate;  // cross-section checks once everything is parsed; may be empty
  std::function<bool(const Mission&)> present;   // the mission describes this analysis

  // Running. `needs` lists the analyses whose results this one takes (for this mission); they run first, and are
  // reported only when asked for themselves.
  std::function<std::vector<Analysis>(const Mission&)> needs;
  std::function<void(const Mission&, const RunContext&, Results&)> run;  // ctx: threads, quiet (not physics)
  std::function<bool(const Results&)> has_result;
  // Compute only what is read (issue #24 item 1): restricts the mission's analysis to the outputs these members of
  // its result need (each the first member below the analysis's own object: "worst_case" for
  // "lifetime.worst_case.lifetime_days"; "" for the whole object), plus every output with a sweep column when
  // `columns`. No members and no columns: the analysis runs only as another's input. Empty: it always runs whole.
  std::function<void(Mission&, const std::vector<std::string>& members, bool columns)> request_outputs;

  // Output.
  std::function<nlohmann::json(const Results&)> to_json;
  std::function<void(report::Document&, const Mission&, const Results&)> report;
  std::function<void(report::Table&, const Mission&, const Results&)> findings;  // rows of the Findings table
  // The combined report's opening sections, before the mission summary and the Findings (the lifetime module's
  // Compliance verdicts, issue #12); may be empty.
  std::function<void(report::Document&, const Mission&, const Results&)> opening;
  std::vector<std::string> sweep_columns;  // CSV columns the trade-study report plots ("lifetime.lifetime_days")
  // The axis and legend names of its result columns ("orbit lifetime [days]") and of its section's fields commonly
  // swept ("/debris/lethal_ratio": "lethal ratio k_c") in figures and tables; a column or field not listed is named
  // from its key (sweep_column_label).
  std::vector<std::pair<std::string, std::string>> column_labels;
  // The notes of its headline sweep columns, from one point's mission alone (nothing run): the lifetime's basis and
  // disposal limits for the trade-study and dispersion figures of lifetime.lifetime_days; may be empty.
  std::function<std::vector<std::pair<std::string, ColumnNotes>>(const Mission&)> column_notes;
  // The report's Warnings about this analysis's results (code, sentence with the numbers, JSON path); may be empty.
  std::function<void(const Mission&, const Results&, std::vector<report::Warning>&)> warnings;
  bool in_sweep_by_default = true;         // false: runs in a sweep only when named (the stability maps)
};

// What a caller reads of the results: everything (`dtes lifetime`, `dtes report`: the default, the mission as
// parsed), or the named results — sweep columns ("lifetime.worst_case.lifetime_days") or JSON pointers
// ("/lifetime/compliance/0/verdict") — and, with `columns`, every numeric leaf a sweep CSV writes.
struct ResultRequest {
  std::vector<std::string> names;
  bool columns = false;
};
// Tells each analysis (AnalysisDescriptor::request_outputs) what of it is read; the mission then computes only that.
void request_outputs(Mission& m, const ResultRequest& q);
// The analysis a result name belongs to ("lifetime.x", "/lifetime/x/0"), and its first member below it ("x"; "" for
// the whole analysis); nullopt when the name names no analysis.
std::optional<std::pair<Analysis, std::string>> result_member(const std::string& name);

// Every analysis, in report order.
const std::vector<AnalysisDescriptor>& analysis_registry();
const AnalysisDescriptor& descriptor(Analysis a);
const AnalysisDescriptor* descriptor_by_name(const std::string& name);
// The analyses' names in registry order ("deployment, stability, …, survivability or lifetime"), for messages and
// help.
std::string analysis_names(const char* last_separator = " or ");

// For run(): an InputError "SOURCE: SECTION: missing (this analysis needs that section)" unless `present`.
void require_section(bool present, const Mission& m, const std::string& section);

// The descriptors, NAME_descriptor() for each analysis of dtes/cli/analysis_list.hpp, defined in src/analyses/. The
// registry sets each one's `id` and `name` from the list.
#define DTES_CLI_DESCRIPTOR(name, section_type, result_type) AnalysisDescriptor name##_descriptor();
DTES_CLI_ANALYSES(DTES_CLI_DESCRIPTOR)
#undef DTES_CLI_DESCRIPTOR

}  // namespace dtes::cli
