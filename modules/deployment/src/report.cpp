// Report sections "Deployment" and "Deployment stability" (tables, figures, notes) from the results.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "dtes/deployment/deployment.hpp"

namespace dtes::deployment {

namespace {
// The structural damping the run used (issue #11 item 8; dtes/mission_common.hpp, Tether::loss_factor).
std::string damping_note(const Tether& t) {
  using report::num;
  const double w = t.deployed_axial_frequency_rad_s, zeta = t.damping_Pa_s * w / (2 * t.youngs_modulus_Pa);
  if (t.loss_factor)
    return fmt::format("Structural damping (Kelvin–Voigt, T = EAξ + cAξ̇): {}. The axial mode's damping ratio is "
                       "η/2 = {} at every length; on the deployed tether its amplitude e-folds in 1/(ζ ω₁) = {} s.",
                       t.damping_source, num(zeta, 3), num(zeta * w > 0 ? 1 / (zeta * w) : 0.0, 3));
  return fmt::format("Structural damping (Kelvin–Voigt, T = EAξ + cAξ̇): {}; the axial mode's damping ratio on the "
                     "deployed tether is {} (a loss factor of a few percent, /tether/loss_factor, is the physical "
                     "value).", t.damping_source, num(zeta, 3));
}
// The verdict and every criterion checked (MODEL.md §6.1), so that a reader sees what "nominal" was measured against.
void add_verdict_report(report::Section& sec, const Common& common, const Settings& s, const Result& r) {
  using report::num;
  sec.paragraph(fmt::format(
      "**Deployment verdict: {}.** {} The reel-out criterion (z₂ never below its initial value{}) is one criterion of "
      "the verdict, not the verdict: a deployment can meet it and still librate widely or go slack again and again.",
      verdict_level_name(r.verdict.level),
      r.verdict.reasons.empty() ? std::string("Every criterion below is met.")
                                : fmt::format("{} not met (below).", report::count_of(static_cast<long long>(r.verdict.reasons.size()), "criterion is", "criteria are")),
      common.is_paper_case() ? ", the paper's, AAS 97-406 Fig. 4" : ""));
  report::Table t;
  t.caption = "Deployment verdict: each criterion, its measured value and limits (/deployment/verdict; MODEL.md §6.1)";
  t.header = {"criterion", "measured against the limits", "result"};
  // The criterion's key (as in the JSON and /deployment/verdict) in a code span: a raw key is not prose.
  for (const VerdictReason& c : r.verdict.checks)
    t.rows.push_back({"`" + c.criterion + "`", c.text, verdict_level_name(c.level)});
  sec.table(t);
  sec.note(fmt::format("Verdict limits: libration marginal above {}° (SEDS-2's pre-flight goal), fails above {}° (no "
                       "longer a small-angle libration); slack marginal from {}, fails above {} events or a slack "
                       "interval over {} of the orbit; tension and snap-load margin marginal below {} (a factor of "
                       "safety of 2 unless the programme sets its own), fails below {}.",
                       num(s.verdict.marginal_libration_deg), num(s.verdict.fail_libration_deg),
                       report::count_of(s.verdict.marginal_slack_events, "event"), s.verdict.fail_slack_events,
                       num(s.verdict.fail_slack_orbit_fraction), num(s.verdict.marginal_tension_margin),
                       num(s.verdict.fail_tension_margin)));
}

// The run described: the law, the tether model, the frame; the law's phases.
void add_deployment_intro(report::Section& sec, const Settings& s, const Result& r) {
  using report::num;
  const DeploymentLaw& law = s.law;
  const bool beads = s.tether_model == TetherModel::beads;
  const std::string model =
      beads ? fmt::format("{}-D lumped-mass model (main body, subsatellite and {} beads of {} kg every {} m of "
                          "tether, visco-elastic segments, MODEL.md §7)",
                          r.dimensions, r.bead_count, num(r.bead_mass_kg, 3), num(r.bead_segment_length_m, 4))
            : fmt::format("{}-D two-body model, massless visco-elastic tether", r.dimensions);
  if (s.closed_loop) {
    sec.paragraph(fmt::format(
        "Deployment `{}` (closed loop or passive deployer, MODEL.md §14): free length {} m → {} m, the exit velocity "
        "follows from the law's feedback or the deployer's force balance. {}, full nonlinear gravity in the rotating "
        "frame (MODEL.md §2–3), initial swing rate W = {} rad/s, nominal end of deployment {} s, then {} s.",
        law_kind_name(s), num(s.closed_loop->initial_length_m), num(final_length_m(s)), model,
        num(s.initial_swing_rate_rad_s), num(s.closed_loop->deployment_time_s), num(s.on_station_s)));
  } else {
    sec.paragraph(fmt::format(
        "Deployment law `{}`: free length {} m → {} m, exit velocity a function of time only (MODEL.md §4). "
        "{}, full nonlinear gravity in the rotating frame (MODEL.md §2–3), initial swing rate W = {} rad/s, {} s on "
        "station after the stop.",
        law_kind_name(s), num(law.initial_length_m()), num(law.final_length_m()), model, num(s.initial_swing_rate_rad_s),
        num(s.on_station_s)));
  }
  report::Table phases;
  phases.caption = s.closed_loop ? "Reference trajectory phases (the law the feedback tracks; none for the other kinds)"
                                 : "Deployment phases (times from the start of reel-out; exact from the law)";
  phases.header = {"phase", "start [s]", "free length at start [m]", "exit velocity at start [m/s]"};
  for (const LawPiece& p : law.pieces())
    phases.rows.push_back({p.phase, num(p.t_start_s, 6), num(p.free_length_m, 6), num(p.exit_velocity_m_s, 4)});
  if (!s.closed_loop || reference_law(*s.closed_loop)) sec.table(phases);
}

// The slack-event count, with the switches too shallow to resolve (not counted: diagnostics.hpp) beside it.
std::string slack_events_cell(const Result& r) {
  if (r.unresolved_slack_switches == 0) return std::to_string(r.slack_events);
  const std::string first = report::num(r.unresolved_slack_first_s, 4), last = report::num(r.unresolved_slack_last_s, 4);
  return fmt::format("{} (and {} ≤ {} m deep {}, within the integration's length tolerance: not resolved, not counted)",
                     r.slack_events, report::count_of(r.unresolved_slack_switches, "switch", "switches"),
                     report::num(r.unresolved_slack_max_depth_m, 2),
                     first == last ? fmt::format("at t = {} s", first) : fmt::format("at t = {}–{} s", first, last));
}

// The results table, with the paper's column beside the paper's case only.
report::Table deployment_results_table(const Common& common, const Settings& s, const Result& r) {
  using report::num;
  const bool beads = s.tether_model == TetherModel::beads;
  report::Table fig;
  fig.caption = "Deployment results (paper values: AAS 97-406, MODEL.md §6)";
  fig.header = {"quantity", "value", "paper"};
  fig.rows = {
      {"deceleration starts t₁ [s]", std::isnan(r.t_decel_start_s) ? "never (the brake's ramp is not reached)"
                                                                     : num(r.t_decel_start_s, 6), "38 998"},
      {"deployment ends t₂ [s]", num(r.t_deploy_end_s, 6), "40 998"},
      {"maximum tension [N]", num(r.max_tension_N, 4), "0.75"},
      {"gravity-gradient tension 3ω²m_r l_f [N]", num(r.gravity_gradient_tension_N, 4), "0.71"},
      {"mean tension on station [N]", num(r.on_station_mean_tension_N, 4), ""},
      {"tension oscillation on station (half range) [N]", num(r.on_station_tension_half_range_N, 3), ""},
      {"libration amplitude after the stop [rad]", num(r.libration_amplitude_rad, 3), "0.05"},
      {"max libration |θ| over the whole run, deployment included [rad]", num(r.max_libration_rad, 3), ""},
      {"length rate l̇ at the end of deployment [m/s]", num(r.final_length_rate_m_s, 3), ""},
      // v₀ − a·t in double precision: a law that brakes to a stop ends at 0 ± a few ε·v₀ (4.4 × 10⁻¹⁶ m/s), which
      // is 0 at the law's resolution (10⁻¹² m/s).
      {"exit velocity l̇₀ at the end of deployment [m/s]",
       num(std::abs(r.final_exit_velocity_m_s) < 1e-12 ? 0.0 : r.final_exit_velocity_m_s, 3), ""},
      {"free length within 0.5 % of its final value (or spool locked) at [s]",
       r.t_deployed_s >= 0 ? num(r.t_deployed_s, 5) : "-", ""},
      {"max swing |x₂ − x_cm| [m]", num(r.max_swing_m, 4), "≤ 1 000"},
      {"final length (stretched) [m]", num(r.final_length_m, 6), ""},
      {"slack events", slack_events_cell(r), ""},
      {common.is_paper_case() ? "paper's reel-out criterion (z₂ never below its initial value)"
                              : "reel-out criterion (z₂ never below its initial value)",
       r.stable ? "met" : "violated", "met"},
      {"longest slack interval [s]", r.slack_events > 0 ? num(r.longest_slack_s, 4) : "-", ""},
      {"snap load after slack (peak within an axial period) [N]", r.snap_load_N > 0 ? num(r.snap_load_N, 4) : "-", ""},
      {"tether taut at the end", r.taut_at_end ? "yes" : "no", ""},
      {fmt::format("breaking load, {} sharing the load [N]", report::count_of(common.tether.strands, "strand")),
       num(r.breaking_load_N, 4), ""},
      {"tension margin (breaking load / max tension)", r.max_tension_N > 0 ? num(r.breaking_load_N / r.max_tension_N, 3) : "-", ""},
  };
  if (r.dimensions == 3) {
    fig.rows.push_back({"out-of-plane amplitude after the stop [rad]", num(r.out_of_plane_amplitude_rad, 3), ""});
    fig.rows.push_back({"angle from the local vertical after the stop, acos(cos θ cos φ) [rad]",
                        num(r.vertical_amplitude_rad, 3), ""});
    fig.rows.push_back({"max angle from the local vertical over the whole run, deployment included [rad]",
                        num(r.max_vertical_angle_rad, 3), ""});
  }
  if (r.bead_count == 0 && r.slack_events > 0)
    fig.rows.push_back({"deepest slack: free length − tether length [m]", num(r.max_slack_depth_m, 3), ""});
  if (r.bead_count > 0) {
    fig.rows.push_back({"beads (lumped-mass tether) / segment length [m] / bead mass [kg]",
                        std::to_string(r.bead_count) + " / " + num(r.bead_segment_length_m, 4) + " / " +
                            num(r.bead_mass_kg, 3),
                        ""});
  }
  auto decay = [](const std::optional<double>& v) { return v ? num(*v, 3) : std::string("no decay in the run"); };
  fig.rows.push_back({"length oscillation on station (half range) [m]", num(r.on_station_length_half_range_m, 3), ""});
  fig.rows.push_back({beads ? "axial (length) oscillation period, two-body estimate 2π√(m_r l_f/EA) [s]"
                            : "axial (length) oscillation period [s]",
                      num(r.axial_period_s, 4), ""});
  fig.rows.push_back({"axial oscillation amplitude, first / last period on station [m]",
                      num(r.axial_amplitude_start_m, 3) + " / " + num(r.axial_amplitude_end_m, 3), ""});
  fig.rows.push_back({"axial oscillation decay time [s]", decay(r.length_decay_time_s), ""});
  if (s.damper.enabled) {
    fig.rows.push_back({"  without the end damper: decay time [s]", decay(r.undamped_length_decay_time_s), ""});
    fig.rows.push_back({"  without the end damper: amplitude first / last period [m]",
                        num(r.undamped_axial_amplitude_start_m, 3) + " / " + num(r.undamped_axial_amplitude_end_m, 3), ""});
  }
  if (s.closed_loop) fig.caption = "Deployment results (the paper column is the AAS 97-406 baseline, for scale)";
  // The paper's values belong beside a mission that says it is the paper's case (/reference_case), not beside one
  // written from scratch, where they would read as a target.
  if (!common.is_paper_case()) {
    fig.caption = "Deployment results";
    fig.header.pop_back();
    for (auto& row : fig.rows) row.resize(2);
  }
  return fig;
}

// Runs from 10⁴ s (2.8 h) up read better in hours than in seconds under PLplot's "(x10⁴)": every time axis of the
// deployment's figures.
bool time_in_hours(double t_end_s) { return t_end_s >= 1e4; }

// Units that spare PLplot's axis exponents: a tension below 0.1 N in mN ("(x10⁻²)" on a small pair's tension), a
// locus reaching 10 km in km ("(x10⁴)").
void scale_small_and_large(report::Figure& ft, report::Series& st, report::Figure& fl, report::Series& sl) {
  double most_N = 0, most_m = 0;
  for (double v : st.y) if (std::isfinite(v)) most_N = std::max(most_N, std::abs(v));
  for (const auto* v : {&sl.x, &sl.y})
    for (double x : *v) if (std::isfinite(x)) most_m = std::max(most_m, std::abs(x));
  if (most_N > 0 && most_N < 0.1) {
    ft.y_label = "tension [mN]";
    for (double& v : st.y) v *= 1e3;
  }
  if (most_m >= 1e4) {
    fl.x_label = "x₂ − x_cm [km]";
    fl.y_label = "z₂ − z_cm [km] (toward the Earth)";
    for (auto* v : {&sl.x, &sl.y})
      for (double& x : *v) x /= 1e3;
  }
}

// Tension, libration and locus figures from the thinned samples.
void add_deployment_figures(report::Section& sec, const Common& common, const Settings& s, const Result& r) {
  using report::num;
  const bool paper = common.is_paper_case();
  const bool hours = time_in_hours(r.t_end_s);
  const double time_unit_s = hours ? 3600.0 : 1.0;
  const std::string time_label = hours ? "time [h]" : "time [s]";
  report::Figure ft{"deployment_tension", "Tether tension", time_label, "tension [N]", {}, false, false, false,
                    std::string("Tension vs time") + (paper ? " (the paper's Fig. 6)" : "") +
                        "; the dashed lines mark the brake start t₁ and the reel stop t₂.", {}};
  const report::Marker reel_stop{report::Marker::Axis::x, r.t_deploy_end_s / time_unit_s,
                                 fmt::format("t₂ reel stops, {} {}", num(r.t_deploy_end_s / time_unit_s, 4),
                                             hours ? "h" : "s")};
  const bool law_phases = !s.closed_loop || reference_law(*s.closed_loop);  // else no law phases to mark
  if (law_phases && !std::isnan(r.t_decel_start_s))  // NaN: a deployer whose brake never starts
    ft.markers.push_back({report::Marker::Axis::x, r.t_decel_start_s / time_unit_s,
                          fmt::format("t₁ brake starts, {} {}", num(r.t_decel_start_s / time_unit_s, 4),
                                      hours ? "h" : "s")});
  if (law_phases) ft.markers.push_back(reel_stop);
  report::Figure fa{"deployment_libration", "Libration angle", time_label, "θ [rad]", {}, false, false, false,
                    std::string("In-plane angle θ = atan2(x₂ − x₁, z₂ − z₁), positive with the subsatellite ahead") +
                        (paper ? " (the paper's Fig. 5)." : "."), {}};
  if (law_phases) fa.markers = {reel_stop};
  report::Figure fl{"deployment_locus", "Subsatellite locus relative to the centre of mass", "x₂ − x_cm [m]",
                    "z₂ − z_cm [m] (toward the Earth)", {}, false, false, true,
                    std::string("Locus of the subsatellite relative to the centre of mass") +
                        (paper ? " (the paper's Fig. 7, right)." : ".") +
                        " Equal scales on both axes where the locus is not a sliver; the note under the title says "
                        "which.", {}};
  report::Series st{"tension", {}, {}, false}, sa{"θ", {}, {}, false}, sl{"subsatellite", {}, {}, false};
  report::Series sp{"φ", {}, {}, false};
  const double M1 = common.main.mass_kg, M2 = common.sub.mass_kg, M = M1 + M2;
  const auto& q = r.samples;
  auto rel_x = [&](std::size_t i) { return q[i].x2_m - (M1 * q[i].x1_m + M2 * q[i].x2_m) / M; };
  auto rel_z = [&](std::size_t i) { return q[i].z2_m - (M1 * q[i].z1_m + M2 * q[i].z2_m) / M; };
  // Each figure thinned on its own quantities, so each keeps its extremes (the peak tension the table reports).
  const std::size_t n = q.size();
  for (std::size_t i : report::thin_indices(n, 1500, {[&](std::size_t k) { return q[k].tension_N; }})) {
    st.x.push_back(q[i].t_s / time_unit_s);
    st.y.push_back(q[i].tension_N);
  }
  // The peak the table reports falls between output samples (a snap is shorter than the output interval: tips'
  // 8.9 N peak showed as 4.3 N), so it goes on the curve at its own time.
  if (r.max_tension_N > 0) {
    const auto at = std::lower_bound(st.x.begin(), st.x.end(), r.t_max_tension_s / time_unit_s);
    st.y.insert(st.y.begin() + (at - st.x.begin()), r.max_tension_N);
    st.x.insert(at, r.t_max_tension_s / time_unit_s);
  }
  std::vector<report::ThinKey> angles{[&](std::size_t k) { return q[k].theta_rad; }};
  if (r.dimensions == 3) angles.emplace_back([&](std::size_t k) { return q[k].phi_rad; });
  for (std::size_t i : report::thin_indices(n, 1500 * angles.size(), angles)) {
    sa.x.push_back(q[i].t_s / time_unit_s); sa.y.push_back(q[i].theta_rad);
    sp.x.push_back(q[i].t_s / time_unit_s); sp.y.push_back(q[i].phi_rad);
  }
  for (std::size_t i : report::thin_indices(n, 3000, {rel_x, rel_z})) {
    sl.x.push_back(rel_x(i));
    sl.y.push_back(rel_z(i));
  }
  ft.series.push_back(st);
  fa.series.push_back(sa);
  if (r.dimensions == 3) fa.series.push_back(sp);
  scale_small_and_large(ft, st, fl, sl);
  fl.series.push_back(sl);
  if (!r.samples.empty()) {
    sec.figure(ft);
    sec.figure(fa);
    sec.figure(fl);
  }
}

// The notes: the tether's E and damping, the model and the integration.
void add_deployment_notes(report::Section& sec, const Common& common, const Settings& s) {
  using report::num;
  const bool beads = s.tether_model == TetherModel::beads;
  const bool paper = common.is_paper_case();
  if (paper) {
    sec.note(fmt::format(
        "Tether E = {} Pa is a reconstruction (MODEL.md §3): the paper's OCR gives impossible values for E and c; "
        "the results barely depend on E (< 0.5 % in maximum tension for E = 2 × 10¹⁰ … 1.12 × 10¹¹ Pa).",
        num(common.tether.youngs_modulus_Pa)));
  }
  sec.note(damping_note(common.tether));
  if (beads) {
    sec.note(fmt::format(
        "Lumped-mass tether (MODEL.md §7): beads of mass ρA·l_s joined by the same visco-elastic law per segment, "
        "inserted at the deployer when its segment reaches {} l_s, mass and momentum taken from the main body "
        "(conserved exactly). Tensions are the largest segment tension; length is the stretched chain length. "
        "Every strand's area and density (the strands share the load, MODEL.md §3). Rosenbrock 4(3), L-stable, "
        "with the chain's "
        "block-tridiagonal Jacobian: the undamped axial bead modes above 1/h (up to 2√(EA/(m_b l_s))) are damped "
        "numerically instead of limiting the step; error control on the end bodies and the reel, and on the bead positions while a segment is slack.",
        num(s.beads.insert_at_segments, 3)));
    sec.note("Point masses and beads, segments that go slack (zero tension, no compression), full nonlinear central "
             "gravity with μ_eff = ω²R³ so the reference point O is on an exact circular orbit; centre of mass starts "
             "at rest at O (MODEL.md §5). Integration restarted at phase switches, bead insertions and each segment's "
             "located taut/slack switch (segments integrated in a fixed mode in between). The axial oscillation "
             "rows use the distance between the main body and the subsatellite.");
  } else {
    sec.note("Two point masses, massless tether that goes slack (zero tension, no compression), full nonlinear "
             "central gravity with μ_eff = ω²R³ so the reference point O is on an exact circular orbit; centre of "
             "mass starts at rest at O (MODEL.md §5). Dormand–Prince 5(4) with error control; integration restarted "
             "at phase switches and at slack/taut transitions.");
  }
  if (s.damper.enabled)
    sec.note(fmt::format("End damper (MODEL.md §7): spring {} N/m and dashpot {} N·s/m in parallel, in series with the "
                         "tether at the main satellite, active throughout. Decay time = 1/e time of the axial oscillation's "
                         "cycle half-ranges (least-squares fit; length minus its running mean over one axial period).",
                         num(s.damper.stiffness_N_m), num(s.damper.damping_N_s_m)));
  sec.note(std::string("Stability criterion") + (paper ? " (the paper's Fig. 4)" : "") +
           ": unstable if the subsatellite's z falls below its initial value.");
}
}  // namespace

void add_report_section(report::Document& doc, const Common& common, const Settings& s, const Result& r) {
  auto& sec = doc.add_section("Deployment");
  add_deployment_intro(sec, s, r);
  sec.table(deployment_results_table(common, s, r));
  add_verdict_report(sec, common, s, r);
  add_closed_loop_report(sec, s, r);
  add_deployment_figures(sec, common, s, r);
  add_deployment_notes(sec, common, s);
}

namespace {
// The brake-length scan: its table, the tension of each brake length, and the final phase enlarged.
void add_brake_scan(report::Section& sec, const StabilityResult& r, bool paper) {
  using report::num;
  auto paper_ref = [&](const char* fig) { return paper ? fmt::format(" (the paper's {})", fig) : std::string(); };
  report::Table b;
  b.caption = fmt::format("Tension after the stop vs brake length{}, v₀ = {} m/s", paper_ref("Fig. 6"),
                          num(r.mission_exit_velocity_m_s));
  b.header = {"brake length l₁ [m]", "t₁ [s]", "t₂ [s]", "max tension [N]", "tension oscillation after stop [N]",
              "libration after stop [rad]"};
  report::Figure ft{"stability_brake_tension", "Tension for different brake lengths", "time [s]", "tension [N]",
                    {}, false, false, false,
                    (paper ? std::string("The paper's Fig. 6: t") : std::string("T")) +
                        "ension vs time for each brake length l₁.", {}};
  double t_lo = 1e300, t_hi = 0;
  for (const auto& p : r.brake_scan) {
    b.rows.push_back({num(p.brake_length_m, 6), num(p.t_decel_start_s, 6), num(p.t_deploy_end_s, 6),
                      num(p.max_tension_N, 4), num(p.on_station_tension_half_range_N, 3),
                      num(p.libration_amplitude_rad, 3)});
    ft.series.push_back({fmt::format("l₁ = {} m", num(p.brake_length_m, 6)), p.t_s, p.tension_N, false});
    t_lo = std::min(t_lo, p.t_decel_start_s - 1000);
    t_hi = std::max(t_hi, p.t_deploy_end_s + 3000);
  }
  sec.table(b);
  report::Figure fz = ft;
  fz.id = "stability_brake_tension_final";
  fz.title = "Tension in the final phase of deployment";
  fz.caption = std::string(paper ? "Fig. 6 (right): t" : "T") +
               "he final phase, from 1 000 s before the earliest brake start.";
  for (auto& ser2 : fz.series) {
    report::Series z{ser2.name, {}, {}, false};
    for (std::size_t k = 0; k < ser2.x.size(); ++k)
      if (ser2.x[k] >= t_lo && ser2.x[k] <= t_hi) {
        z.x.push_back(ser2.x[k]);
        z.y.push_back(ser2.y[k]);
      }
    ser2 = z;
  }
  if (!ft.series.empty() && !ft.series[0].x.empty() && time_in_hours(ft.series[0].x.back()))
    for (auto* fig : {&ft, &fz}) {
      fig->x_label = "time [h]";
      for (auto& ser2 : fig->series)
        for (double& t : ser2.x) t /= 3600.0;
    }
  sec.figure(ft);
  sec.figure(fz);
}
}  // namespace

void add_stability_report_section(report::Document& doc, const Common& common, const Settings& s,
                                  const StabilityResult& r) {
  using report::num;
  const bool paper = common.is_paper_case();
  auto paper_ref = [&](const char* fig) { return paper ? fmt::format(" (the paper's {})", fig) : std::string(); };
  auto& sec = doc.add_section("Deployment stability");
  sec.paragraph(fmt::format(
      "Minimum exit velocity v₀ that deploys stably for each initial swing rate W{}: bisection on "
      "v₀ in [{}, {}] m/s to {} m/s over a {} s horizon; brake at {} m, final length {} m. Unstable means the "
      "subsatellite's z fell below its initial value (or the bodies met).",
      paper_ref("Fig. 4"), num(r.settings.exit_velocity_min_m_s), num(r.settings.exit_velocity_max_m_s),
      num(r.settings.exit_velocity_tolerance_m_s), num(r.settings.horizon_s), num(s.law.pieces()[1].free_length_m),
      num(s.law.final_length_m())));
  report::Table t;
  t.caption = "Minimum stable exit velocity vs initial swing rate";
  t.header = {"W [rad/s]", "min v₀ [m/s]", "runs"};
  report::Figure f{"stability_min_exit_velocity", "Minimum exit velocity for a stable deployment",
                   "initial swing rate W [rad/s]", "minimum v₀ [m/s]", {}, false, false, false,
                   (paper ? std::string("The paper's Fig. 4: a") : std::string("A")) +
                       " positive W (subsatellite pushed forward) needs a larger v₀; the open series marks the "
                       "bracket minimum, where the true minimum is at or below the point (an upper bound, not a "
                       "minimum).", {}};
  report::Series ser{"minimum v₀", {}, {}, true}, bound{"≤ bracket minimum (upper bound)", {}, {}, true, false, true};
  for (const auto& p : r.swing_rate_map) {
    t.rows.push_back({num(p.swing_rate_rad_s, 4),
                      p.min_exit_velocity_m_s ? (p.at_bracket_minimum ? "≤ " : "") + num(*p.min_exit_velocity_m_s, 4)
                                              : fmt::format("> {}", num(r.settings.exit_velocity_max_m_s)),
                      std::to_string(p.runs)});
    if (p.min_exit_velocity_m_s) {
      auto& into = p.at_bracket_minimum ? bound : ser;
      into.x.push_back(p.swing_rate_rad_s);
      into.y.push_back(*p.min_exit_velocity_m_s);
    }
  }
  f.series.push_back(ser);
  if (!bound.x.empty()) f.series.push_back(bound);
  sec.table(t);
  if (!ser.x.empty() || !bound.x.empty()) sec.figure(f);

  if (!r.brake_scan.empty()) add_brake_scan(sec, r, paper);
  if (!r.law_comparison.empty()) {
    report::Table c;
    c.caption = fmt::format("The paper's law beside a closed-loop law on this mission: `reference_tracking` with the "
                            "paper's law as its reference and Rupp feedback a = {}, b = {} on an ideal tension actuator "
                            "(MODEL.md §14); deployment time = free length within 0.5 % of its final value",
                            num(r.settings.comparison_gain_length), num(r.settings.comparison_gain_rate));
    c.header = {"law", "W [rad/s]", "deployment time [s]", "max tension [N]", "max libration, whole run [rad]",
                "libration after the stop [rad]", "l̇ at the end [m/s]", "stable"};
    for (const auto& p : r.law_comparison)
      c.rows.push_back({"`" + p.law + "`", num(p.swing_rate_rad_s, 3), p.t_deployed_s >= 0 ? num(p.t_deployed_s, 5) : "—",
                        num(p.max_tension_N, 4), num(p.max_libration_rad, 3), num(p.libration_amplitude_rad, 3),
                        num(p.final_length_rate_m_s, 3), p.stable ? "yes" : "no"});
    sec.table(c);
    sec.note("Sensitivity to the initial swing rate W: the spread of each column over W for one law. The closed loop "
             "keeps the paper's schedule (same deployment time by construction) and adds feedback on the length "
             "error, so its libration after the stop is the law's, not the initial swing's.");
  }
  sec.note("The bisection assumes the stable exit velocities form one interval v₀ ≥ v*; each map point is computed "
           "independently (deterministic whatever the thread count).");
}

}  // namespace dtes::deployment
