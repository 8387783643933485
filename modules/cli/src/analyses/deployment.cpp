// Registry entries for the deployment module: the deployment run itself and its stability maps (one section).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "dtes/cli/registry.hpp"
#include "dtes/cli/schema_help.hpp"
#include "dtes/constants.hpp"
#include "dtes/io.hpp"

namespace dtes::cli {

using report::num;

namespace {
// Libration beyond this during deployment is no longer the small-angle swing the deployment law assumes, and the
// subsatellite's track departs visibly from the local vertical (a review threshold, stated in the message).
constexpr double kLibrationWarningDeg = 30;

// The deployment's warnings: the verdict's reasons, unresolved slack, a wide libration.
void deployment_warnings(const Mission&, const Results& r, std::vector<report::Warning>& w) {
  if (!r.deployment) return;
  const auto& dr = *r.deployment;
  // Every criterion the deployment verdict finds not met (MODEL.md §6.1), each a warning of its own.
  for (const auto& reason : dr.verdict.reasons)
    w.push_back({std::string("deployment_") + deployment::verdict_level_name(reason.level),
                 fmt::format("the deployment {} on {}: {}",
                             reason.level == deployment::VerdictLevel::fails ? "fails" : "is marginal",
                             deployment::verdict_criterion_prose(reason.criterion), reason.text),
                 "/deployment/verdict"});
  // Switches too shallow for the integration to resolve (diagnostics.hpp): not counted, but the tension there is
  // at the run's noise level, so say where and how to check.
  if (dr.unresolved_slack_switches > 0) {
    const std::string first = num(dr.unresolved_slack_first_s, 4), last = num(dr.unresolved_slack_last_s, 4);
    w.push_back({"slack_unresolved",
                 fmt::format("{} {}, at most {} m deep, within the integration's length tolerance (atol + rtol·l): "
                             "the tension there is near zero and below what the run resolves: not counted as "
                             "slack events; rerun with a tolerance 100 times tighter to resolve it",
                             report::count_of(dr.unresolved_slack_switches, "taut/slack switch", "taut/slack switches"),
                             first == last ? fmt::format("at t = {} s", first)
                                           : fmt::format("between t = {} s and {} s", first, last),
                             num(dr.unresolved_slack_max_depth_m, 2)),
                 "/deployment/relative_tolerance"});
  }
  // In 3-D the swing is the angle from the local vertical (the verdict's too, MODEL.md §6.1): an out-of-plane
  // swing with a small in-plane one is as far from the small-angle law.
  const double deg = 180 / constants::pi;
  const double max_deg = (dr.dimensions == 3 ? dr.max_vertical_angle_rad : dr.max_libration_rad) * deg;
  if (max_deg > kLibrationWarningDeg)
    w.push_back({"large_libration",
                 dr.dimensions == 3
                     ? fmt::format("the tether swings to {}° from the local vertical during the run (in the orbit "
                                   "plane |θ| up to {}°; more than {}°)",
                                   num(max_deg, 3), num(dr.max_libration_rad * deg, 3), num(kLibrationWarningDeg))
                     : fmt::format("libration reaches {}° during the run (more than {}°)", num(max_deg, 3),
                                   num(kLibrationWarningDeg)),
                 "/deployment"});
}

}  // namespace

AnalysisDescriptor deployment_descriptor() {
  AnalysisDescriptor d;
  d.section = "/deployment";
  d.command = "deploy";
  d.summary = "Deployment dynamics under the mission's exit-velocity law: phase times, tension, libration, "
              "the deployment verdict (nominal / marginal / fails, with its reasons).";
  d.usage = "[--json] [--csv FILE] deployment dynamics; --csv writes the time series";
  d.column_labels = {{"deployment.max_tension_N", "maximum tension [N]"},
                     {"deployment.libration_amplitude_rad", "libration amplitude after the stop [rad]"},
                     {"/deployment/law/final_length_m", "deployed tether length [m]"},
                     {"/deployment/law/exit_velocity_m_s", "exit velocity v₀ [m/s]"},
                     {"/deployment/law/brake_length_m", "brake length l₁ [m]"},
                     {"/deployment/initial_swing_rate_rad_s", "initial swing rate W [rad/s]"}};
  d.warnings = deployment_warnings;
  d.outputs.push_back({"--csv", "FILE", "Write the time series (paper's frame) to FILE as CSV.",
                       [](const std::string& file, const Mission&, const Results& r) {
                         const std::string csv = deployment::time_series_csv(*r.deployment);
                         io::write_file_atomic(file, csv);
                         const auto rows = std::count(csv.begin(), csv.end(), '\n') - 1;  // less the header
                         return fmt::format("{} ({} time steps of the deployment)", io::describe_output(file), rows);
                       }});
  // The deployment law fixes the deployed length every other analysis uses, so it is parsed first.
  d.parse_before_common = true;
  d.parse = [](Mission& m, JsonObject& root) {
    if (auto s = root.optional_object("deployment", section_doc("deployment"))) m.deployment = deployment::parse_settings(*s, m.common);
  };
  d.deployed_length = [](const Mission& m) -> std::optional<DeployedLength> {
    if (!m.deployment) return std::nullopt;
    return deployment::deployed_length(*m.deployment);
  };
  // What the run and the stability maps would find only mid-run (record counts, bead mass, the maps' law kind).
  d.validate = [](const Mission& m) {
    if (m.deployment) deployment::check_run_bounds(*m.deployment, m.common, m.stability);
  };
  d.present = [](const Mission& m) { return m.deployment.has_value(); };
  d.needs = [](const Mission&) { return std::vector<Analysis>{}; };
  d.run = [](const Mission& m, const RunContext&, Results& r) {
    require_section(m.deployment.has_value(), m, "/deployment");
    r.deployment = deployment::run(*m.deployment, m.common);
  };
  d.has_result = [](const Results& r) { return r.deployment.has_value(); };
  d.to_json = [](const Results& r) { return deployment::to_json(*r.deployment); };
  d.report = [](report::Document& doc, const Mission& m, const Results& r) {
    deployment::add_report_section(doc, m.common, *m.deployment, *r.deployment);
  };
  d.findings = [](report::Table& t, const Mission& m, const Results& r) {
    const auto& dr = *r.deployment;
    const std::string brake = std::isnan(dr.t_decel_start_s)
                                  ? "the brake never starts"
                                  : fmt::format("brake starts at {} s", num(dr.t_decel_start_s, 6));
    t.rows.push_back({"deployment time", fmt::format("{} s ({} h); {}", num(dr.t_deploy_end_s, 6),
                                                     num(dr.t_deploy_end_s / 3600, 3), brake),
                      fmt::format("deployment law `{}`", deployment::law_kind_name(*m.deployment))});
    const std::string margin = dr.max_tension_N > 0
                                   ? fmt::format("margin × {}", num(dr.breaking_load_N / dr.max_tension_N, 3))
                                   : "never taut";
    t.rows.push_back({"maximum tension", fmt::format("{} N at t = {} s; breaking load {} N ({} sharing the load; {})",
                                                     num(dr.max_tension_N, 3), num(dr.t_max_tension_s, 4),
                                                     num(dr.breaking_load_N, 3),
                                                     report::count_of(m.common.tether.strands, "strand"), margin),
                      fmt::format("{}-D, {} tether", dr.dimensions, deployment::tether_model_name(m.deployment->tether_model))});
    t.rows.push_back({"final libration amplitude",
                      fmt::format("{} rad ({} deg)", num(dr.libration_amplitude_rad, 3),
                                  num(dr.libration_amplitude_rad * 180 / constants::pi, 3)),
                      "max |θ| after the stop"});
    t.rows.push_back({"deployment verdict", deployment::verdict_summary(dr.verdict),
                      "MODEL.md §6.1 criteria (/deployment/verdict): final libration, slack, tension and snap-load "
                      "margins, recontact, spool, the reel-out criterion"});
    const bool paper = m.common.is_paper_case();
    t.rows.push_back({paper ? "paper's reel-out criterion" : "reel-out criterion",
                      dr.stable ? "met" : fmt::format("violated at t = {} s", num(dr.t_unstable_s, 5)),
                      std::string(paper ? "AAS 97-406 Fig. 4: " : "") +
                          "z₂ never below its initial value (one criterion of the verdict)"});
  };
  d.sweep_columns = {"deployment.max_tension_N", "deployment.libration_amplitude_rad"};
  return d;
}

AnalysisDescriptor stability_descriptor() {
  AnalysisDescriptor d;
  d.section = "/deployment/stability";
  d.command = "stability";
  d.summary = "Stability maps of the deployment: minimum exit velocity vs initial swing rate (the paper's Fig. 4) "
              "and the brake-length scan (Fig. 6).";
  d.usage = "[--json]             minimum exit velocity vs initial swing rate; brake-length scan";
  // Its settings are part of /deployment (parsed there); present means the mission asks for the maps.
  d.parse = [](Mission& m, JsonObject& root) {
    m.stability = m.deployment && root.has("deployment") && m.document.at("deployment").contains("stability");
  };
  d.present = [](const Mission& m) { return m.stability; };
  d.needs = [](const Mission&) { return std::vector<Analysis>{}; };
  d.run = [](const Mission& m, const RunContext& ctx, Results& r) {
    require_section(m.deployment.has_value(), m, "/deployment");
    // The maps' own checks (the law's kind, the horizon's records), which validation makes only when the mission has
    // a /deployment/stability section: asked for without one (dtes stability, report --only stability), a
    // closed-loop law was refused mid-run as "/deployment/law/kind: ..." without the mission file.
    try {
      deployment::check_run_bounds(*m.deployment, m.common, true);
    } catch (const InputError& e) {
      throw e.in_source(m.source);
    }
    r.stability = deployment::run_stability(*m.deployment, m.common, ctx);
  };
  d.has_result = [](const Results& r) { return r.stability.has_value(); };
  d.to_json = [](const Results& r) { return deployment::to_json(*r.stability); };
  d.report = [](report::Document& doc, const Mission& m, const Results& r) {
    deployment::add_stability_report_section(doc, m.common, *m.deployment, *r.stability);
  };
  d.findings = [](report::Table&, const Mission&, const Results&) {};
  d.in_sweep_by_default = false;  // dozens of deployments per point
  return d;
}

}  // namespace dtes::cli
