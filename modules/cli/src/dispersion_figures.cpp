// The figures of a dispersion report (issue #25 item 7), from its summary alone: the distribution (empirical CDF)
// of each headline result with its success threshold, the success probability of each criterion with its Wilson
// interval, the 5/50/95 % quantiles against the first swept field of a grid, and the tornado of Spearman ρ with the
// band a ρ of independent inputs stays in (95 %).
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <sstream>

#include "dtes/cli/sweep.hpp"
#include "sweep_figures.hpp"

namespace dtes::cli::detail {

std::string grid_point_name(const nlohmann::json& g) {
  std::string w;
  for (auto it = g["grid"].begin(); it != g["grid"].end(); ++it)
    w += fmt::format("{}{}={}", w.empty() ? "" : ", ", it.key(), report::num(it.value().get<double>()));
  return w.empty() ? std::string("all samples") : w;
}

namespace {

constexpr double kZ95 = 1.959963984540054;

// The criteria of the summary's "success_criteria" ("stable_deployment tension_margin>=2 survival.accumulating>=0.9
// compliance lifetime_days>=3650"): the flag column of each, its reader's name, and the result column and threshold
// of those with one.
struct Criterion {
  std::string flag, name, column;
  std::optional<double> threshold;
};
// The criterion in the days it is given in, and in years from two years on (as the lifetime axes are drawn:
// report::shown_unit): "lifetime ≥ 3650 days (9.993 years)".
std::string lifetime_criterion_label(double days) {
  std::string label = "lifetime ≥ " + report::num(days) + " days";
  if (const auto u = report::shown_unit("lifetime [days]", false, {days}))
    label += fmt::format(" ({} {})", report::num(days * u->factor), u->unit);
  return label;
}
std::vector<Criterion> criteria_of(const nlohmann::json& s) {
  std::vector<Criterion> out;
  std::istringstream in(s["success_criteria"].get<std::string>());
  for (std::string word; in >> word;) {
    if (word == "none") continue;
    const auto at = word.find(">=");
    const std::string key = word.substr(0, at);
    Criterion c;
    std::optional<double> v;
    if (at != std::string::npos) v = std::strtod(word.c_str() + at + 2, nullptr);
    if (key == "stable_deployment") c = {"success.stable_deployment", "stable deployment", "", std::nullopt};
    else if (key == "tension_margin") c = {"success.tension_margin", "tension margin ≥ " + report::num(*v), "deployment.tension_margin", v};
    else if (key.rfind("survival.", 0) == 0)
      c = {"success.survival", fmt::format("survival ({}) ≥ {}", key.substr(9), report::num(*v)),
           "survivability." + key.substr(9) + ".mission_survival", v};
    else if (key == "compliance") c = {"success.compliance", "compliance (every rule PASS)", "", std::nullopt};
    else if (key == "lifetime_days") c = {"success.lifetime", lifetime_criterion_label(*v), "lifetime.lifetime_days", v};
    else continue;
    out.push_back(c);
  }
  return out;
}

std::string probability_text(const nlohmann::json& p) {
  return fmt::format("P(success) = {} (Wilson 95 % {} – {}; {} of {})", report::num(p["probability"].get<double>(), 3),
                     report::num(p["wilson95_low"].get<double>(), 3), report::num(p["wilson95_high"].get<double>(), 3),
                     p["successes"].get<std::size_t>(), p["n"].get<std::size_t>());
}

// The limits a column is judged against (StudyNotes: the lifetime's disposal limits) as vertical lines, those within
// twice the largest sample (as the mission report's lifetime distribution draws them: a limit far beyond would
// squeeze the distribution into a sliver); the caption's sentence on them.
std::string mark_limits(report::Figure& f, const StudyColumnNotes& n, double largest) {
  std::string beyond;
  for (const auto& [value, name] : n.notes.limits) {
    if (value <= 2 * largest) f.markers.push_back({report::Marker::Axis::x, value, name});
    else beyond += fmt::format("{}{} ({} days)", beyond.empty() ? "" : ", ", name, report::num(value, 4));
  }
  if (n.notes.limits.empty()) return "";
  return fmt::format(" Vertical lines: {}{}.{}", n.notes.limits_note,
                     n.limits_vary ? " (the swept mission's: some samples' own missions set other limits)" : "",
                     beyond.empty() ? "" : " Beyond twice the largest sample, not drawn: " + beyond + ".");
}

}  // namespace

// The empirical CDF of each headline result at the first grid point (from its percentiles), its success threshold
// marked when a criterion tests it, and the limits its notes give (the disposal limits on the lifetime's).
std::vector<report::Figure> distribution_figures(const nlohmann::json& s, const std::vector<std::string>& headline,
                                                 const StudyNotes& notes) {
  std::vector<report::Figure> out;
  const auto& g0 = s["groups"].front();
  const auto criteria = criteria_of(s);
  int k = 0;
  for (const auto& c : headline) {
    if (!g0["columns"].contains(c) || !g0["columns"][c].contains("percentiles")) continue;
    const auto& st = g0["columns"][c];
    report::Series cdf{"empirical CDF", {}, {}, false};
    const auto& pct = st["percentiles"];
    for (std::size_t i = 0; i < pct.size(); ++i) {
      cdf.x.push_back(pct[i].get<double>());
      cdf.y.push_back(static_cast<double>(i) / static_cast<double>(pct.size() - 1));
    }
    if (cdf.x.front() == cdf.x.back()) continue;  // one value: nothing to draw (the table says it)
    report::Figure f;
    f.id = fmt::format("distribution_{}", ++k);
    const std::string label = sweep_column_label(c);
    f.title = label + ": CDF";  // short: a long title overruns the frame beside a legend
    f.x_label = label;
    f.y_label = "fraction of samples ≤ x";
    // Logarithmic over two to six decades; beyond (a survival down to 1e-38) a log axis is a wall of decade labels
    // and hides the threshold near 1: linear.
    f.log_x = cdf.x.front() > 0 && spans_decades(cdf.x) && std::log10(cdf.x.back() / cdf.x.front()) <= 6;
    f.series.push_back(std::move(cdf));
    std::string success;
    for (const auto& cr : criteria)
      if (cr.column == c && cr.threshold) {
        f.markers.push_back({report::Marker::Axis::x, *cr.threshold, "success threshold: " + cr.name});
        if (g0["success"].contains(cr.flag)) success = " " + probability_text(g0["success"][cr.flag]) + ".";
      }
    const bool tested = !f.markers.empty();
    const auto n = notes.find(c);
    const std::string limits = n == notes.end() ? "" : mark_limits(f, n->second, f.series.front().x.back());
    f.caption = fmt::format("Empirical CDF of `{}` over {} samples ({}), drawn through its percentiles 0–100 %{}.{}{}",
                            c, st["n"].get<std::size_t>(), grid_point_name(g0),
                            st.contains("quantile_rows") ? fmt::format(" of the first {}", st["quantile_rows"].get<std::size_t>()) : "",
                            tested ? success : " No success criterion tests this result.", limits);
    out.push_back(std::move(f));
  }
  return out;
}

// The success probability of each criterion and of all together (first grid point): a point with its Wilson 95 %
// interval, one row per criterion, named on the axis.
std::optional<report::Figure> success_figure(const nlohmann::json& s) {
  const auto& g0 = s["groups"].front();
  std::vector<std::pair<std::string, const nlohmann::json*>> rows;
  for (const auto& cr : criteria_of(s))
    if (g0["success"].contains(cr.flag)) rows.emplace_back(cr.name, &g0["success"][cr.flag]);
  if (g0["success"].contains("success.all")) rows.emplace_back("all criteria", &g0["success"]["success.all"]);
  if (rows.empty()) return std::nullopt;
  report::Figure f;
  f.id = "success_1";
  f.title = "Probability of mission success by criterion";
  f.x_label = "probability of success";
  // The whole probability axis whatever the data, its ends drawn: a probability of 0 or 1 (a criterion none or every
  // sample meets) and its Wilson interval lie on a reference line inside the frame (the axis's margin), not on the
  // frame; the renderer keeps each criterion half a row from the top and bottom edges.
  f.markers.push_back({report::Marker::Axis::x, 0.0, "none succeed: P = 0"});
  f.markers.push_back({report::Marker::Axis::x, 1.0, "all succeed: P = 1"});
  report::Series interval{"Wilson 95 % interval", {}, {}, false}, point{"observed fraction", {}, {}, true};
  // Capped: at P = 0 or 1 of 400 samples the interval (0.0095) is shorter than the point's glyph, which hid it.
  interval.caps = true;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double y = static_cast<double>(rows.size() - i);  // the first criterion on top
    const auto& p = *rows[i].second;
    interval.x.insert(interval.x.end(), {p["wilson95_low"].get<double>(), p["wilson95_high"].get<double>(), NAN});
    interval.y.insert(interval.y.end(), {y, y, NAN});
    point.x.push_back(p["probability"].get<double>());
    point.y.push_back(y);
    f.y_names.emplace_back(y, rows[i].first);
  }
  f.series.push_back(std::move(interval));
  f.series.push_back(std::move(point));
  std::string text;
  for (const auto& [name, p] : rows) text += fmt::format("{}{}: {}", text.empty() ? "" : "; ", name, probability_text(*p));
  f.caption = fmt::format("Success per criterion over the samples ({}): {}.", grid_point_name(g0), text);
  return f;
}

// Tornado figures for the first grid point: one bar per input, its Spearman ρ with the result, largest on top,
// the input named on the axis; the grey band is where |ρ| < 1.96/√(n−1), the 95 % range of ρ between independent
// variables (its large-n standard error 1/√(n−1)): a bar inside it is not evidence of an influence.
std::vector<report::Figure> tornado_figures(const nlohmann::json& s, const std::vector<std::string>& headline) {
  std::vector<report::Figure> out;
  const auto& g0 = s["groups"].front();
  int k = 0;
  for (const auto& c : headline) {
    if (!g0["sensitivity"].contains(c)) continue;
    std::vector<std::pair<std::string, double>> bars;
    for (auto it = g0["sensitivity"][c].begin(); it != g0["sensitivity"][c].end(); ++it)
      if (it.value().is_number()) bars.emplace_back(it.key(), it.value().get<double>());
    if (bars.empty()) continue;
    std::stable_sort(bars.begin(), bars.end(), [](const auto& a, const auto& b) { return std::abs(a.second) < std::abs(b.second); });
    const auto& st = g0["columns"][c];
    const double n = static_cast<double>(st.contains("quantile_rows") ? st["quantile_rows"].get<std::size_t>()
                                                                       : st["n"].get<std::size_t>());
    const double noise = kZ95 / std::sqrt(std::max(1.0, n - 1));
    report::Figure f;
    f.id = fmt::format("tornado_{}", ++k);
    const std::string label = sweep_column_label(c);
    f.title = "Sensitivity of " + label;
    f.x_label = "Spearman rank correlation with the result";
    std::string within;
    for (std::size_t i = 0; i < bars.size(); ++i)
      if (std::abs(bars[i].second) < noise) within += fmt::format("{}`{}`", within.empty() ? "" : ", ", bars[i].first);
    // Series from the top bar down, so that the legend's entries stand in the bars' order.
    for (std::size_t i = bars.size(); i-- > 0;) {
      const double y = static_cast<double>(i + 1), r = bars[i].second;
      f.series.push_back({fmt::format("ρ = {}{}", report::num(r, 3), std::abs(r) >= noise ? "" : " (within noise)"),
                          {0, r, r, 0, 0}, {y - 0.35, y - 0.35, y + 0.35, y + 0.35, y - 0.35}, false});
      f.y_names.emplace_back(y, sweep_column_label(bars[i].first));
    }
    const double top = static_cast<double>(bars.size()) + 0.6;
    f.bands.push_back({fmt::format("noise: |ρ| < {} (independent, 95 %)", report::num(noise, 2)), {-noise, noise},
                       {0.4, 0.4}, {top, top}, 7});
    f.markers.push_back({report::Marker::Axis::x, 0.0, "ρ = 0"});
    f.caption = fmt::format(
        "Spearman ρ of each dispersed input with `{}` ({}, n = {}). The grey band is |ρ| < 1.96/√(n − 1) = {}: the "
        "95 % range of ρ between independent variables; {}.", c, grid_point_name(g0), static_cast<std::size_t>(n),
        report::num(noise, 2),
        within.empty() ? "every input lies outside it" : "inside it (no evidence of an influence): " + within);
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace dtes::cli::detail
