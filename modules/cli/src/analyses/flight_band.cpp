// Registry entry for the model's band against a flight (/deployment/observed/model_band; flight_band.hpp): the
// deployment rerun over a sample of the reconstruction's uncertain inputs, each flight fact placed in the band.
#include "dtes/cli/analyses/flight_band.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

#include "dtes/cli/dispersion.hpp"
#include "dtes/cli/registry.hpp"
#include "dtes/cli/schema_help.hpp"
#include "dtes/input_wording.hpp"
#include "dtes/integers.hpp"
#include "dtes/parallel.hpp"

namespace dtes::cli {

using report::num;

namespace {

constexpr const char* kBandPath = "/deployment/observed/model_band";
// Fewer samples make the 5 and 95 % points the extreme samples themselves (quantile_sorted interpolates between
// order statistics: with n samples the 5 % point needs 0.05 (n − 1) ≥ 1, n ≥ 21).
constexpr long long kMinBandSamples = 21, kMaxBandSamples = 10'000;

SampleDesign design_of(const FlightBandSettings& s) {
  SampleDesign d;
  for (const std::string& spec : s.inputs) d.inputs.push_back(parse_dispersed_input(spec));
  d.samples = s.samples;
  d.seed = s.seed;
  d.design = s.latin_hypercube ? SampleDesignKind::latin_hypercube : SampleDesignKind::monte_carlo;
  return d;
}

const nlohmann::json* band_input(const Mission& m) {
  const nlohmann::json::json_pointer p(kBandPath);
  return m.document.contains(p) ? &m.document.at(p) : nullptr;
}

// The mission sample j runs: the deployment and what it reads (orbit, bodies, tether), the sampled inputs set, no
// band of its own and no stability maps. The other analyses' sections are dropped (the registry's, not a list).
Mission band_mission(const Mission& m, const SampleDesign& s, const SamplePlan& plan, std::size_t j) {
  nlohmann::json doc = m.document;
  for (const auto& d : analysis_registry())
    if (d.section != "/deployment" && std::count(d.section.begin(), d.section.end(), '/') == 1)
      doc.erase(d.section.substr(1));
  doc["deployment"]["observed"].erase("model_band");
  doc["deployment"].erase("stability");
  std::string where;
  for (std::size_t k = 0; k < s.inputs.size(); ++k) {
    const double v = plan.value(j, k);
    doc[nlohmann::json::json_pointer(s.inputs[k].pointer)] = v;
    where += fmt::format("{}{}={:.10g}", k == 0 ? "" : ", ", s.inputs[k].pointer, v);
  }
  try {
    return parse_mission(std::move(doc), m.source, m.common.mission_dir);
  } catch (const InputError& e) {
    throw InputError(m.source, kBandPath, fmt::format("sample {} ({}): {}", j, where, e.what()));
  }
}

FlightBandSettings parse_band(const Mission& m, const nlohmann::json& j) {
  JsonObject o(j, kBandPath);
  FlightBandSettings s;
  std::vector<DispersedInput> inputs;
  const std::vector<std::string> specs = o.string_array(
      "sample", Doc{"the reconstruction's uncertain inputs, each \"POINTER=DIST\" as `dtes sweep --sample` takes "
                    "(normal:MU:SIGMA, lognormal:MEDIAN:FACTOR, uniform:A:B, triangular:A:MODE:B, choice:[a,b])"});
  for (std::size_t k = 0; k < specs.size(); ++k) {
    const std::string at = fmt::format("{}/sample/{}", kBandPath, k);
    try {
      inputs.push_back(parse_dispersed_input(specs[k]));
    } catch (const InputError& e) {
      throw InputError(m.source, at, wording::in_file_entry(e));
    }
    const std::string& ptr = inputs.back().pointer;
    const nlohmann::json::json_pointer jp(ptr);
    if (ptr.rfind("/deployment/observed", 0) == 0)
      throw InputError(m.source, at, fmt::format("{} is the flight's record, not an input of the model", ptr));
    if (!m.document.contains(jp) || !m.document.at(jp).is_number())
      throw InputError(m.source, at, fmt::format("{}: expected a number the mission gives (the band varies the "
                                                 "mission's own inputs)", ptr));
    for (std::size_t i = 0; i < k; ++i)
      if (inputs[i].pointer == ptr) throw InputError(m.source, at, fmt::format("{} is sampled twice", ptr));
  }
  s.inputs = specs;
  s.samples = static_cast<std::size_t>(
      o.integer_or("samples", 64, kMinBandSamples, kMaxBandSamples, Doc{"deployment runs in the band"}));
  s.seed = static_cast<std::uint64_t>(
      o.integer_or("seed", 1, 0, static_cast<long long>(kMaxSeed), Doc{"the samples' seed"}));
  s.latin_hypercube = o.choice_or("design", {"lhs", "mc"}, "lhs",
                                  Doc{"Latin hypercube (lhs) or plain Monte Carlo (mc) samples"}) == "lhs";
  s.basis = o.string("basis", Doc{"why these inputs and ranges: the reconstruction's assumptions they stand for"});
  o.finish();
  return s;
}

std::string quantity_value(double v, const std::string& unit) { return num(v, 4) + " " + unit; }

// Where the flight stands in the band, in words.
std::string placement(const FlightBandQuantity& q) {
  const Proportion& p = q.at_or_below;
  const std::string ci = fmt::format("95 % interval {}–{} %", num(100 * p.low, 2), num(100 * p.high, 2));
  if (q.upper_bound)
    return fmt::format("the model meets the bound in {} % of the samples ({})", num(100 * p.p, 3), ci);
  const std::string place =
      p.successes == 0 ? "below every sample"
      : p.successes == p.n
          ? "above every sample"
          : fmt::format("at the band's {} % point ({} the 5–95 % band)", num(100 * p.p, 2),
                        q.flight >= q.p05 && q.flight <= q.p95 ? "inside" : "outside");
  const Proportion& w = q.within_precision;
  if (w.n == 0) return place;
  // With a stated precision what counts is how often the model lands within it; the figure's place follows.
  return fmt::format("within the flight's ±{} {} in {} % of the samples (95 % interval {}–{} %); the flight's figure {}",
                     num(q.tolerance), q.unit, num(100 * w.p, 3), num(100 * w.low, 2), num(100 * w.high, 2), place);
}

// The flight is outside the model's band: a bound met by fewer than 5 % of the samples; a figure with a stated
// precision that fewer than 5 % of the samples reach within it; a bare figure outside the 5–95 % band.
bool outside_band(const FlightBandQuantity& q) {
  if (q.upper_bound) return q.at_or_below.p < 0.05;
  if (q.within_precision.n > 0) return q.within_precision.p < 0.05;
  return q.flight < q.p05 || q.flight > q.p95;
}

void add_band_section(report::Document& doc, const FlightBandResult& b) {
  report::Section& sec = doc.add_section("Deployment against the flight: the model's band");
  report::Table t;
  t.caption = fmt::format("The flight's facts in the model's band ({} deployment runs, {} design, seed {})",
                          b.settings.samples, b.settings.latin_hypercube ? "Latin-hypercube" : "Monte Carlo",
                          b.settings.seed);
  t.header = {"quantity", "flight", "model (the mission's run)", "model 5 / 50 / 95 %", "the flight in the band"};
  for (const FlightBandQuantity& q : b.quantities)
    t.rows.push_back({q.quantity, q.flight_text,
                      quantity_value(q.nominal, q.unit),
                      fmt::format("{} / {} / {} {}", num(q.p05, 4), num(q.p50, 4), num(q.p95, 4), q.unit),
                      placement(q)});
  if (!b.flight_outcome.empty())
    t.rows.push_back({"deployment verdict", b.flight_outcome, "",
                      fmt::format("nominal {}, marginal {}, fails {} of {}", b.nominal, b.marginal, b.fails,
                                  b.settings.samples),
                      b.outcome_matched.n == 0
                          ? std::string("not compared: the flight informs no verdict criterion")
                          : fmt::format("on what the flight informs ({}), the flight's outcome in {} % of the samples "
                                        "(95 % interval {}–{} %)",
                                        b.informed_criteria, num(100 * b.outcome_matched.p, 3),
                                        num(100 * b.outcome_matched.low, 2), num(100 * b.outcome_matched.high, 2))});
  sec.table(t);
  const std::string inputs = fmt::format("{}", fmt::join(b.settings.inputs, ", "));
  sec.note(fmt::format("Model band (/deployment/observed/model_band): the deployment rerun with the reconstruction's "
                       "uncertain inputs drawn as {}; basis: {}. A value's place is the fraction of samples at or "
                       "below the flight's value; a bound's, the fraction that meets it (Wilson 95 % intervals).",
                       inputs, b.settings.basis));
}

nlohmann::json proportion_json(const Proportion& p) {
  return {{"successes", p.successes}, {"n", p.n}, {"p", p.p}, {"low", p.low}, {"high", p.high}};
}

nlohmann::json band_json(const FlightBandResult& b) {
  nlohmann::json q = nlohmann::json::array();
  for (const FlightBandQuantity& x : b.quantities)
    q.push_back({{"quantity", x.quantity}, {"unit", x.unit}, {"flight", x.flight}, {"upper_bound", x.upper_bound},
                 {"flight_tolerance", x.tolerance}, {"nominal", x.nominal}, {"p05", x.p05}, {"p50", x.p50}, {"p95", x.p95}, {"min", x.min},
                 {"max", x.max}, {"at_or_below_flight", proportion_json(x.at_or_below)},
                 {"within_flight_precision", x.within_precision.n > 0 ? proportion_json(x.within_precision)
                                                                       : nlohmann::json(nullptr)},
                 {"outside_band", outside_band(x)}});
  nlohmann::json j = {{"samples", b.settings.samples}, {"seed", b.settings.seed},
                      {"design", b.settings.latin_hypercube ? "lhs" : "mc"}, {"inputs", b.settings.inputs},
                      {"basis", b.settings.basis}, {"quantities", q},
                      {"verdicts", {{"nominal", b.nominal}, {"marginal", b.marginal}, {"fails", b.fails}}}};
  if (!b.flight_outcome.empty()) {
    j["flight_outcome"] = b.flight_outcome;
    j["informed_criteria"] = b.informed_criteria;
    j["outcome_matched"] = b.outcome_matched.n > 0 ? proportion_json(b.outcome_matched) : nlohmann::json(nullptr);
  }
  return j;
}

FlightBandResult run_band(const Mission& m, const FlightBandSettings& s, const deployment::Result& nominal,
                          const RunContext& ctx) {
  const SampleDesign design = design_of(s);
  const SamplePlan plan(design);
  std::vector<BandSample> samples(s.samples);
  parallel_for(
      s.samples,
      [&](std::size_t j) {
        const Mission mj = band_mission(m, design, plan, j);
        const deployment::Result r = deployment::run(*mj.deployment, mj.common);
        samples[j].facts = r.flight_comparison;
        samples[j].verdict = r.verdict.level;
        if (r.flight_verdict) samples[j].informed_level = r.flight_verdict->model_level;  // run() compared it
      },
      ctx.threads);
  std::vector<std::string> informed;
  if (nominal.flight_verdict)
    for (const auto& c : nominal.flight_verdict->informed)
      informed.push_back(fmt::format("{} from {}", deployment::verdict_criterion_prose(c.criterion),
                                     deployment::informed_by_text(c)));
  return flight_band_statistics(s, nominal, m.deployment->observed->outcome, fmt::format("{}", fmt::join(informed, "; ")),
                                samples);
}

}  // namespace

FlightBandResult flight_band_statistics(const FlightBandSettings& s, const deployment::Result& nominal,
                                        const std::string& flight_outcome, const std::string& informed,
                                        const std::vector<BandSample>& samples) {
  FlightBandResult b;
  b.settings = s;
  b.flight_outcome = flight_outcome;
  b.informed_criteria = informed;
  for (std::size_t i = 0; i < nominal.flight_comparison.size(); ++i) {
    const deployment::FlightComparison& f = nominal.flight_comparison[i];
    FlightBandQuantity q;
    q.quantity = f.quantity;
    q.unit = f.unit;
    q.flight = f.flight;
    q.upper_bound = f.upper_bound();
    q.tolerance = f.upper_bound() ? 0 : f.tolerance;
    q.flight_text = deployment::flight_figure_text(f);
    q.nominal = f.model;
    std::vector<double> x;
    for (const auto& sample : samples)
      for (const auto& c : sample.facts)
        if (c.quantity == f.quantity) x.push_back(c.model);
    std::sort(x.begin(), x.end());
    q.p05 = quantile_sorted(x, 0.05);
    q.p50 = quantile_sorted(x, 0.5);
    q.p95 = quantile_sorted(x, 0.95);
    q.min = x.empty() ? NAN : x.front();
    q.max = x.empty() ? NAN : x.back();
    const auto below = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), f.flight) - x.begin());
    q.at_or_below = wilson_interval(below, x.size());
    if (q.tolerance > 0) {
      // The flight's precision (the nominal row's: one observed block for every sample).
      const auto within = std::count_if(x.begin(), x.end(), [&](double v) { return std::abs(v - f.flight) <= q.tolerance; });
      q.within_precision = wilson_interval(static_cast<std::size_t>(within), x.size());
    }
    b.quantities.push_back(q);
  }
  std::size_t matched = 0, compared = 0;
  for (const BandSample& x : samples) {
    const deployment::VerdictLevel v = x.verdict;
    (v == deployment::VerdictLevel::nominal ? b.nominal : v == deployment::VerdictLevel::marginal ? b.marginal : b.fails)++;
    if (!x.informed_level) continue;
    ++compared;
    if (deployment::verdict_level_name(*x.informed_level) == flight_outcome) ++matched;
  }
  if (!flight_outcome.empty() && compared > 0) b.outcome_matched = wilson_interval(matched, compared);
  return b;
}

AnalysisDescriptor flight_band_descriptor() {
  AnalysisDescriptor d;
  d.section = kBandPath;
  d.command = "flight-band";
  d.summary = "The model's band against a flight: the deployment rerun over a sample of the reconstruction's "
              "uncertain inputs, each flight fact placed in the band (percentile, or the probability of meeting a "
              "bound), the flight's outcome among the samples' verdicts on the criteria it informs.";
  d.usage = "[--json]           the deployment over the reconstruction's uncertain inputs against the flight";
  // Its settings sit in /deployment/observed (the deployment module keeps the key for it).
  d.parse = [](Mission& m, JsonObject&) {
    if (const nlohmann::json* j = band_input(m); j && m.deployment && m.deployment->observed) {
      m.flight_band = parse_band(m, *j);
      const SampleDesign design = design_of(*m.flight_band);
      band_mission(m, design, SamplePlan(design), 0);  // a bad draw fails at load
    }
  };
  d.present = [](const Mission& m) { return m.flight_band.has_value(); };
  d.needs = [](const Mission&) { return std::vector<Analysis>{Analysis::deployment}; };
  d.run = [](const Mission& m, const RunContext& ctx, Results& r) {
    require_section(m.flight_band.has_value(), m, kBandPath);
    r.flight_band = run_band(m, *m.flight_band, *r.deployment, ctx);
  };
  d.has_result = [](const Results& r) { return r.flight_band.has_value(); };
  d.to_json = [](const Results& r) { return band_json(*r.flight_band); };
  d.report = [](report::Document& doc, const Mission&, const Results& r) { add_band_section(doc, *r.flight_band); };
  d.findings = [](report::Table& t, const Mission&, const Results& r) {
    std::vector<std::string> inside, outside;
    for (const FlightBandQuantity& q : r.flight_band->quantities) (outside_band(q) ? outside : inside).push_back(q.quantity);
    const auto listed = [](const std::vector<std::string>& v) { return v.empty() ? "none" : fmt::format("{}", fmt::join(v, ", ")); };
    t.rows.push_back({"flight in the model's band",
                      fmt::format("reproduced: {}; not reproduced: {}", listed(inside), listed(outside)),
                      fmt::format("{} deployment runs over the reconstruction's uncertain inputs; reproduced: within "
                                  "the flight's stated precision, or a bound met, in at least 5 % of the runs (a "
                                  "figure without a precision: inside the 5–95 % band)",
                                  r.flight_band->settings.samples)});
  };
  d.warnings = [](const Mission&, const Results& r, std::vector<report::Warning>& w) {
    if (!r.flight_band) return;
    for (const FlightBandQuantity& q : r.flight_band->quantities)
      if (outside_band(q))
        w.push_back({"flight_outside_model_band",
                     fmt::format("the model's band does not reproduce the flight's {} ({}): {}", q.quantity,
                                 q.flight_text, placement(q)),
                     kBandPath});
  };
  d.in_sweep_by_default = false;  // dozens of deployments per point
  return d;
}

}  // namespace dtes::cli
