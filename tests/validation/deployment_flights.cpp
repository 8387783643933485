// Flights flown again (issue #13; FLIGHTS.md, MODEL.md §14): mission_configs/seds2.json (closed-loop reference
// tracking on the barberpole brake), tips.json (passive deployer, open-loop brake schedule), yes2.json (stage 1,
// reference tracking). The bands are the must-show bands against the flight facts each config carries in
// /deployment/observed. Where a config reconstructs or calibrates (its /deployment/law/note), the band checks the
// model with those assumptions, not an independent prediction: TiPS's ejection speed is calibrated to the time.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "dtes/deployment/deployment.hpp"
#include "dtes/report.hpp"
#include "dtes_test.hpp"

using namespace dtes::deployment;

namespace {

struct Flight {
  Settings s;
  dtes::Common c;
  Result r;
};
Flight fly(const std::string& name) {
  nlohmann::json doc = dtes::read_json_file(dtes::test::source_path("mission_configs/" + name).string());
  dtes::JsonObject root(doc, "");
  dtes::JsonObject dep = root.object("deployment");
  Flight f;
  f.s = parse_settings(dep, dtes::Common{});
  f.c = dtes::parse_common(root, deployed_length(f.s));
  f.r = run(f.s, f.c);
  return f;
}
// The mission's /deployment/observed as parsed (no run), after `edit` on the file's JSON.
ObservedDeployment observed_of(const std::string& name, const std::function<void(nlohmann::json&)>& edit = {}) {
  nlohmann::json doc = dtes::read_json_file(dtes::test::source_path("mission_configs/" + name).string());
  if (edit) edit(doc["deployment"]["observed"]);
  dtes::JsonObject root(doc, "");
  dtes::JsonObject dep = root.object("deployment");
  return *parse_settings(dep, dtes::Common{}).observed;
}
// The InputError's message of parsing yes2.json with its observed block edited ("" when it parses).
std::string observed_error(const std::function<void(nlohmann::json&)>& edit) {
  try {
    observed_of("yes2.json", edit);
  } catch (const dtes::InputError& e) {
    return e.what();
  }
  return "";
}
const FlightComparison& row(const Result& r, const std::string& quantity) {
  for (const auto& x : r.flight_comparison)
    if (x.quantity == quantity) return x;
  throw std::runtime_error("no flight comparison row " + quantity);
}
constexpr double kDeg = 180.0 / 3.14159265358979323846;

}  // namespace

TEST(DeploymentFlights, Seds2ReachesItsLengthInOneHour48WithSmallLibrationAndSpeed) {
  // Lorenzini et al. 1996: 19.8 km in 1 h 48 min; libration < 4 deg, final speed < 0.02 m/s.
  const Flight f = fly("seds2.json");
  const Result& r = f.r;
  ASSERT_TRUE(f.s.observed);
  EXPECT_TRUE(std::holds_alternative<ReferenceTrackingLaw>(f.s.closed_loop->law));
  const auto& t = row(r, "deployment time");
  const auto& l = row(r, "final length");
  std::printf("SEDS-2: %.0f s (flight %.0f), %.0f m (flight %.0f), libration after %.2f deg (whole run %.1f), "
              "l̇₀ end %.4f m/s (body l̇ %.4f)\n", t.model, t.flight, l.model, l.flight, r.libration_amplitude_rad * kDeg,
              r.max_libration_rad * kDeg, r.final_exit_velocity_m_s, r.final_length_rate_m_s);
  EXPECT_NEAR(t.model, 6480.0, 0.10 * 6480.0);
  EXPECT_NEAR(l.model, 19800.0, 0.02 * 19800.0);
  EXPECT_LT(r.libration_amplitude_rad * kDeg, 4.0);
  EXPECT_TRUE(row(r, "libration after deployment").within_bound());
  EXPECT_LT(std::abs(r.final_exit_velocity_m_s), 0.02);  // the tether's speed at the deployer (what flew)
  EXPECT_TRUE(row(r, "final tether speed").within_bound());
  EXPECT_EQ(r.slack_events, 0);
  ASSERT_TRUE(r.closed_loop && r.closed_loop->linear);
  EXPECT_TRUE(r.closed_loop->linear->stable);
  EXPECT_LE(r.closed_loop->max_brake_turns, deployer_of(*f.s.closed_loop)->brake_turns_max);
}

TEST(DeploymentFlights, TipsDeploysFourKilometresIn42Minutes) {
  // NRL: 4 km in 42 min. The spool locks when it is empty: that is the model's deployment time.
  const Flight f = fly("tips.json");
  const Result& r = f.r;
  ASSERT_TRUE(r.closed_loop);
  EXPECT_TRUE(r.closed_loop->spool_locked);
  std::printf("TiPS: spool empty at %.0f s (flight 2520 s), final free length %.1f m, libration %.1f deg\n",
              r.t_deployed_s, r.final_free_length_m, r.libration_amplitude_rad * kDeg);
  EXPECT_NEAR(r.t_deployed_s, 2520.0, 0.10 * 2520.0);
  EXPECT_NEAR(row(r, "deployment time").model, r.t_deployed_s, 0.0);
  EXPECT_NEAR(r.final_free_length_m, 4000.0, 1e-6 * 4000.0);  // locked at the spool length
}

TEST(DeploymentFlights, TipsBrakeStartsWhenTheFreeLengthReachesTheSchedulesRamp) {
  // tips.json's schedule brakes from 3 500 m of free length (0 turns until then, a ramp to 3 at 4 000 m): t₁ is
  // when the run's free length reaches 3 500 m, not the law's nominal 2 520 s (it was, before the independent
  // review). The crossing on the 10 s samples, interpolated, is the check; the spool empties after it.
  const Flight f = fly("tips.json");
  const Result& r = f.r;
  double t_cross = std::nan("");
  for (std::size_t i = 1; i < r.samples.size() && std::isnan(t_cross); ++i) {
    const Sample &a = r.samples[i - 1], &b = r.samples[i];
    if (a.free_length_m < 3500.0 && b.free_length_m >= 3500.0)
      t_cross = a.t_s + (b.t_s - a.t_s) * (3500.0 - a.free_length_m) / (b.free_length_m - a.free_length_m);
  }
  ASSERT_FALSE(std::isnan(t_cross));
  std::printf("TiPS: brake starts at %.2f s (free length 3500 m on the samples at %.2f s), spool empty at %.1f s\n",
              r.t_decel_start_s, t_cross, r.closed_loop->t_spool_locked_s);
  EXPECT_NEAR(r.t_decel_start_s, t_cross, 0.5);  // l̇₀ ≈ 1.6 m/s: 0.5 s is under a metre of free length
  EXPECT_GT(r.t_decel_start_s, 1000.0);
  EXPECT_LT(r.t_decel_start_s, r.closed_loop->t_spool_locked_s - 300.0);
}

TEST(DeploymentFlights, Yes2StageOneEndsAt34km) {
  // van der Heide et al. 2009: stage 1 ended at 3.4 km (within ~20 m) with a ~10 deg swing.
  const Flight f = fly("yes2.json");
  const Result& r = f.r;
  const auto& l = row(r, "final length");
  std::printf("YES2 stage 1: %.0f m (flight 3400 m), swing %.1f deg (flight ~10)\n", l.model,
              r.libration_amplitude_rad * kDeg);
  EXPECT_NEAR(l.model, 3400.0, 0.02 * 3400.0);
  EXPECT_LT(r.libration_amplitude_rad * kDeg, 20.0);  // "~10 deg" is a recollection-grade figure: a loose band
  EXPECT_GT(r.libration_amplitude_rad * kDeg, 3.0);
}

// Issue #22: each flight config says how the model's deployment verdict (MODEL.md §6.1) compares with the flight's
// outcome (/deployment/observed/outcome). SEDS-2 flew nominally and the model agrees; TiPS deployed its 4 km, but the
// model's passive deployment ends in a libration far beyond 30° (the flight's post-deployment libration is not in
// FLIGHTS.md), so the model fails it on that criterion — one the flight did not observe (TipsVerdictIsComparedOn...).
TEST(DeploymentFlights, VerdictsBesideTheFlightOutcomes) {
  for (const char* name : {"seds2.json", "tips.json", "yes2.json"}) {
    const Flight f = fly(name);
    ASSERT_TRUE(f.s.observed) << name;
    EXPECT_FALSE(f.s.observed->outcome.empty()) << name;
    std::printf("%s: flight %s, model %s\n", name, f.s.observed->outcome.c_str(), verdict_summary(f.r.verdict).c_str());
    if (std::string(name) == "seds2.json") {
      EXPECT_EQ(f.s.observed->outcome, "nominal");
      EXPECT_EQ(f.r.verdict.level, VerdictLevel::nominal) << verdict_summary(f.r.verdict);
    }
    if (std::string(name) == "tips.json") {
      bool libration_fails = false;
      for (const auto& x : f.r.verdict.reasons)
        libration_fails |= x.criterion == "final_libration" && x.level == VerdictLevel::fails;
      EXPECT_TRUE(libration_fails) << verdict_summary(f.r.verdict);
      EXPECT_GT(f.r.libration_amplitude_rad * kDeg, 30.0);
    }
  }
}

// Independent review: each config against the FLIGHTS.md facts it states. TiPS's 4 km weighed 5.5 kg [Q] (the
// deployer's 1.375 g/m): with solid Spectra's 970 kg/m³ over the 2 mm envelope the tether was 12.2 kg, and the
// lifetime carried that mass. YES2's note assumes a 280 km circular orbit (R = R_eq + 280 km, as the other flights'
// radii are) and a reference that ends at 3.42 km: the radius was 273 km and the note said 3.30 km.
TEST(DeploymentFlights, ConfigsCarryTheFlownMassesAndTheirNotesAssumptions) {
  const Flight tips = fly("tips.json");
  EXPECT_NEAR(tips.c.tether.mass_per_metre_kg_m() * 4000.0, 5.5, 0.001 * 5.5);
  const Flight yes2 = fly("yes2.json");
  EXPECT_NEAR(yes2.c.orbit.radius_m - 6378137.0, 280e3, 1.0);
  const auto* ref = std::get_if<ReferenceTrackingLaw>(&yes2.s.closed_loop->law);
  ASSERT_TRUE(ref);
  // The reference table's integral (trapezoids of the exit speed): 10 + 570 + 2520 + 320 m.
  EXPECT_NEAR(deployed_length(yes2.s).length_m, 3420.0, 1e-9 * 3420.0);
  const double slip = row(yes2.r, "final length").model - 3420.0;
  EXPECT_GT(slip, 5.0);
  EXPECT_LT(slip, 30.0);  // the note's "~17 m"
}

// Each observation carries the precision its source states (FLIGHTS.md; MODEL.md §6.1 "Each observation's
// precision"): YES2's "3.4 km within ~20 m" and "~10° swing" (read as ±1°), SEDS-2's "< 4°" and "< 0.02 m/s" as
// explicit upper bounds, SEDS-2's "19.8 km" with none stated. A bare number keeps its old meaning: a figure, or for
// max_libration_deg and final_speed_m_s an upper bound.
TEST(DeploymentFlights, ObservationsCarryTheirStatedPrecision) {
  using K = ObservedQuantity::Kind;
  const ObservedDeployment y = observed_of("yes2.json");
  EXPECT_EQ(y.final_length_m.kind, K::value);
  EXPECT_EQ(y.final_length_m.value, 3400.0);
  EXPECT_EQ(y.final_length_m.tolerance, 20.0);
  EXPECT_EQ(y.swing_deg.kind, K::value);
  EXPECT_EQ(y.swing_deg.value, 10.0);
  EXPECT_EQ(y.swing_deg.tolerance, 1.0);
  EXPECT_NE(y.swing_deg.reading.find("~10°"), std::string::npos) << y.swing_deg.reading;
  EXPECT_FALSE(y.deployment_time_s.given());
  const ObservedDeployment s = observed_of("seds2.json");
  EXPECT_EQ(s.max_libration_deg.kind, K::upper_bound);
  EXPECT_EQ(s.max_libration_deg.value, 4.0);
  EXPECT_EQ(s.final_speed_m_s.kind, K::upper_bound);
  EXPECT_EQ(s.final_speed_m_s.value, 0.02);
  EXPECT_EQ(s.final_length_m.kind, K::value);
  EXPECT_EQ(s.final_length_m.tolerance, 50.0);  // "19.8 km" read to its 0.1 km
  EXPECT_TRUE(s.final_length_m.has_precision());
  // The bare forms of before: the bound quantities stay bounds, the others figures without precision.
  const ObservedDeployment bare = observed_of("seds2.json", [](nlohmann::json& o) {
    o["max_libration_deg"] = 4;
    o["swing_deg"] = 7;
  });
  EXPECT_EQ(bare.max_libration_deg.kind, K::upper_bound);
  EXPECT_EQ(bare.swing_deg.kind, K::value);
  EXPECT_FALSE(bare.swing_deg.has_precision());
}

// A bad precision is an input error naming its JSON path (the CLI's exit 2: Validate.FlightPrecisionErrorExits2).
TEST(DeploymentFlights, BadPrecisionInputsNameTheirPath) {
  const std::string p = "/deployment/observed/swing_deg";
  auto set = [](const char* key, nlohmann::json v) { return [=](nlohmann::json& o) { o[key] = v; }; };
  const std::pair<std::function<void(nlohmann::json&)>, std::string> cases[] = {
      {set("swing_deg", {{"value", 10}, {"tolerance", -1}}), p + "/tolerance"},
      {set("swing_deg", {{"value", 10}, {"tolerance", 0}}), p + "/tolerance"},
      {set("swing_deg", {{"value", 10}, {"upper_bound", 12}}), p + "/upper_bound"},
      {set("swing_deg", {{"upper_bound", 12}, {"tolerance", 1}}), p + "/tolerance"},
      {set("swing_deg", {{"tolerance", 1}}), p + "/value"},
      {set("swing_deg", {{"value", -3}}), p + "/value"},
      {set("swing_deg", {{"value", 10}, {"tol", 1}}), p + "/tol"},
      {set("swing_deg", "ten"), p},
      {set("swing_deg", -1), p},
      {set("outcome_informs", {"final_libration", "libration"}), "/deployment/observed/outcome_informs/1"},
  };
  for (const auto& [edit, path] : cases) {
    const std::string e = observed_error(edit);
    EXPECT_NE(e.find(path + ":"), std::string::npos) << "expected an error at " << path << ", got: " << e;
  }
  EXPECT_NE(observed_error(set("swing_deg", {{"value", 10}, {"tolerence", 1}})).find("did you mean tolerance"),
            std::string::npos);
  EXPECT_EQ(observed_error(set("swing_deg", {{"value", 10}, {"tolerance", 2}})), "");
}

// The table's flight and difference columns (report_closed_loop.cpp): YES2's figures with their ±, the model
// outside both (3436.5 m is 16.5 m beyond 3400 ± 20 m; 7.40° is 1.6° below 10 ± 1°); SEDS-2's bounds met. And the
// two branches the flights do not reach: within a tolerance, outside a bound.
TEST(DeploymentFlights, TableSaysWhetherTheModelIsWithinTheFlightsPrecision) {
  using dtes::report::num;
  const Flight y = fly("yes2.json");
  const FlightComparison& l = row(y.r, "final length");
  EXPECT_EQ(flight_figure_text(l), "~3400 m (±20)");
  EXPECT_NEAR(l.model, 3436.5, 1.0);
  EXPECT_FALSE(l.within_precision());
  EXPECT_NEAR(l.outside_by(), l.model - 3420.0, 1e-9);
  EXPECT_EQ(flight_difference_text(l), num(l.model - 3400, 3) + " m (+1.1 %), outside the flight's ±20 m by " +
                                           num(l.model - 3420, 3) + " m");
  const FlightComparison& w = row(y.r, "swing at the end of deployment");
  EXPECT_EQ(flight_figure_text(w), "~10 deg (±1)");
  EXPECT_NEAR(w.model, 7.40, 0.05);
  EXPECT_NEAR(w.outside_by(), 9.0 - w.model, 1e-9);
  EXPECT_EQ(flight_difference_text(w), num(w.model - 10, 3) + " deg (" + num(10 * (w.model - 10), 2) +
                                           " %), outside the flight's ±1 deg by " + num(9 - w.model, 3) + " deg");
  const Flight s = fly("seds2.json");
  const FlightComparison& lib = row(s.r, "libration after deployment");
  EXPECT_EQ(flight_figure_text(lib), "< 4 deg");
  EXPECT_TRUE(lib.within_precision());
  EXPECT_EQ(flight_difference_text(lib), num(lib.model - 4, 3) + " deg (within the flight's bound)");
  EXPECT_EQ(flight_figure_text(row(s.r, "final tether speed")), "< 0.02 m/s");
  EXPECT_EQ(flight_figure_text(row(s.r, "final length")), "~19800 m (±50)");  // "19.8 km" read to its 0.1 km
  EXPECT_NE(flight_difference_text(row(s.r, "final length")).find("within the flight's ±50 m"), std::string::npos);
  const Flight t = fly("tips.json");  // a figure without a stated precision: no within/outside
  EXPECT_EQ(flight_figure_text(row(t.r, "final length")), "4000 m");
  EXPECT_EQ(flight_difference_text(row(t.r, "final length")).find("within"), std::string::npos);
  FlightComparison in = l;
  in.model = 3410;
  EXPECT_EQ(flight_difference_text(in), "10 m (+0.29 %), within the flight's ±20 m");
  FlightComparison over = lib;
  over.model = 5.5;
  EXPECT_EQ(over.outside_by(), 1.5);
  EXPECT_EQ(flight_difference_text(over), "1.5 deg (outside the flight's bound by 1.5 deg)");
}

// The verdict against the flight compares only what the flight informs (MODEL.md §6.1 "Against a flight"). TiPS's
// "nominal" rests on 4 km deployed in 42 min and the bodies never meeting (outcome_informs: recontact); its
// libration and slack are not in FLIGHTS.md, so the model's fails on those are "not observed in flight", not a
// disagreement. Had the flight reported a libration under 10° (constructed here), the model's > 30° would contradict
// it, and the sentence must say so.
TEST(DeploymentFlights, TipsVerdictIsComparedOnlyOnWhatTheFlightObserved) {
  const Flight f = fly("tips.json");
  ASSERT_TRUE(f.r.flight_verdict);
  const FlightVerdictComparison& c = *f.r.flight_verdict;
  ASSERT_EQ(c.informed.size(), 1u);
  EXPECT_EQ(c.informed[0].criterion, "recontact");
  EXPECT_EQ(c.informed[0].informed_by, "outcome_informs");
  ASSERT_TRUE(c.model_level);
  EXPECT_EQ(*c.model_level, VerdictLevel::nominal);
  EXPECT_FALSE(c.disagree);
  EXPECT_EQ(f.r.verdict.level, VerdictLevel::fails);
  std::vector<std::string> unobserved;
  for (const auto& x : c.not_observed) unobserved.push_back(x.criterion);
  EXPECT_EQ(unobserved, (std::vector<std::string>{"final_libration", "slack_events"}));
  const std::string text = flight_verdict_text(*f.s.observed, c, f.r.verdict);
  std::printf("%s\n", text.c_str());
  EXPECT_EQ(text.find("disagree"), std::string::npos) << text;
  EXPECT_NE(text.find("inform recontact (from `outcome_informs`); on it the model's verdict is nominal, the same"),
            std::string::npos) << text;
  EXPECT_NE(text.find("fails: final libration (fails); slack events (fails) — criteria not observed in flight, "
                      "which the flight neither confirms nor contradicts."),
            std::string::npos) << text;

  // Without outcome_informs nothing the flight reported measures a criterion: no comparison, no disagreement.
  ObservedDeployment bare = *f.s.observed;
  bare.outcome_informs.clear();
  const FlightVerdictComparison none = compare_verdict_with_flight(bare, f.r.verdict);
  EXPECT_TRUE(none.informed.empty());
  EXPECT_FALSE(none.model_level);
  EXPECT_FALSE(none.disagree);
  EXPECT_NE(flight_verdict_text(bare, none, f.r.verdict).find("inform none of the verdict's criteria"),
            std::string::npos);

  // A contradicted observation: the flight "< 10°", the model beyond 30°.
  ObservedDeployment contradicted = *f.s.observed;
  contradicted.max_libration_deg = {ObservedQuantity::Kind::upper_bound, 10.0, 0.0, "constructed"};
  const FlightVerdictComparison d = compare_verdict_with_flight(contradicted, f.r.verdict);
  ASSERT_EQ(d.informed.size(), 2u);
  EXPECT_EQ(d.informed[0].criterion, "final_libration");
  EXPECT_EQ(*d.model_level, VerdictLevel::fails);
  EXPECT_TRUE(d.disagree);
  ASSERT_EQ(d.not_observed.size(), 1u);
  EXPECT_EQ(d.not_observed[0].criterion, "slack_events");
  const std::string dt = flight_verdict_text(contradicted, d, f.r.verdict);
  std::printf("%s\n", dt.c_str());
  EXPECT_NE(dt.find("; on these the model's verdict is fails (final libration (fails)) — the model and the flight "
                    "disagree"),
            std::string::npos) << dt;
  EXPECT_NE(dt.find("not observed in flight: slack events (fails)."), std::string::npos) << dt;
}

// SEDS-2 and YES2 inform the final libration (< 4°, ~10°), SEDS-2's final speed also the spool criterion (reference
// tracking on its deployer is judged on the spool, as the passive deployer is); the model is nominal there, as the
// flights were.
TEST(DeploymentFlights, Seds2AndYes2VerdictsAgreeOnTheLibrationTheyObserved) {
  struct Case {
    const char* name;
    std::vector<std::pair<std::string, std::string>> informed;  // criterion, informed by
    const char* sentence;
  };
  const Case cases[] = {
      {"seds2.json", {{"final_libration", "max_libration_deg"}, {"spool_exhaustion", "final_speed_m_s"}}, "on these"},
      {"yes2.json", {{"final_libration", "swing_deg"}}, "on it"}};
  for (const Case& k : cases) {
    const Flight f = fly(k.name);
    ASSERT_TRUE(f.r.flight_verdict) << k.name;
    const FlightVerdictComparison& c = *f.r.flight_verdict;
    ASSERT_EQ(c.informed.size(), k.informed.size()) << k.name;
    for (std::size_t i = 0; i < c.informed.size(); ++i) {
      EXPECT_EQ(c.informed[i].criterion, k.informed[i].first) << k.name;
      EXPECT_EQ(c.informed[i].informed_by, k.informed[i].second) << k.name;
    }
    EXPECT_EQ(*c.model_level, VerdictLevel::nominal) << k.name;
    EXPECT_FALSE(c.disagree) << k.name;
    EXPECT_TRUE(c.not_observed.empty()) << k.name;
    const std::string text = flight_verdict_text(*f.s.observed, c, f.r.verdict);
    EXPECT_NE(text.find(std::string("; ") + k.sentence + " the model's verdict is nominal, the same. Over all its "
                        "criteria the model's verdict is nominal."),
              std::string::npos) << text;
  }
}
