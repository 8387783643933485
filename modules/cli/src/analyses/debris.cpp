// Registry entry for the debris module: cut rate per strand from the mission's flux sources.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <memory>

#include "dtes/cli/registry.hpp"
#include "dtes/cli/schema_help.hpp"
#include "dtes/io.hpp"
#include "dtes/survivability/closed_forms.hpp"

namespace dtes::cli {

using report::num;

namespace {
// A debris altitude further than this from the orbit's height is a different flux environment (Kessler's flux
// changes by tens of percent per 50 km near 800 km).
constexpr double kDebrisAltitudeToleranceKm = 10;

// File-name-safe first word of a description ("Kessler model: h = ..." -> "kessler").
std::string slug(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (std::isalnum(static_cast<unsigned char>(c))) out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else if (!out.empty()) break;
  }
  return out.empty() ? "table" : out;
}

// One CSV per table an analytic model generated, for inspection (and re-import as a user table).
std::string write_flux_tables(const std::string& dir, const Mission&, const Results& r) {
  if (r.debris->generated_tables.empty())
    throw InputError(fmt::format("--flux-out {}: this mission's flux sources are all tables it reads (no analytic model "
                                 "generated one), so there is nothing to write", dir));
  // All the tables land or none (issue #28): each is written aside first, then all are moved in. The first table
  // creates the directory and its missing parents (io::PendingFile); when a table cannot be written the files go in
  // reverse order, so the first one, last, removes the directories it created.
  std::vector<std::unique_ptr<io::PendingFile>> files;
  try {
    for (std::size_t i = 0; i < r.debris->generated_tables.size(); ++i) {
      const auto& t = r.debris->generated_tables[i];
      files.push_back(std::make_unique<io::PendingFile>(
          std::filesystem::path(dir) / fmt::format("flux_{}_{}.csv", i, slug(t.model)), debris::generated_table_csv(t)));
    }
    for (auto& f : files) f->commit();
  } catch (...) {
    while (!files.empty()) files.pop_back();
    throw;
  }
  const auto n = r.debris->generated_tables.size();
  return fmt::format("{} flux table{} into {}", n, n == 1 ? "" : "s", dir);
}
// A rate from the mission's own tables (the paper's reconstructed Fig. 2 flux) beside the standard models at the same
// conditions, with the knots that rate needs for the survivability target (both survivability models).
void add_standard_model_row(report::Table& t, const Mission& m, const Results& r) {
  const auto& s = *m.debris;
  const bool all_standard = std::all_of(s.sources.begin(), s.sources.end(), debris::is_standard_model);
  if (all_standard) return;
  debris::Result std_r;
  try {
    std_r = debris::run(debris::standard_model_settings(s, m.common), m.common);
  } catch (const InputError& e) {  // e.g. an altitude outside the Kessler range: say so instead of a number
    t.rows.push_back({"cuts per strand per day, standard models (Kessler + Grün)", "not computed", e.what()});
    return;
  }
  const double q = std_r.cuts_per_strand_per_day;
  std::string knots;
  if (m.survivability && !m.survivability->until_reentry) {  // until re-entry: no fixed mission to size the knots for
    const auto& sv = *m.survivability;
    const int strands = m.common.tether.strands;
    // Sized as the mission's own knots are (survivability.cpp), with the common cause from these models: knot hits
    // ℓ_k·q/L per knot and pair cuts by particles ≥ the strand separation (or the mission's given rates).
    const double T = sv.mission_days;
    const double per_knot = sv.knot_length_m * q / sv.length_m * T;
    const double pair_per_day = sv.large_particle_cuts_per_day.value_or(std_r.pair_cuts_per_day);
    const double events = (sv.common_cause_per_day + pair_per_day) * T;
    const auto paper = survivability::paper_knot_sizing(q * sv.period_days, T / sv.period_days, strands, sv.target,
                                                        events, per_knot).knots_for_target;
    const auto acc =
        survivability::accumulating_knot_sizing(q * T, strands, sv.target, events, per_knot).knots_for_target;
    auto n = [](const std::optional<long long>& k) { return k ? fmt::format("{}", *k) : std::string("none reach it"); };
    knots = fmt::format("; knots for {} % survival over {} days (with these models' knot hits and pair cuts): "
                        "accumulating-cut model {}, per-period model {}",
                        num(100 * sv.target, 3), num(T, 4), n(acc), n(paper));
  }
  const double ratio = q > 0 ? r.debris->cuts_per_strand_per_day / q : 0;
  t.rows.push_back({"cuts per strand per day, standard models (Kessler + Grün)",
                    fmt::format("{}{} (the mission's flux gives {} × this)", num(q, 3), knots, num(ratio, 3)),
                    fmt::format("Kessler {} at F10.7 = {} sfu + Grün 1985, {} km, same tether and cut rule; "
                                "per-source geometry factors (MODEL.md section 8)",
                                num(debris::kStandardModelYear, 4), num(debris::kStandardModelF107_sfu, 3),
                                num(s.altitude_km, 4))});
}
}  // namespace

AnalysisDescriptor debris_descriptor() {
  AnalysisDescriptor d;
  d.section = "/debris";
  d.command = "debris";
  d.summary = "Debris and meteoroid cuts per strand per day, from the mission's flux tables or analytic models.";
  d.usage = "[--json] [--flux-out DIR]  cut rate per strand; --flux-out writes generated flux tables";
  d.column_labels = {{"debris.cuts_per_day", "cuts per strand per day"}, {"/debris/lethal_ratio", "lethal ratio k_c"}};
  d.warnings = [](const Mission& m, const Results& r, std::vector<report::Warning>& w) {
    if (!r.debris) return;
    for (const auto& text : r.debris->warnings) w.push_back({"debris_model_outside_fit", text, "/debris/flux"});
    if (m.debris && m.debris->altitude_source == "/debris/altitude_km") {
      const double orbit_km = m.common.orbit.altitude_m() / 1e3;
      if (std::abs(m.debris->altitude_km - orbit_km) > kDebrisAltitudeToleranceKm)
        w.push_back({"debris_altitude_differs",
                     fmt::format("the debris flux is taken at {} km but the orbit is at {} km",
                                 num(m.debris->altitude_km, 4), num(orbit_km, 4)),
                     "/debris/altitude_km"});
    }
  };
  d.outputs.push_back({"--flux-out", "DIR",
                       "Write the flux tables the analytic models generated to DIR, one CSV each "
                       "(an error when every source is a table the mission reads).",
                       write_flux_tables});
  d.parse = [](Mission& m, JsonObject& root) {
    if (auto s = root.optional_object("debris", section_doc("debris"))) m.debris = debris::parse_settings(*s, m.common);
  };
  // A size range outside a table without allow_extrapolation is found by the cut rate itself: computed here once
  // (it is cheap), so that validate names the table as the run would.
  d.validate = [](const Mission& m) {
    if (m.debris)
      debris::cuts_per_strand_per_day(m.debris->sources, m.debris->rule, m.common.tether.diameter_m,
                                      m.common.deployed_length_m);
  };
  d.present = [](const Mission& m) { return m.debris.has_value(); };
  d.needs = [](const Mission&) { return std::vector<Analysis>{}; };
  d.run = [](const Mission& m, const RunContext&, Results& r) {
    require_section(m.debris.has_value(), m, "/debris");
    r.debris = debris::run(*m.debris, m.common);
  };
  d.has_result = [](const Results& r) { return r.debris.has_value(); };
  d.to_json = [](const Results& r) { return debris::to_json(*r.debris); };
  d.report = [](report::Document& doc, const Mission& m, const Results& r) {
    debris::add_report_section(doc, m.common, *m.debris, *r.debris);
  };
  d.findings = [](report::Table& t, const Mission& m, const Results& r) {
    const auto& dr = *r.debris;
    t.rows.push_back({"cuts per strand per day", fmt::format("{} (band {}–{})", num(dr.cuts_per_strand_per_day, 3),
                                                             num(dr.band_low_cuts_per_day, 3),
                                                             num(dr.band_high_cuts_per_day, 3)),
                      fmt::format("lethal diameter {} mm; see Debris", num(dr.lethal_diameter_m * 1e3, 3))});
    add_standard_model_row(t, m, r);
  };
  d.sweep_columns = {"debris.cuts_per_day"};
  return d;
}

}  // namespace dtes::cli
