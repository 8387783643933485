// Statistics of a dispersion sweep, computed from its CSV table alone (a merge of shards gives the same summary):
// per column mean, standard deviation, 5/50/95 % quantiles with distribution-free 95 % intervals, Spearman rank
// correlations of every dispersed input with every result, success probabilities with Wilson intervals; and the
// report section that shows them (statistics table, success table, tornado figures).
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <sstream>

#include "dtes/cli/dispersion.hpp"
#include "dtes/cli/registry.hpp"
#include "dtes/cli/sweep.hpp"
#include "dtes/io.hpp"
#include "sweep_figures.hpp"
#include "sweep_grid.hpp"

namespace dtes::cli {

namespace {

// The summary's criteria ("tension_margin>=2 survival.accumulating>=0.9", machine-read by the success figure) in
// the report's typography: "tension_margin ≥ 2, survival.accumulating ≥ 0.9".
std::string readable_criteria(const std::string& criteria) {
  std::istringstream in(criteria);
  std::string word, out;
  while (in >> word) {
    // The criterion's name is what the user writes after --success (`tension_margin`): a code span.
    if (auto at = word.find(">="); at != std::string::npos) word = "`" + word.substr(0, at) + "` ≥ " + word.substr(at + 2);
    else word = "`" + word + "`";
    out += (out.empty() ? "" : ", ") + word;
  }
  return out;
}


constexpr double kZ95 = 1.959963984540054;  // two-sided 95 % standard normal quantile

std::vector<double> ranks(const std::vector<double>& v) {
  std::vector<std::size_t> idx(v.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (std::size_t i = 0; i < idx.size();) {
    std::size_t e = i;
    while (e + 1 < idx.size() && v[idx[e + 1]] == v[idx[i]]) ++e;
    const double avg = 0.5 * static_cast<double>(i + e) + 1;  // ties: their average rank
    for (std::size_t k = i; k <= e; ++k) r[idx[k]] = avg;
    i = e + 1;
  }
  return r;
}

nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json column_statistics(std::vector<double> v) {  // a copy: sorted here
  std::sort(v.begin(), v.end());
  const double n = static_cast<double>(v.size());
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / n;
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  // One value has no spread: its sd (and the mean's error) is undefined, null, not 0.
  const double sd = v.size() > 1 ? std::sqrt(ss / (n - 1)) : NAN;
  nlohmann::json j = {{"n", v.size()}, {"mean", mean}, {"sd", finite_or_null(sd)},
                      {"mean_error", finite_or_null(sd / std::sqrt(n))}, {"min", v.front()}, {"max", v.back()}};
  for (double p : {0.05, 0.5, 0.95}) {  // an unbounded side (too few samples) is null, and so is the error
    const QuantileEstimate q = quantile_estimate(v, p);
    j[fmt::format("q{:02.0f}", p * 100)] = {{"value", q.value}, {"low", finite_or_null(q.low)},
                                            {"high", finite_or_null(q.high)},
                                            {"error", finite_or_null(0.5 * (q.high - q.low))}};
  }
  return j;
}

}  // namespace

std::optional<std::filesystem::path> summary_path_for(const std::string& csv) {
  const std::filesystem::path p(csv);
  std::error_code ec;
  if (std::filesystem::exists(p, ec) && !std::filesystem::is_regular_file(p, ec)) return std::nullopt;  // a device
  return std::filesystem::path(p).replace_extension(".summary.json");
}

std::vector<std::string> headline_sweep_columns() {
  std::vector<std::string> c;
  for (const auto& d : analysis_registry()) c.insert(c.end(), d.sweep_columns.begin(), d.sweep_columns.end());
  return c;
}

double quantile_sorted(const std::vector<double>& x, double p) {
  if (x.empty()) return NAN;
  const double h = (static_cast<double>(x.size()) - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, x.size() - 1);
  return x[lo] + (h - static_cast<double>(lo)) * (x[hi] - x[lo]);
}

namespace {

// P(lo ≤ B ≤ hi) for B ~ Binomial(n, p), 0 ≤ lo ≤ hi ≤ n, summed in log space (n up to kSummaryExactRows).
double binomial_mass(double n, double p, double lo, double hi) {
  double mass = 0;
  for (double k = lo; k <= hi; ++k)
    mass += std::exp(std::lgamma(n + 1) - std::lgamma(k + 1) - std::lgamma(n - k + 1) + k * std::log(p) +
                     (n - k) * std::log1p(-p));
  return mass;
}

}  // namespace

QuantileEstimate quantile_estimate(const std::vector<double>& x, double p) {
  QuantileEstimate q{p, quantile_sorted(x, p), NAN, NAN};
  if (x.empty()) return q;
  const double n = static_cast<double>(x.size()), half = kZ95 * std::sqrt(n * p * (1 - p));
  // 1-based ranks l = ⌊np − half⌋, u = ⌈np + half⌉ + 1 (the count below the quantile is Binomial(n, p)),
  // clamped to the sample.
  const double l = std::clamp(std::floor(n * p - half), 1.0, n), u = std::clamp(std::ceil(n * p + half) + 1, 1.0, n);
  // [x_(l), x_(u)] holds the quantile when l ≤ B ≤ u − 1, B the count below it. The normal approximation (and the
  // clamp) fall short of 95 % for few samples (3 samples: [x_(1), x_(2)] for 5 % holds it 14 % of the time), so the
  // ranks widen within the sample, the side with more missing mass first, until the exact binomial coverage is
  // 95 %; short of it at x_(1) and x_(n), a side is left unbounded (NaN: null in the summary), the side with more
  // missing mass first. 5 and 95 % are bounded on both sides from n = 59, the median from n = 6.
  double lo = l, hi = u - 1;  // the counts B covered (lo = 0 / hi = n: that side unbounded)
  double coverage = binomial_mass(n, p, lo, hi);
  while (coverage < 0.95 && (lo > 0 || hi < n)) {
    const double below = binomial_mass(n, p, 0, lo - 1), above = binomial_mass(n, p, hi + 1, n);
    const bool inside = lo > 1 || hi < n - 1;  // a side can still widen to another order statistic
    const bool lower = inside ? lo > 1 && (below >= above || hi >= n - 1) : lo > 0 && (below >= above || hi >= n);
    if (lower) {
      --lo;
      coverage += binomial_mass(n, p, lo, lo);
    } else {
      ++hi;
      coverage += binomial_mass(n, p, hi, hi);
    }
  }
  const auto rank = [&](double r) { return static_cast<std::size_t>(r) - 1; };
  if (lo > 0) q.low = x[rank(lo)];
  if (hi < n) q.high = x[rank(hi + 1)];
  return q;
}

double spearman(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size() || x.size() < 3) return NAN;
  const auto rx = ranks(x), ry = ranks(y);
  const double m = (static_cast<double>(x.size()) + 1) / 2;  // mean rank, ties or not
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (rx[i] - m) * (ry[i] - m);
    sxx += (rx[i] - m) * (rx[i] - m);
    syy += (ry[i] - m) * (ry[i] - m);
  }
  if (sxx == 0 || syy == 0) return NAN;
  return sxy / std::sqrt(sxx * syy);
}

Proportion wilson_interval(std::size_t k, std::size_t n) {
  Proportion r;
  r.successes = k;
  r.n = n;
  if (n == 0) return r;
  const double nn = static_cast<double>(n), p = static_cast<double>(k) / nn, z2 = kZ95 * kZ95;
  const double centre = (p + z2 / (2 * nn)) / (1 + z2 / nn);
  const double half = kZ95 / (1 + z2 / nn) * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn));
  r.p = p;
  r.low = k == 0 ? 0.0 : std::max(0.0, centre - half);  // exact ends (rounding would leave 2e-19)
  r.high = k == n ? 1.0 : std::min(1.0, centre + half);
  return r;
}

// One column of the current grid point: its values of the first kSummaryExactRows rows, and running moments,
// extremes and the count of 1s over all of them.
struct DispersionSummaryBuilder::Column {
  std::vector<double> kept;
  std::size_t n = 0, ones = 0;
  double sum = 0, compensation = 0;  // Neumaier's compensated sum
  double welford_mean = 0, welford_m2 = 0, min = INFINITY, max = -INFINITY;
  std::optional<double> first_row;  // an axis's value (the group's first row)
  void add(double x, bool keep) {
    if (keep) kept.push_back(x);
    ++n;
    ones += x == 1.0;
    const double t = sum + x;
    compensation += std::abs(sum) >= std::abs(x) ? (sum - t) + x : (x - t) + sum;
    sum = t;
    const double d = x - welford_mean;
    welford_mean += d / static_cast<double>(n);
    welford_m2 += d * (x - welford_mean);
    min = std::min(min, x);
    max = std::max(max, x);
  }
};

DispersionSummaryBuilder::DispersionSummaryBuilder(const SweepTable& t) : columns_(t.columns), samples_(t.samples) {
  std::set<std::string> axes, inputs;
  for (const auto& v : t.vary) axes.insert(v.substr(0, v.find('=')));
  for (const auto& s : t.sample) {
    input_order_.push_back(s.substr(0, s.find('=')));
    inputs.insert(input_order_.back());
  }
  for (const auto& c : columns_) {
    is_axis_.push_back(axes.count(c) > 0);
    is_input_.push_back(inputs.count(c) > 0);
  }
  out_ = {{"schema", "dtes-dispersion-summary/1"},
          {"fingerprint", t.fingerprint},
          {"samples", t.samples},
          {"design", t.design == "lhs" ? "latin_hypercube" : "monte_carlo"},
          {"seed", t.seed},
          {"inputs", t.sample},
          {"vary", t.vary},
          {"success_criteria", t.success},
          {"methods",
           {{"quantile", "Hyndman-Fan type 7 (linear between order statistics, NumPy's default)"},
            {"quantile_interval", "distribution-free 95 % order-statistic interval, ranks n*p -/+ "
                                  "1.96*sqrt(n*p*(1-p)) rounded outward (Conover 1999, 3.2), widened until its "
                                  "exact binomial coverage is 95 %; a side that would lie beyond the sample's "
                                  "extremes is null (too few samples: 5 and 95 % are bounded from n = 59, the "
                                  "median from n = 6); error = half its width (null with a side null); "
                                  "conservative under LHS"},
            {"sd", "sample standard deviation (divisor n - 1); null for a column with one value"},
            {"mean_error", "sd / sqrt(n)"},
            {"sensitivity", "Spearman rank correlation (average ranks for ties)"},
            {"success", "Wilson score 95 % interval"}}}};
  acc_.resize(columns_.size());
  for (const auto& c : headline_sweep_columns()) headline_.insert(c);
}

DispersionSummaryBuilder::~DispersionSummaryBuilder() = default;

void DispersionSummaryBuilder::add(const std::vector<std::string>& row) {
  if (samples_ == 0 || row.empty()) return;
  const std::size_t g = std::stoull(row[0]) / samples_;  // point p belongs to grid point p / N
  if (group_rows_ > 0 && g != group_) close_group();
  group_ = g;
  const bool keep = group_rows_ < kSummaryExactRows;
  ++group_rows_;
  for (std::size_t c = 1; c < columns_.size() && c < row.size(); ++c) {
    double x;
    if (!detail::parse_cell(row[c], x)) continue;
    if (group_rows_ == 1) acc_[c].first_row = x;
    if (!is_axis_[c]) acc_[c].add(x, keep);
  }
}

void DispersionSummaryBuilder::close_group() {
  const bool exact = group_rows_ <= kSummaryExactRows;
  beyond_exact_ = beyond_exact_ || !exact;
  nlohmann::json group = {{"grid_point", group_}, {"rows", group_rows_}};
  nlohmann::json where = nlohmann::json::object(), stats = nlohmann::json::object(),
                 success = nlohmann::json::object(), sens = nlohmann::json::object();
  std::map<std::string, const std::vector<double>*> by_input;  // input pointer -> values, row-aligned
  const std::size_t kept_rows = std::min(group_rows_, kSummaryExactRows);
  for (std::size_t c = 1; c < columns_.size(); ++c) {
    const std::string& name = columns_[c];
    Column& a = acc_[c];
    if (name == "sample") continue;
    if (is_axis_[c]) {
      if (a.first_row) where[name] = *a.first_row;
      continue;
    }
    if (a.n == 0) continue;
    if (name.rfind("success.", 0) == 0) {
      const Proportion p = wilson_interval(exact ? static_cast<std::size_t>(std::count(a.kept.begin(), a.kept.end(), 1.0)) : a.ones, a.n);
      success[name] = {{"successes", p.successes}, {"n", p.n}, {"probability", p.p},
                       {"wilson95_low", p.low}, {"wilson95_high", p.high}};
      continue;
    }
    stats[name] = column_statistics(a.kept);
    if (headline_.count(name)) {  // the distribution figure's CDF: the percentiles 0, 1, ..., 100 %
      std::vector<double> sorted = a.kept;
      std::sort(sorted.begin(), sorted.end());
      nlohmann::json pct = nlohmann::json::array();
      for (int k = 0; k <= 100; ++k) pct.push_back(quantile_sorted(sorted, k / 100.0));
      stats[name]["percentiles"] = pct;
    }
    if (!exact) {  // the moments and extremes of every sample; the quantiles of the kept ones
      const double n = static_cast<double>(a.n);
      const double sd = a.n > 1 ? std::sqrt(a.welford_m2 / (n - 1)) : NAN;
      stats[name].update({{"n", a.n}, {"mean", (a.sum + a.compensation) / n}, {"sd", finite_or_null(sd)},
                          {"mean_error", finite_or_null(sd / std::sqrt(n))}, {"min", a.min}, {"max", a.max},
                          {"quantile_rows", a.kept.size()}});
    }
    if (is_input_[c]) {
      stats[name]["role"] = "input";
      by_input[name] = &a.kept;
      continue;
    }
    // Sensitivities: only for result cells present in every row, against the inputs (all present).
    if (a.n != group_rows_ || a.kept.size() != kept_rows || !stats[name]["sd"].is_number() ||
        stats[name]["sd"].get<double>() == 0)
      continue;
    nlohmann::json rho = nlohmann::json::object();
    for (const auto& in : input_order_)
      if (by_input.count(in)) rho[in] = finite_or_null(spearman(*by_input[in], a.kept));
    if (!rho.empty()) sens[name] = rho;
  }
  group["grid"] = where;
  group["columns"] = stats;
  group["sensitivity"] = sens;
  group["success"] = success;
  groups_.push_back(group);
  acc_.assign(columns_.size(), Column{});
  group_rows_ = 0;
}

nlohmann::json DispersionSummaryBuilder::finish() {
  if (samples_ == 0) return out_;
  if (group_rows_ > 0) close_group();
  if (beyond_exact_)
    out_["methods"]["large_samples"] = fmt::format(
        "beyond {} samples of a grid point: n, mean (compensated sum), sd (Welford), min, max and success counts of "
        "every sample; quantiles, their intervals and Spearman rho of the first {} samples (quantile_rows)",
        kSummaryExactRows, kSummaryExactRows);
  out_["groups"] = groups_;
  return out_;
}

nlohmann::json dispersion_summary(const SweepTable& t) {
  DispersionSummaryBuilder b(t);
  if (t.samples == 0) return b.finish();
  // A grid point's rows together (in table order within it), whatever order the table has them in.
  std::vector<std::size_t> order(t.rows.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::stoull(t.rows[a][0]) / t.samples < std::stoull(t.rows[b][0]) / t.samples;
  });
  for (std::size_t r : order) b.add(t.rows[r]);
  return b.finish();
}

report::Document study_report(const SweepSpec& spec, const SweepTable& t, const nlohmann::json& mission,
                              const std::string& name, const nlohmann::json* summary, const StudyNotes& notes) {
  report::Document d;
  d.title = fmt::format("{}: {}", summary ? "Dispersion study" : "Trade study", name);
  d.sections.push_back(summary ? dispersion_section(*summary, headline_sweep_columns(), notes)
                               : sweep_section(spec, t, mission, notes));
  return d;
}

namespace {

// A grid of dispersed studies: the 5/50/95 % quantiles of each headline result against the first --vary axis,
// one set of lines per combination of the other axes.
std::vector<report::Figure> quantile_figures(const nlohmann::json& s, const std::vector<std::string>& headline) {
  std::vector<report::Figure> out;
  const auto& groups = s["groups"];
  const std::string x_axis = s["vary"][0].get<std::string>().substr(0, s["vary"][0].get<std::string>().find('='));
  int fig = 0;
  for (const auto& c : headline) {
    std::map<std::string, std::array<report::Series, 3>> lines;
    std::vector<std::string> order;
    for (const auto& g : groups) {
      if (!g["columns"].contains(c) || !g["grid"].contains(x_axis)) continue;
      std::string others;
      for (auto it = g["grid"].begin(); it != g["grid"].end(); ++it)
        if (it.key() != x_axis)
          others += fmt::format("{}{}={}", others.empty() ? "" : ", ", it.key(), report::num(it.value().get<double>()));
      if (!lines.count(others)) {
        order.push_back(others);
        const char* names[] = {"5 %", "median", "95 %"};
        for (int q = 0; q < 3; ++q) lines[others][q].name = (others.empty() ? "" : others + ": ") + names[q];
      }
      const char* keys[] = {"q05", "q50", "q95"};
      for (int q = 0; q < 3; ++q) {
        lines[others][q].x.push_back(g["grid"][x_axis].get<double>());
        lines[others][q].y.push_back(g["columns"][c][keys[q]]["value"].get<double>());
      }
    }
    if (order.empty()) continue;
    report::Figure f;
    f.id = fmt::format("dispersion_{}", ++fig);
    f.title = sweep_column_label(c) + " (5, 50, 95 %)";
    f.x_label = sweep_column_label(x_axis);
    f.y_label = sweep_column_label(c);
    f.log_x = s["vary"][0].get<std::string>().find("=log:") != std::string::npos;  // a geometric axis
    for (const auto& o : order)
      for (auto& line : lines[o]) f.series.push_back(line);
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace

report::Section dispersion_section(const nlohmann::json& s, const std::vector<std::string>& headline,
                                   const StudyNotes& notes) {
  report::Section sec{"Dispersion", {}};
  std::string inputs;
  for (const auto& i : s["inputs"]) inputs += fmt::format("{}`{}`", inputs.empty() ? "" : ", ", i.get<std::string>());
  sec.paragraph(fmt::format(
      "{} samples per grid point ({}, seed {}) over {}. Each sample is the mission with those inputs drawn; the "
      "sample's values are a function of (seed, sample index, input index) only. Statistics per column are in "
      "the summary JSON beside the CSV.",
      s["samples"].get<std::size_t>(),
      s["design"] == "latin_hypercube" ? "Latin hypercube" : "plain Monte Carlo", s["seed"].get<std::uint64_t>(),
      inputs));
  sec.note("Quantiles: Hyndman-Fan type 7; their ± is half the distribution-free 95 % order-statistic interval "
           "(Conover 1999 §3.2; conservative under Latin hypercube). Sensitivity: Spearman rank correlation. "
           "Success probabilities: Wilson score 95 % interval. Success criteria: " +
           readable_criteria(s["success_criteria"].get<std::string>()) + ".");
  if (!s.contains("groups")) return sec;
  const auto& groups = s["groups"];
  // A null (an sd of one value, an interval side beyond the sample's extremes) is "n/a", and a note says why.
  bool any_unavailable = false;
  auto num_or_na = [&](const nlohmann::json& v, int digits) {
    if (v.is_number()) return report::num(v.get<double>(), digits);
    any_unavailable = true;
    return std::string("n/a");
  };
  auto pm = [&](const nlohmann::json& q) {
    return fmt::format("{} ± {}", report::num(q["value"].get<double>()), num_or_na(q["error"], 2));
  };
  // Statistics per grid point (the first kTables; the summary JSON has every one), then one success table.
  constexpr std::size_t kTables = 8;
  report::Table success;
  success.caption = "Mission success: probability and Wilson 95 % interval per criterion";
  success.header = {"grid point", "criterion", "successes / samples", "probability", "Wilson 95 %"};
  for (std::size_t gi = 0; gi < groups.size(); ++gi) {
    const auto& g = groups[gi];
    for (auto it = g["success"].begin(); it != g["success"].end(); ++it) {
      const auto& p = it.value();
      success.rows.push_back({detail::grid_point_name(g), it.key(),
                              fmt::format("{} / {}", p["successes"].get<std::size_t>(), p["n"].get<std::size_t>()),
                              report::num(p["probability"].get<double>()),
                              fmt::format("{} – {}", report::num(p["wilson95_low"].get<double>()),
                                          report::num(p["wilson95_high"].get<double>()))});
    }
    if (gi >= kTables) continue;
    report::Table tab;
    tab.caption = "Statistics of the dispersed inputs and headline results (" + detail::grid_point_name(g) + ")";
    tab.header = {"column", "mean ± error", "sd", "5 %", "50 %", "95 %"};
    std::vector<std::string> cols;  // the dispersed inputs in their order, then the headline results
    for (const auto& i : s["inputs"]) cols.push_back(i.get<std::string>().substr(0, i.get<std::string>().find('=')));
    cols.insert(cols.end(), headline.begin(), headline.end());
    for (const auto& c : cols) {
      if (!g["columns"].contains(c)) continue;
      const auto& st = g["columns"][c];
      tab.rows.push_back({c, fmt::format("{} ± {}", report::num(st["mean"].get<double>()), num_or_na(st["mean_error"], 2)),
                          num_or_na(st["sd"], 4), pm(st["q05"]), pm(st["q50"]), pm(st["q95"])});
    }
    sec.table(std::move(tab));
  }
  if (any_unavailable)
    sec.note("n/a: too few values for the number (one value has no sd; a quantile's 95 % interval needs n ≥ 59 for "
             "5 and 95 %, n ≥ 6 for the median, else a side is unbounded: null in the summary JSON).");
  if (groups.size() > kTables)
    sec.paragraph(fmt::format("Statistics tables for the first {} of {} grid points; the summary JSON has every one.",
                              kTables, groups.size()));
  if (!success.rows.empty()) sec.table(std::move(success));
  // A criterion whose analysis gave nothing to test (compliance before the lifetime module reports it, a survival
  // model not run) has no flag column: say so rather than let "success.all" look complete.
  std::string missing;
  std::istringstream criteria(s["success_criteria"].get<std::string>());
  for (std::string c; criteria >> c;) {
    const std::string name = c.substr(0, c.find_first_of(".>"));
    const std::string column = "success." + (name == "lifetime_days" ? std::string("lifetime") : name);
    if (name != "none" && !groups.front()["success"].contains(column))
      missing += fmt::format("{}{}", missing.empty() ? "" : ", ", c);
  }
  if (!missing.empty())
    sec.note(fmt::format("Not evaluated (the results carry nothing to test it on): {}; success.all is the AND of "
                         "the criteria evaluated.", missing));
  // The figures: each headline result's distribution with its success threshold, the success probabilities, the
  // quantiles over a grid, the tornado of sensitivities (dispersion_figures.cpp).
  for (auto& f : detail::distribution_figures(s, headline, notes)) sec.figure(std::move(f));
  if (auto f = detail::success_figure(s)) sec.figure(std::move(*f));
  if (groups.size() > 1 && !s["vary"].empty())
    for (auto& f : quantile_figures(s, headline)) sec.figure(std::move(f));
  for (auto& f : detail::tornado_figures(s, headline)) sec.figure(std::move(f));
  return sec;
}

}  // namespace dtes::cli
