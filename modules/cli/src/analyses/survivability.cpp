// Registry entry for the survivability module: double-tether survival and knot sizing. Its cut rate q comes from
// the mission, or else from the debris analysis (which then runs first, unreported unless asked for).
#include <fmt/format.h>

#include "dtes/cli/registry.hpp"
#include "dtes/cli/schema_help.hpp"
#include "coupled_models.hpp"

namespace dtes::cli {

using report::num;

namespace {
// Debris supplies q when the section does not give it, and the large-particle rate whenever the mission has a
// /debris section and the section does not give that rate.
bool needs_debris(const Mission& m) { return m.survivability && !m.survivability->cuts_per_strand_per_day; }
bool wants_debris(const Mission& m) {
  return needs_debris(m) || (m.survivability && m.debris && !m.survivability->large_particle_cuts_per_day) ||
         (m.survivability && m.survivability->until_reentry && m.debris);
}
// "until_reentry" takes the lifetime (and the decay history) from the lifetime analysis, which then runs first.
bool until_reentry(const Mission& m) { return m.survivability && m.survivability->until_reentry; }

// The environment's bands on the rates the debris module gave (MODEL.md §16): the mission's basis, and the flight
// calibration beside it; a given large-particle rate stays as given. With the mission's rates taken at an environment
// percentile, every survival number says so.
void add_rate_bands(survivability::Settings& s, const debris::Result& d, bool large_given) {
  auto band = [&](const debris::EnvironmentBand& b, std::string name, std::string short_name) {
    survivability::RateBand out{std::move(name), b.description, {}, std::move(short_name)};
    for (std::size_t i = 0; i < debris::kBandPercentiles.size(); ++i)
      out.points.push_back({debris::kBandPercentiles[i], b.cuts_per_day[i],
                            large_given ? *s.large_particle_cuts_per_day : b.pair_cuts_per_day[i]});
    return out;
  };
  const bool calibrated = d.environment && d.environment->basis == debris::EnvironmentBasis::flight_calibration;
  if (d.environment && !calibrated)
    s.rate_bands.push_back(band(*d.environment, fmt::format("environment ({})",
        debris::kEnvironmentBasisNames[static_cast<std::size_t>(d.environment->basis)]), "environment"));
  s.rate_bands.push_back(band(d.calibrated, "flight calibration (k × the model)", "flight calibration"));
  if (d.environment && d.environment->percentile)
    s.rate_basis = calibrated ? fmt::format("flight-calibrated: k = {} (posterior {} %)",
                                            num(d.environment->factor_at_percentile, 3), num(*d.environment->percentile, 3))
                              : fmt::format("environment at its {} % point (K = {})", num(*d.environment->percentile, 3),
                                            num(d.environment->factor_at_percentile, 3));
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
  // Particles larger than the strand separation cut both strands at once: their rate from the same flux.
  const bool large_given = s.large_particle_cuts_per_day.has_value();
  if (!s.large_particle_cuts_per_day && debris_result) {
    s.large_particle_cuts_per_day = debris_result->pair_cuts_per_day;
    s.large_particle_source =
        m.common.tether.strands < 2
            ? std::string("none on one strand: a particle that cuts it is one of its own cuts, already in q")
            : fmt::format("debris module: particles ≥ the strand separation {} mm ({})",
                          num(debris_result->strand_separation_m * 1e3, 3), m.common.tether.strand_separation_source);
  }
  if (!m.survivability->cuts_per_strand_per_day && debris_result) add_rate_bands(s, *debris_result, large_given);
  return s;
}

// Cross-section checks once everything is parsed (what run() would refuse, found by validate).
void check_survivability(const Mission& m) {
  if (until_reentry(m) && !m.lifetime)
    throw InputError::at_pointer("/survivability/mission_days",
                                 fmt::format("\"{}\" needs the orbital lifetime: add a /lifetime section (or give "
                                             "a number of days)", survivability::kUntilReentry));
  if (needs_debris(m) && !m.debris)
    throw InputError::at_pointer("/survivability/cuts_per_strand_per_day",
                                 "missing required field (the mission has no /debris section to compute it from)");
  // With q from the debris module the Monte Carlo's work (trials × expected cuts over mission_days) is known only
  // with the debris cut rate: computed here (cheap) so validate refuses what run() would.
  // (A flux table that does not cover the size range is the debris check's error, reported once, there.)
  if (needs_debris(m) && (m.debris->rule.allow_extrapolation ||
                          debris::covered(m.debris->sources, m.debris->rule, m.common.tether.diameter_m))) {
    const auto& s = *m.survivability;
    const double q = debris::cuts_per_strand_per_day(m.debris->sources, m.debris->rule, m.common.tether.diameter_m,
                                                     m.common.deployed_length_m);
    survivability::check_monte_carlo_work(s.monte_carlo.trials, q * s.cut_rate_profile.integral(s.mission_days),
                                          s.strands, s.monte_carlo.trials_path);
  }
}

}  // namespace

AnalysisDescriptor survivability_descriptor() {
  AnalysisDescriptor d;
  d.section = "/survivability";
  d.command = "survive";
  d.summary = "Double-tether survivability over the mission (accumulating-cut model, per-period model, Monte Carlo) "
              "and the knots needed for the target survival.";
  d.usage = "[--json]             double-tether survivability and knots for the target";
  d.column_labels = {
      {"survivability.per_period.mission_survival", "mission survival, per-period model"},
      {"survivability.accumulating.mission_survival", "mission survival, accumulating-cut model"},
      {"survivability.per_period.knots_for_target", "knots for the target survival, per-period model"},
      {"survivability.accumulating.knots_for_target", "knots for the target survival, accumulating-cut model"},
      {"/survivability/mission_days", "mission duration [days]"}};
  d.parse = [](Mission& m, JsonObject& root) {
    if (auto s = root.optional_object("survivability", section_doc("survivability"))) m.survivability = survivability::parse_settings(*s, m.common);
  };
  d.validate = check_survivability;
  d.present = [](const Mission& m) { return m.survivability.has_value(); };
  d.needs = [](const Mission& m) {
    std::vector<Analysis> n;
    if (wants_debris(m)) n.push_back(Analysis::debris);
    if (until_reentry(m)) n.push_back(Analysis::lifetime);
    return n;
  };
  d.run = [](const Mission& m, const RunContext& ctx, Results& r) {
    require_section(m.survivability.has_value(), m, "/survivability");
    survivability::Settings s = survivability_inputs(m, r.debris);
    if (until_reentry(m)) {
      if (!r.lifetime) throw std::logic_error("survival until re-entry needs the lifetime result");
      coupling::fill_until_reentry(s, coupled_models(m), *r.lifetime);
    }
    survivability::Result result = survivability::run(s, m.common, ctx);
    r.survivability = SurvivabilityRun{std::move(result), std::move(s)};
  };
  d.has_result = [](const Results& r) { return r.survivability.has_value(); };
  d.to_json = [](const Results& r) { return survivability::to_json(*r.survivability); };
  d.report = [](report::Document& doc, const Mission& m, const Results& r) {
    survivability::add_report_section(doc, m.common, r.survivability->settings, *r.survivability);
  };
  d.findings = [](report::Table& t, const Mission&, const Results& r) {
    const auto& sv = *r.survivability;
    auto knots = [](const survivability::ModelResult& mr) {
      return mr.knots_for_target ? fmt::format("{}", *mr.knots_for_target)
                                 : fmt::format("not reachable (best {} % at {})", num(100 * mr.best_survival, 3),
                                               mr.best_knots ? fmt::format("{}", *mr.best_knots) : "n → ∞");
    };
    const std::string cause = fmt::format(
        "common cause: knot hits (ℓ_k = {} mm) and particles ≥ the strand separation ({} per day)",
        num(sv.knot_length_m * 1e3, 3), num(sv.large_particle_cuts_per_day, 3));
    t.rows.push_back({fmt::format("knots for {} % survival{}", num(100 * sv.target),
                                  sv.rate_basis.empty() ? "" : " [" + sv.rate_basis + "]"),
                      fmt::format("accumulating-cut model: {}; per-period model: {}", knots(sv.accumulating), knots(sv.paper)),
                      fmt::format("{}; q from {}; {}", survivability::mission_description(sv), sv.q_source, cause)});
    auto best = [](const survivability::ModelResult& mr) {
      return mr.best_knots ? fmt::format("{} % at {} knots", num(100 * mr.best_survival, 3), *mr.best_knots)
                           : fmt::format("{} % as n → ∞", num(100 * mr.best_survival, 3));
    };
    t.rows.push_back({"best survival over n", fmt::format("accumulating: {}; per-period: {}", best(sv.accumulating),
                                                          best(sv.paper)),
                      "knots are a common cause: each adds lethal hits on itself"});
    const std::string basis = sv.rate_basis.empty() ? "" : " [" + sv.rate_basis + "]";
    for (const auto& band : sv.rate_bands) {  // the environment's 5–95 % range beside the headline
      if (band.cases.size() < 2) continue;
      const auto &worst = band.cases.back(), &best_case = band.cases.front();
      t.rows.push_back({fmt::format("survival with {} knots, {}", sv.knots, band.name),
                        fmt::format("accumulating {} – {} % (survival 5–95 %), knots for target at the environment's "
                                    "{} % point: {}", num(100 * worst.accumulating.mission_survival, 3),
                                    num(100 * best_case.accumulating.mission_survival, 3), num(worst.point.percentile, 3),
                                    knots(worst.accumulating)),
                        band.description});
    }
    t.rows.push_back({fmt::format("survival with {} knots{}", sv.knots, basis),
                      fmt::format("accumulating: {} %; per-period: {} %; Monte Carlo: {}",
                                  num(100 * sv.accumulating.mission_survival, 3), num(100 * sv.paper.mission_survival, 3),
                                  sv.monte_carlo.output.trials > 0
                                      ? fmt::format("{} ± {} %", num(100 * sv.monte_carlo.output.mission_survival, 3),
                                                    num(100 * sv.monte_carlo.output.standard_error, 2))
                                      : std::string("not run")),
                      fmt::format("{} strand{}", sv.strands, sv.strands == 1 ? "" : "s")});
  };
  d.sweep_columns = {"survivability.per_period.mission_survival", "survivability.accumulating.mission_survival",
                     "survivability.accumulating.knots_for_target"};
  return d;
}

}  // namespace dtes::cli
