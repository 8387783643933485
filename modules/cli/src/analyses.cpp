// Runs the analyses a mission describes, wires their inputs across modules, and assembles the combined report.
#include <fmt/format.h>

#include <cmath>
#include <map>

#include "dtes/cli/mission.hpp"
#include "dtes/constants.hpp"
#include "dtes/error.hpp"

namespace dtes::cli {

using report::num;

const char* name_of(Analysis a) {
  switch (a) {
    case Analysis::deployment: return "deployment";
    case Analysis::stability: return "stability";
    case Analysis::debris: return "debris";
    case Analysis::survivability: return "survivability";
    case Analysis::lifetime: return "lifetime";
  }
  return "?";
}

std::optional<Analysis> analysis_from_name(const std::string& name) {
  for (Analysis a : {Analysis::deployment, Analysis::stability, Analysis::debris, Analysis::survivability,
                     Analysis::lifetime})
    if (name == name_of(a)) return a;
  return std::nullopt;
}

std::vector<Analysis> available_analyses(const Mission& m) {
  std::vector<Analysis> out;
  if (m.deployment) out.push_back(Analysis::deployment);
  if (m.stability) out.push_back(Analysis::stability);
  if (m.debris) out.push_back(Analysis::debris);
  if (m.survivability) out.push_back(Analysis::survivability);
  if (m.lifetime) out.push_back(Analysis::lifetime);
  return out;
}

namespace {

bool wants(const std::vector<Analysis>& which, Analysis a) {
  return std::find(which.begin(), which.end(), a) != which.end();
}

void require_section(bool present, const Mission& m, const char* path) {
  if (!present) throw InputError(fmt::format("{}: {}: missing (this analysis needs that section)", m.source, path));
}

// The survivability settings as run: q from the mission, else from the debris module's cut rate.
survivability::Settings survivability_inputs(const Mission& m, const std::optional<debris::Result>& debris_result) {
  survivability::Settings s = *m.survivability;
  if (!s.cuts_per_strand_per_day) {
    if (!debris_result) throw std::logic_error("survivability needs the debris result");
    s.cuts_per_strand_per_day = debris_result->cuts_per_strand_per_day;
    std::string models;
    for (const auto& src : debris_result->sources) models += (models.empty() ? "" : " + ") + src.label;
    s.q_source = fmt::format("debris module: {} cuts per strand per day ({})",
                             num(debris_result->cuts_per_strand_per_day, 4), models);
  }
  return s;
}

}  // namespace

Results run_analyses(const Mission& m, const std::vector<Analysis>& which) {
  Results r;
  if (wants(which, Analysis::deployment)) {
    require_section(m.deployment.has_value(), m, "/deployment");
    r.deployment = deployment::run(*m.deployment, m.common);
  }
  if (wants(which, Analysis::stability)) {
    require_section(m.deployment.has_value(), m, "/deployment");
    r.stability = deployment::run_stability(*m.deployment, m.common);
  }
  const bool survivability_needs_debris =
      wants(which, Analysis::survivability) && m.survivability && !m.survivability->cuts_per_strand_per_day;
  if (wants(which, Analysis::debris) || survivability_needs_debris) {
    require_section(m.debris.has_value(), m, "/debris");
    r.debris = debris::run(*m.debris, m.common);
  }
  if (wants(which, Analysis::survivability)) {
    require_section(m.survivability.has_value(), m, "/survivability");
    r.survivability_settings = survivability_inputs(m, r.debris);
    r.survivability = survivability::run(*r.survivability_settings, m.common);
  }
  if (wants(which, Analysis::lifetime)) {
    require_section(m.lifetime.has_value(), m, "/lifetime");
    r.lifetime = lifetime::run(*m.lifetime, m.common);
  }
  // Debris computed only to feed survivability is not reported as its own analysis.
  if (survivability_needs_debris && !wants(which, Analysis::debris)) r.debris_for_survivability_only = true;
  return r;
}

nlohmann::json results_json(const Mission& m, const Results& r) {
  nlohmann::json j = {{"schema", "dtes-results/1"}, {"mission", m.common.name}};
  if (r.deployment) j["deployment"] = deployment::to_json(*r.deployment);
  if (r.stability) j["stability"] = deployment::to_json(*r.stability);
  if (r.debris && !r.debris_for_survivability_only) j["debris"] = debris::to_json(*r.debris);
  if (r.survivability) j["survivability"] = survivability::to_json(*r.survivability);
  if (r.lifetime) j["lifetime"] = lifetime::to_json(*r.lifetime);
  return j;
}

namespace {

void summary_section(report::Document& doc, const Mission& m) {
  const Common& c = m.common;
  auto& s = doc.add_section("Mission summary");
  const double tether_mass_kg = c.tether.density_kg_m3 * c.tether.area_m2() * c.deployed_length_m * c.tether.strands;
  report::Table t;
  t.caption = "Mission description (" + m.source + ")";
  t.header = {"quantity", "value", "source"};
  t.rows = {
      {"reference orbit", fmt::format("R = {} m ({} km altitude), ω = {} rad/s{}", num(c.orbit.radius_m, 8),
                                      num(c.orbit.altitude_m() / 1e3, 4), num(c.orbit.rate_rad_s, 5),
                                      c.orbit.rate_from_mu ? " (from μ)" : ""), "/orbit"},
      {"inclination", num(c.orbit.inclination_deg, 4) + " deg", "/orbit/inclination_deg"},
      {"main satellite", fmt::format("{} kg, drag area {} m², Cd {}", num(c.main.mass_kg), num(c.main.drag_area_m2),
                                     num(c.main.drag_coefficient)), "/bodies/main"},
      {"subsatellite", fmt::format("{} kg, drag area {} m², Cd {}", num(c.sub.mass_kg), num(c.sub.drag_area_m2),
                                   num(c.sub.drag_coefficient)), "/bodies/sub"},
      {"tether", fmt::format("{} × φ {} mm, {} knots", c.tether.strands, num(c.tether.diameter_m * 1e3),
                             c.tether.knots), "/tether"},
      {"deployed length", num(c.deployed_length_m, 6) + " m", c.deployed_length_source},
      {"tether material", fmt::format("E = {} Pa, c = {} Pa·s, ρ = {} kg/m³, breaking stress {} Pa "
                                      "({} N per strand)", num(c.tether.youngs_modulus_Pa, 3),
                                      num(c.tether.damping_Pa_s, 3), num(c.tether.density_kg_m3),
                                      num(c.tether.breaking_stress_Pa, 3), num(c.tether.breaking_load_N(), 3)),
       "/tether"},
      {"tether mass", fmt::format("{} kg ({} % of the system)", num(tether_mass_kg, 3),
                                  num(100 * tether_mass_kg / c.total_mass_kg(), 3)), "derived"},
  };
  s.table(std::move(t));
}

void findings_section(report::Document& doc, const Mission& m, const Results& r) {
  auto& s = doc.add_section("Findings");
  report::Table t;
  t.caption = "The numbers to read first; each names the model it comes from (details in the sections below)";
  t.header = {"finding", "value", "model / assumptions"};
  if (r.deployment) {
    const auto& d = *r.deployment;
    t.rows.push_back({"deployment time", fmt::format("{} s ({} h); brake starts at {} s", num(d.t_deploy_end_s, 6),
                                                     num(d.t_deploy_end_s / 3600, 3), num(d.t_decel_start_s, 6)),
                      "deployment law: " + m.deployment->law.kind});
    const std::string margin =
        d.max_tension_N > 0 ? fmt::format("margin × {}", num(d.breaking_load_N / d.max_tension_N, 3)) : "never taut";
    t.rows.push_back({"maximum tension", fmt::format("{} N at t = {} s; breaking load {} N per strand ({})",
                                                     num(d.max_tension_N, 3), num(d.t_max_tension_s, 5),
                                                     num(d.breaking_load_N, 3), margin),
                      fmt::format("{}-D, {} tether", d.dimensions, m.deployment->tether_model)});
    t.rows.push_back({"final libration amplitude", fmt::format("{} rad ({} deg)", num(d.libration_amplitude_rad, 3),
                                                               num(d.libration_amplitude_rad * 180 / constants::pi, 3)),
                      "max |θ| after the stop"});
    t.rows.push_back({"reel-out stability", d.stable ? "stable" : fmt::format("UNSTABLE at t = {} s", num(d.t_unstable_s, 5)),
                      "paper's criterion: z₂ never below its initial value"});
  }
  if (r.debris) {
    const auto& d = *r.debris;
    t.rows.push_back({"cuts per strand per day", fmt::format("{} (band {}–{})", num(d.cuts_per_strand_per_day, 3),
                                                             num(d.band_low_cuts_per_day, 3), num(d.band_high_cuts_per_day, 3)),
                      fmt::format("lethal diameter {} mm; see Debris", num(d.lethal_diameter_m * 1e3, 3))});
  }
  if (r.survivability) {
    const auto& sv = *r.survivability;
    auto knots = [](const survivability::ModelResult& mr) {
      return mr.knots_for_target ? fmt::format("{}", *mr.knots_for_target) : std::string("not reachable");
    };
    t.rows.push_back({fmt::format("knots for {} % survival", num(100 * sv.target)),
                      fmt::format("paper model: {}; accumulating-cut model: {}", knots(sv.paper), knots(sv.accumulating)),
                      fmt::format("{} days; q from {}", num(sv.mission_days), sv.q_source)});
    t.rows.push_back({fmt::format("survival with {} knots", sv.knots),
                      fmt::format("paper: {} %; accumulating: {} %; Monte Carlo: {}",
                                  num(100 * sv.paper.mission_survival, 3), num(100 * sv.accumulating.mission_survival, 3),
                                  sv.monte_carlo.output.trials > 0
                                      ? fmt::format("{} ± {} %", num(100 * sv.monte_carlo.output.mission_survival, 3),
                                                    num(100 * sv.monte_carlo.output.standard_error, 2))
                                      : std::string("not run")),
                      fmt::format("{} strands", sv.strands)});
  }
  if (r.lifetime) {
    const auto& l = *r.lifetime;
    t.rows.push_back({"orbit lifetime", fmt::format("{} days with {} km of tether", num(l.lifetime_days, 3),
                                                    num(l.tether_length_m / 1e3, 4)), l.atmosphere_name});
    if (l.monte_carlo)
      t.rows.push_back({"  lifetime over the solar cycle",
                        fmt::format("median {} days (5–95 %: {}–{} days)", num(l.monte_carlo->median_days, 3),
                                    num(l.monte_carlo->p05_days, 3), num(l.monte_carlo->p95_days, 3)),
                        fmt::format("{} cases, random start phase in an F10.7 cycle {}–{} sfu", l.monte_carlo->cases,
                                    num(l.monte_carlo->cycle.min_sfu), num(l.monte_carlo->cycle.max_sfu))});
    for (const auto& b : l.bands)
      t.rows.push_back({std::string("  lifetime, ") + lifetime::level_label(b.level) + " activity", num(b.lifetime_days, 3) + " days",
                        "activity table (CIRA-2012-style, provenance unconfirmed)"});
  }
  s.table(std::move(t));
}

void assumptions_section(report::Document& doc) {
  std::vector<std::string> items;
  for (const auto& sec : doc.sections)
    for (const auto& b : sec.blocks)
      if (auto* n = std::get_if<report::Note>(&b)) items.push_back(fmt::format("**{}**: {}", sec.title, n->text));
  auto& s = doc.add_section("Assumptions");
  std::string list;
  for (const auto& i : items) list += "- " + i + "\n";
  s.paragraph("Every model choice behind the numbers above, with its source, as stated in each section:\n\n" + list);
}

}  // namespace

report::Document mission_report(const Mission& m, const Results& r, bool combined) {
  report::Document doc;
  doc.title = fmt::format("DTES mission report: {}", m.common.name);
  doc.preamble.push_back(fmt::format("Generated by dtes from `{}` (schema {}). SI units throughout unless a "
                                     "column says otherwise.", m.source, kMissionSchema));
  if (combined) {
    summary_section(doc, m);
    findings_section(doc, m, r);
  }
  if (r.deployment) deployment::add_report_section(doc, m.common, *m.deployment, *r.deployment);
  if (r.stability) deployment::add_stability_report_section(doc, m.common, *m.deployment, *r.stability);
  if (r.debris && !r.debris_for_survivability_only) debris::add_report_section(doc, m.common, *m.debris, *r.debris);
  if (r.survivability) survivability::add_report_section(doc, m.common, *r.survivability_settings, *r.survivability);
  if (r.lifetime) lifetime::add_report_section(doc, m.common, *m.lifetime, *r.lifetime);
  if (combined) assumptions_section(doc);
  return doc;
}

}  // namespace dtes::cli
