// The lifetime section of the report: model, activity, Cd and re-entry criterion stated; lifetime vs tether length
// under every activity level; the decay history; the paper's 450 d / 60 d beside the toolkit; the Monte Carlo.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "dtes/lifetime/lifetime.hpp"
#include "report_history.hpp"

namespace dtes::lifetime {

using report::num;

namespace {

// "between the high short-term (350 d) and high long-term (640 d) results", or where the value falls otherwise.
std::string place(double paper, const PaperComparison& p) {
  for (int l = 0; l + 1 < kActivityLevels; ++l) {
    const double a = p.by_level_days[l], b = p.by_level_days[l + 1];  // a > b: lifetimes fall as activity rises
    if (paper <= a && paper >= b)
      return fmt::format("between the {} ({} d) and {} ({} d) results", level_label(static_cast<ActivityLevel>(l + 1)),
                         num(b, 3), level_label(static_cast<ActivityLevel>(l)), num(a, 3));
  }
  if (paper < p.by_level_days[kActivityLevels - 1])
    return fmt::format("below even the high short-term result ({} d)", num(p.by_level_days[kActivityLevels - 1], 3));
  return fmt::format("above even the low-activity result ({} d)", num(p.by_level_days[0], 3));
}

// The model and the headline lifetime, stated.
void add_model_paragraphs(report::Section& sec, const Common& c, const Settings& s, const Result& r) {
  const Body& low = s.lower_body == LowerBody::sub ? c.sub : c.main;
  const Body& up = s.lower_body == LowerBody::sub ? c.main : c.sub;
  const char* low_name = s.lower_body == LowerBody::sub ? "subsatellite" : "main satellite";
  const char* up_name = s.lower_body == LowerBody::sub ? "main satellite" : "subsatellite";

  sec.paragraph(fmt::format(
      "Atmosphere: {}. The system decays from a circular orbit at {} km (centre of mass) with a straight, vertical "
      "tether of {} km: the {} ({} kg, Cd {} × {} m²) below, the {} ({} kg, Cd {} × {} m²) above; tether {} strand(s) "
      "of {} mm, Cd {} per projected area. Re-entry criterion: the lower end reaches {} km. Orbit-averaged circular "
      "decay of the centre of mass (MODEL.md §10), adaptive Dormand-Prince 5(4) step in altitude.{}",
      r.atmosphere_name, num(c.orbit.altitude_m() / 1e3, 5), num(r.tether_length_m / 1e3, 4), low_name,
      num(low.mass_kg), num(low.drag_coefficient, 3), num(low.drag_area_m2, 3), up_name, num(up.mass_kg),
      num(up.drag_coefficient, 3), num(up.drag_area_m2, 3), c.tether.strands, num(c.tether.diameter_m * 1e3, 3),
      num(s.drag_coefficient_tether, 3), num(s.reentry_altitude_m / 1e3, 4),
      s.corotating_atmosphere ? " The atmosphere co-rotates with the Earth." : " Co-rotation of the atmosphere neglected."));
  sec.paragraph(fmt::format(
      "Headline lifetime with the mission's {} km tether: {} days ({} years) from the epoch {}, decay on {}. Basis: "
      "{}. Under the chosen atmosphere as given: {} days.{} Density heights: {}.{}",
      num(r.tether_length_m / 1e3, 4), num(r.lifetime_days, 4), num(r.lifetime_days / 365.25, 3),
      format_utc_date(r.epoch_unix_s), format_utc_date(r.decay_unix_s), r.basis, num(r.chosen_atmosphere_days, 4),
      r.worst_case_days ? fmt::format(" Worst case, {}: {} days.", r.worst_case_basis, num(*r.worst_case_days, 4))
                        : std::string(),
      r.height_reference, r.epoch_note.empty() ? std::string() : " " + r.epoch_note + "."));
}

// The intact verdicts and the severed configurations over the joint draws.
void add_compliance_tables(report::Section& sec, const Result& r) {
  if (!r.compliance.empty()) {
    report::Table ct;
    ct.caption = fmt::format("Compliance: orbital lifetime after the end of the mission ({}, {}), conservative basis",
                             format_utc_date(r.end_of_mission_unix_s), end_of_mission_words(r));
    ct.header = {"rule", "limit [years]", "lifetime after EOM [years]", "decay date", "verdict", "margin [years]",
                 "basis"};
    for (const auto& e : r.compliance)
      ct.rows.push_back({std::string(kComplianceRuleNames[static_cast<std::size_t>(e.rule)]), num(e.limit_years),
                         num(e.lifetime_years, 3), format_utc_date(e.decay_unix_s), e.pass ? "PASS" : "FAIL",
                         margin_years_text(e), e.basis});
    sec.table(ct);
  }
  if (!r.severed.bodies.empty()) {
    report::Table st;
    st.caption = fmt::format("Severed configurations (NASA-STD-8719.14 4.8-1): each end body with its remnant decays "
                             "from the cut time and its altitude then. Basis: {}. Cut: {}. Last columns: over the {} "
                             "draws",
                             r.severed.basis, r.severed.cut_basis, r.severed.draws.size());
    st.header = {"body", "remnant at the median cut [km]", "mass [kg]", "Cd·A total [m²]",
                 "decay, verdict percentile [days from the epoch]", "decay date"};
    for (int k = 0; k < kComplianceRules; ++k) st.header.push_back(std::string(kComplianceRuleNames[k]));
    st.header.push_back("decay 5 / 50 / 95 % over the draws [days from the epoch]");
    for (int k = 0; k < kComplianceRules; ++k)
      st.header.push_back(fmt::format("share passing {} y", num(kComplianceLimitYears[k])));
    for (const auto& b : r.severed.bodies) {
      std::vector<std::string> row = {b.body, num(b.remnant_length_m / 1e3, 4), num(b.mass_kg, 4),
                                      num(b.cd_area_m2, 3),
                                      b.beyond_horizon ? fmt::format("≥ {} (horizon)", num(b.lifetime_days, 4))
                                                       : num(b.lifetime_days, 4),
                                      b.beyond_horizon ? "after " + format_utc_date(b.decay_unix_s)
                                                       : format_utc_date(b.decay_unix_s)};
      for (const auto& e : b.compliance) row.push_back(e.pass ? "PASS" : "FAIL");
      row.push_back(fmt::format("{} / {} / {}", num(b.p05_days, 3), num(b.median_days, 3), num(b.p95_days, 3)));
      for (int k = 0; k < kComplianceRules; ++k) row.push_back(num(100 * b.pass_fraction[k], 3) + " %");
      st.rows.push_back(row);
    }
    sec.table(st);
  } else if (!r.severed.basis.empty()) {
    sec.paragraph(r.severed.basis + ".");
  }
}

// Two lifetime-vs-length curves over the same lengths with the same lifetimes (to round-off).
bool same_lifetimes(const std::vector<LengthLifetime>& a, const std::vector<LengthLifetime>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].length_m != b[i].length_m ||
        !(std::abs(a[i].lifetime_days - b[i].lifetime_days) <= 1e-12 * std::abs(b[i].lifetime_days)))
      return false;
  return true;
}

// Lifetime vs tether length: the table under every activity band, and its figure.
void add_lifetime_vs_length(report::Section& sec, const Common& c, const Result& r) {
  // Lifetime vs tether length, chosen atmosphere and every activity band.
  report::Table t;
  t.caption = "Lifetime [days] vs tether length, chosen atmosphere and each solar-activity level of the table";
  t.header = {"tether length [km]", "chosen atmosphere"};
  for (const auto& b : r.bands) t.header.push_back(std::string(level_label(b.level)) + " activity");
  for (std::size_t i = 0; i < r.by_length.size(); ++i) {
    std::vector<std::string> row = {num(r.by_length[i].length_m / 1e3, 4), num(r.by_length[i].lifetime_days, 4)};
    for (const auto& b : r.bands) row.push_back(num(b.by_length[i].lifetime_days, 4));
    t.rows.push_back(row);
  }
  const std::size_t max_rows = 25;  // a long sweep is in the figure; the table shows every k-th length
  if (t.rows.size() > max_rows) {
    std::vector<std::vector<std::string>> thin;
    const std::size_t k = (t.rows.size() + max_rows - 1) / max_rows;
    for (std::size_t i = 0; i < t.rows.size(); i += k) thin.push_back(t.rows[i]);
    if ((t.rows.size() - 1) % k) thin.push_back(t.rows.back());
    t.rows = thin;
    t.caption += fmt::format(" (every {}th length of {}; all in the figure data)", k, r.by_length.size());
  }
  sec.table(t);
  if (!r.bands_note.empty()) sec.paragraph(r.bands_note + ".");

  if (r.by_length.size() >= 2) {
    report::Figure f;
    f.id = "lifetime_vs_length";
    f.title = "Orbit lifetime vs tether length";
    f.x_label = "tether length [km]";
    f.y_label = "lifetime [days]";
    f.log_y = true;
    auto series = [&](const std::string& name, const std::vector<LengthLifetime>& v) {
      report::Series se;
      se.name = name;
      for (const auto& x : v) {
        se.x.push_back(x.length_m / 1e3);
        se.y.push_back(x.lifetime_days);
      }
      return se;
    };
    // The chosen atmosphere is often one of the levels (the paper's high short-term): its curve would lie exactly on
    // that level's and hide it. It is then drawn as open circles over that line, named as that level.
    const auto same = std::find_if(r.bands.begin(), r.bands.end(), [&](const ActivityBand& b) {
      return same_lifetimes(r.by_length, b.by_length);
    });
    report::Series chosen = series("chosen atmosphere", r.by_length);
    chosen.color = 0;
    for (std::size_t l = 0; l < r.bands.size(); ++l) {
      f.series.push_back(series(level_label(r.bands[l].level), r.bands[l].by_length));
      f.series.back().color = static_cast<int>(l + 1) % 8;
    }
    if (same != r.bands.end()) {
      chosen.name = fmt::format("chosen atmosphere (= {})", level_label(same->level));
      chosen.points = chosen.open = true;
      f.series.push_back(std::move(chosen));
    } else {
      f.series.insert(f.series.begin(), std::move(chosen));
    }
    // The disposal limits as lifetimes from the epoch: end of mission + 5 and + 25 years.
    // The design: the mission's own tether length (issue #25 item 8).
    f.markers.push_back({report::Marker::Axis::x, r.tether_length_m / 1e3,
                         fmt::format("design: {} km", num(r.tether_length_m / 1e3, 4))});
    const double eom_days = (r.end_of_mission_unix_s - r.epoch_unix_s) / 86400.0;
    for (int k = 0; k < kComplianceRules; ++k)
      f.markers.push_back({report::Marker::Axis::y, eom_days + kComplianceLimitYears[k] * 365.25,
                           fmt::format("{}-year limit ({})", num(kComplianceLimitYears[k]),
                                       kComplianceLimitYears[k] < 10 ? "FCC" : "ISO")});
    f.caption = fmt::format("Lifetime bands over the solar-activity levels: at {} km the density differs by up to two "
                            "orders of magnitude between low and high activity, and so does the lifetime. Dashed "
                            "lines: the disposal limits (end of mission + 5 and + 25 years).{}",
                            num(c.orbit.altitude_m() / 1e3, 3),
                            same == r.bands.end()
                                ? std::string()
                                : fmt::format(" The chosen atmosphere's lifetimes are the {} level's (equal to 10⁻¹² "
                                              "relative): open circles on that level's line.",
                                              level_label(same->level)));
    sec.figure(f);
  }
}

// The decay history at the mission's length: figure, table and dated rows.
void add_decay_history(report::Section& sec, const Result& r) {
    report::Figure f;
    f.id = "lifetime_decay_history";
    f.title = fmt::format("Decay with a {} km tether{}", num(r.tether_length_m / 1e3, 4), history_title_note(r));
    f.x_label = "time [days]";
    f.y_label = "altitude [km]";
    f.series.push_back({"centre of mass", r.time_days, r.cm_altitude_km, false});
    f.series.push_back({"lower end", r.time_days, r.lower_altitude_km, false});
    // The disposal limits where they fall within (or just past) the history, so the reader sees the margin.
    const double eom_days = (r.end_of_mission_unix_s - r.epoch_unix_s) / 86400.0;
    const double last_day = r.time_days.empty() ? 0 : r.time_days.back();
    // Each dated, and the caption says where they count from: on a time axis from the epoch, TiPS's "5-year limit"
    // stood at 15 years (its mission ends 10 years after the epoch) with nothing saying why.
    std::string limits;
    for (int k = 0; k < kComplianceRules; ++k) {
      const double x = eom_days + kComplianceLimitYears[k] * 365.25;
      if (x > 1.5 * last_day) continue;
      const std::string date = format_utc_date(r.epoch_unix_s + x * 86400);
      f.markers.push_back({report::Marker::Axis::x, x, fmt::format("{}-year limit ({})", num(kComplianceLimitYears[k]), date)});
      limits += fmt::format("{}{} years", limits.empty() ? "" : " and + ", num(kComplianceLimitYears[k]));
    }
    if (!limits.empty())
      limits = fmt::format("; dashed lines: the disposal limits, end of mission ({}) + {}",
                           format_utc_date(r.end_of_mission_unix_s), limits);
    f.caption = fmt::format("{}; time from the epoch {}, re-entry on {}{}{}", r.history_basis,
                            format_utc_date(r.epoch_unix_s),
                            format_utc_date(r.epoch_unix_s + (r.time_days.empty() ? 0 : r.time_days.back()) * 86400),
                            limits, history_caption_note(r));
    sec.figure(f);
    add_decay_history_table(sec, r);
    add_decay_history_by_date(sec, r);
}

// The paper's 450 d / 60 d beside the toolkit's under each activity level.
void add_paper_comparison(report::Section& sec, const Common& c, const Result& r) {
  // The paper's 450 d / 60 d only where the mission says it is the paper's case.
  if (!r.paper.empty() && c.is_paper_case()) {
    report::Table p;
    p.caption = "The paper's lifetimes (AAS 97-406, 'Orbit Lifetime') beside the toolkit's under each activity "
                "level, mission bodies and Cd; last rows: tether drag of one strand only";
    p.header = {"tether length [km]", "tether drag", "paper [days]"};
    for (int l = kActivityLevels - 1; l >= 0; --l)
      p.header.push_back(std::string(level_label(static_cast<ActivityLevel>(l))) + " [days]");
    for (int one = 0; one < 2; ++one)
      for (const auto& row : r.paper) {
        std::vector<std::string> cells = {num(row.length_m / 1e3, 4),
                                          one ? "1 strand" : fmt::format("{} strand(s)", c.tether.strands),
                                          num(row.paper_days, 4)};
        for (int l = kActivityLevels - 1; l >= 0; --l)
          cells.push_back(num(one ? row.one_strand_by_level_days[l] : row.by_level_days[l], 4));
        p.rows.push_back(cells);
      }
    sec.table(p);
    const auto& a = r.paper[0];
    const auto& b = r.paper[1];
    constexpr int hst = static_cast<int>(ActivityLevel::high_short_term);
    constexpr int hlt = static_cast<int>(ActivityLevel::high_long_term);
    auto bracketed = [&](const double* a_days, const double* b_days) {
      return a.paper_days >= a_days[hst] && a.paper_days <= a_days[hlt] && b.paper_days >= b_days[hst] &&
             b.paper_days <= b_days[hlt];
    };
    std::string assumed;
    if (bracketed(a.by_level_days, b.by_level_days)) {
      assumed = "Both fall between the high short-term and high long-term results: the paper must have assumed a "
                "high-activity (near solar maximum) atmosphere.";
    } else if (bracketed(a.one_strand_by_level_days, b.one_strand_by_level_days)) {
      assumed = fmt::format(
          "With the tether's drag counted for one strand (the paper's tether model is a single φ{} mm line), both "
          "fall between the high short-term and high long-term results ({}–{} d at 20 km, {}–{} d at 100 km): the "
          "paper must have assumed a high-activity (near solar maximum) atmosphere and a single strand's drag (MODEL.md "
          "§10's reconstruction, Cd ≈ 1 on both strands, is nearly the same drag).",
          num(c.tether.diameter_m * 1e3, 3), num(a.one_strand_by_level_days[hst], 3),
          num(a.one_strand_by_level_days[hlt], 3), num(b.one_strand_by_level_days[hst], 3),
          num(b.one_strand_by_level_days[hlt], 3));
    } else {
      assumed = "Neither the mission's drag nor one strand's brackets both figures between the high short-term and "
                "high long-term results; the paper's drag assumptions cannot be recovered from it.";
    }
    double lo = 1e300, hi = 0;
    for (int l = 0; l < kActivityLevels; ++l) {
      lo = std::min(lo, a.by_level_days[l] / b.by_level_days[l]);
      hi = std::max(hi, a.by_level_days[l] / b.by_level_days[l]);
    }
    sec.paragraph(fmt::format(
        "The paper's 450 d (20 km) lies {}; its 60 d (100 km) lies {}. {} Under moderate activity the toolkit gives "
        "{} d and {} d. The ratio of the two lifetimes, {} in the paper, is {}–{} here across the activity levels "
        "and is the robust figure.",
        place(a.paper_days, a), place(b.paper_days, b), assumed, num(a.by_level_days[1], 3),
        num(b.by_level_days[1], 3), num(a.paper_days / b.paper_days, 3), num(lo, 3), num(hi, 3)));
  }
}

// The solar-cycle Monte Carlo: its table and distribution.
void add_monte_carlo(report::Section& sec, const Result& r) {
  if (r.monte_carlo) {
    const auto& m = *r.monte_carlo;
    report::Table t2;
    t2.caption = fmt::format(
        "Solar-cycle Monte Carlo ({} cases, seed {}): random start phase in {}, {} km tether", m.cases, m.seed,
        m.cycle.record ? fmt::format("the observed-record cycle (MODEL.md §15: cycles 23–25 of the space-weather file, "
                                     "{}-year period, F10.7 {}–{} sfu, 5 / 50 / 95 % {} / {} / {} sfu)",
                                     num(m.cycle.period_years, 3), num(m.cycle.min_sfu, 3), num(m.cycle.max_sfu, 3),
                                     num(m.cycle.record->model_p05_sfu, 3), num(m.cycle.record->model_p50_sfu, 3),
                                     num(m.cycle.record->model_p95_sfu, 3))
                       : fmt::format("a sinusoidal {}-year cycle, F10.7 {}–{} sfu", num(m.cycle.period_years, 3),
                                     num(m.cycle.min_sfu, 3), num(m.cycle.max_sfu, 3)),
        num(r.tether_length_m / 1e3, 4));
    t2.header = {"median [days]", "5 % [days]", "95 % [days]", "mean [days]", "min [days]", "max [days]"};
    t2.rows.push_back({num(m.median_days, 4), num(m.p05_days, 4), num(m.p95_days, 4), num(m.mean_days, 4),
                       num(m.min_days, 4), num(m.max_days, 4)});
    sec.table(t2);
    report::Figure f;
    f.id = "lifetime_monte_carlo";
    f.title = "Lifetime distribution over the solar-cycle start phase";
    f.x_label = "lifetime [days]";
    f.y_label = "cumulative fraction of cases";
    report::Series cdf;
    cdf.name = "empirical distribution";
    std::vector<double> v = m.lifetime_days;
    std::sort(v.begin(), v.end());
    for (std::size_t i = 0; i < v.size(); ++i) {
      cdf.x.push_back(v[i]);
      cdf.y.push_back(static_cast<double>(i + 1) / static_cast<double>(v.size()));
    }
    f.series.push_back(cdf);
    // The 5 / 50 / 95 % marks, and the disposal limits as lifetimes from the epoch.
    for (auto [name, x] : {std::pair<const char*, double>{"5 %", m.p05_days}, {"median", m.median_days},
                           {"95 %", m.p95_days}})
      f.markers.push_back({report::Marker::Axis::x, x, fmt::format("{} ({} d)", name, num(x, 3))});
    const double eom_days = (r.end_of_mission_unix_s - r.epoch_unix_s) / 86400.0;
    for (int k = 0; k < kComplianceRules; ++k) {
      const double x = eom_days + kComplianceLimitYears[k] * 365.25;
      if (x <= 2 * v.back())
        f.markers.push_back({report::Marker::Axis::x, x, fmt::format("{}-year limit", num(kComplianceLimitYears[k]))});
    }
    f.caption = "As NASA's OLMC does (and ISO 27852 with the observed cycles): each case starts at a uniformly random "
                "phase of the cycle. Vertical lines: the 5 / 50 / 95 % marks and the disposal limits (end of mission + 5 / 25 years) within the plot.";
    sec.figure(f);
  }
}

}  // namespace

void add_report_section(report::Document& doc, const Common& c, const Settings& s, const Result& r) {
  report::Section& sec = doc.add_section("Orbit lifetime (drag)");
  add_model_paragraphs(sec, c, s, r);
  add_compliance_tables(sec, r);
  add_lifetime_vs_length(sec, c, r);
  add_decay_history(sec, r);
  add_paper_comparison(sec, c, r);
  add_monte_carlo(sec, r);

  if (!r.flux_note.empty()) sec.note(r.flux_note);
  sec.note("Lifetime: straight, vertical tether (gravity-gradient stable) whose strands' mass ρ·A·m·L is carried in the "
           "system's inertia and sets its centre of mass; circular orbit-averaged decay of the centre of mass; drag on "
           "the tether integrated exactly along its length (MODEL.md §10).");
  sec.note("Stated bias (issue #22): the tether's drag uses the centre of mass's orbital speed along its whole length; "
           "a vertical tether moves at ω(a + r), so the dense lower part is slower than assumed and its drag ∝ v² is "
           "overstated by ≈ 2|r|/a. An independent check measured the lifetime effect as +0.4 % at 20 km of tether "
           "and ≈ +2 % at 100 km (MODEL.md §15); not modelled.");
  sec.note(fmt::format("Tether Cd {} per projected area (free-molecular thin cylinder: 2.2–2.6 in the literature); "
                       "body Cd from the mission.",
                       num(s.drag_coefficient_tether, 3)));
  sec.note("The density-by-activity table is laid out like CIRA-2012 / ISO 14222; its provenance is unconfirmed [U]. "
           "F10.7 levels 65 / 140 / 250 / 300 sfu (ECSS) map F10.7 onto its columns.");
}

}  // namespace dtes::lifetime
