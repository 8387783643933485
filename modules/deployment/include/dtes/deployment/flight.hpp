#pragma once
// Flight facts against the model (FLIGHTS.md, MODEL.md §6.1 and §14, /deployment/observed): each observation with
// the precision its source states, the "Flight vs model" rows, and the deployment verdict held against the flight's
// outcome on the criteria the flight's observations inform (and only those).
#include <optional>
#include <string>
#include <vector>

#include "dtes/deployment/verdict.hpp"

namespace dtes::deployment {

// One flight fact as its source states it: a figure (with its stated ± precision, or none stated), or an upper
// bound ("< 4°"). JSON: a bare number (a figure without stated precision; for max_libration_deg and final_speed_m_s
// an upper bound, their meaning before the explicit forms), {"value": v, "tolerance": t} or {"upper_bound": b},
// each object with an optional "reading" (how the precision was read from the source's words).
struct ObservedQuantity {
  enum class Kind { absent, value, upper_bound };
  Kind kind = Kind::absent;
  double value = 0;      // the figure, or the bound
  double tolerance = 0;  // ± stated precision of a figure (same unit; 0: none stated)
  std::string reading;   // how the precision was read ("'~10°' read as ±1°: ..."), printed under the table
  bool given() const { return kind != Kind::absent; }
  bool has_precision() const { return kind == Kind::upper_bound || tolerance > 0; }
};

// Flight facts to compare with (`/deployment/observed`, FLIGHTS.md); an absent quantity is not compared.
struct ObservedDeployment {
  ObservedQuantity final_length_m, deployment_time_s, max_libration_deg, final_speed_m_s;
  ObservedQuantity swing_deg;  // libration at the end of deployment (YES2 stage 1)
  std::string source;
  // The flight's outcome in the deployment verdict's terms (MODEL.md §6.1: "nominal", "marginal", "fails"; "" not
  // given) and why, printed beside the model's verdict.
  std::string outcome, outcome_basis;
  // Verdict criteria (keys of kVerdictCriteria) the outcome speaks for beyond the criteria its quantities measure
  // (flight_informed_criteria): what the source reports without a number ("the bodies never met").
  std::vector<std::string> outcome_informs;
};

// The deployment verdict's criterion keys (verdict.cpp checks them under these names; MODEL.md §6.1 table).
inline const std::vector<std::string> kVerdictCriteria{
    "final_libration", "slack_events",     "longest_slack",      "taut_at_end", "tension_margin",
    "snap_load",       "recontact",        "spool_exhaustion",   "reel_out_criterion"};

// One flight fact against the model (Result::flight_comparison; FLIGHTS.md "what a serious comparison reports").
struct FlightComparison {
  std::string quantity, unit;
  std::string key;           // the /deployment/observed key it comes from ("swing_deg")
  double flight = 0, model = 0;
  ObservedQuantity::Kind kind = ObservedQuantity::Kind::value;
  double tolerance = 0;      // ± the flight's stated precision (kind value; 0: none stated)
  std::string reading;       // how that precision was read from the source
  std::string basis;         // which model number it is compared with
  bool upper_bound() const { return kind == ObservedQuantity::Kind::upper_bound; }
  bool has_precision() const { return upper_bound() || tolerance > 0; }
  double difference() const { return model - flight; }
  // How far the model lies outside the flight's stated precision or bound (0: within it); 0 without a precision.
  double outside_by() const;
  bool within_precision() const { return outside_by() <= 0; }
  bool within_bound() const { return upper_bound() && model <= flight; }
};

// The table's flight column ("3400 m", "~10 deg (±1)", "< 4 deg") and difference column ("−2.6 deg (−26 %), outside
// the flight's ±1 deg by 1.6 deg"; "−2.41 deg (within the flight's bound)"; a figure without stated precision: the
// difference and its percentage only).
std::string flight_figure_text(const FlightComparison& x);
std::string flight_difference_text(const FlightComparison& x);

// Which verdict criteria the flight informs (MODEL.md §6.1 "Against a flight"): a criterion whose measured quantity
// the observed block carries (max_libration_deg, swing_deg → final_libration; final_speed_m_s → spool_exhaustion),
// or one /deployment/observed/outcome_informs names. final_length_m and deployment_time_s measure no criterion (the
// table compares them). Each entry: the criterion key and what informs it ("swing_deg", "outcome_informs").
struct InformedCriterion {
  std::string criterion, informed_by;
};
std::vector<InformedCriterion> flight_informed_criteria(const ObservedDeployment& ob);
// What informs it, as report text: each mission key in a code span ("`swing_deg`, `outcome_informs`").
std::string informed_by_text(const InformedCriterion& c);

// The model's verdict against the flight's outcome on the informed criteria the model checked: the model's worst
// level on them against the flight's outcome; the model's other criteria not met are "not observed in flight".
struct FlightVerdictComparison {
  std::string flight_outcome;               // /deployment/observed/outcome
  std::vector<InformedCriterion> informed;  // informed and checked by the model
  std::optional<VerdictLevel> model_level;  // the model's worst level on `informed` (none: nothing informed)
  bool disagree = false;                    // model_level differs from the flight's outcome
  std::vector<VerdictReason> not_observed;  // the model's reasons on criteria the flight does not inform
};
FlightVerdictComparison compare_verdict_with_flight(const ObservedDeployment& ob, const Verdict& v);
// The report's sentence(s) for it, starting "Deployment verdict (MODEL.md §6.1) against the flight: ...".
std::string flight_verdict_text(const ObservedDeployment& ob, const FlightVerdictComparison& c, const Verdict& v);

}  // namespace dtes::deployment
