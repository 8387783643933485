#pragma once
// Deployment laws: free length l0(t) and exit velocity l0'(t) as functions of time only (MODEL.md §4).
// Every law is stored as a piecewise cubic in time, one piece per phase, so phase/knot times are exact and
// the integrator can stop on them (the RHS is smooth inside a piece, not across its ends). An open-loop law is built
// from its kind's spec (open_loop_laws.hpp, each kind in laws/), which it keeps.
#include <optional>
#include <string>
#include <vector>

#include "dtes/deployment/law_kind.hpp"
#include "dtes/deployment/open_loop_laws.hpp"

namespace dtes::deployment {

class DeploymentLaw {
 public:
  // The kind's phases (law_kind.hpp), kept with the spec they came from.
  explicit DeploymentLaw(OpenLoopLaw spec);
  // Tether held at one free length (tests, on-station studies, the closed-loop laws' placeholder): a single
  // on-station piece and no spec. Not an open-loop kind: it has no JSON name, keys or parser, and as a variant
  // alternative every list generated from the variant (choice lists, names, schema, stability maps) would have to
  // leave it out again.
  static DeploymentLaw fixed_length(double length_m);

  double free_length_m(double t) const;
  double exit_velocity_m_s(double t) const;
  const LawPiece& piece_at(double t) const;
  std::size_t piece_index(double t) const;
  const std::vector<LawPiece>& pieces() const { return pieces_; }

  // The open-loop kind and its parameters the law was built from (null: fixed_length).
  const OpenLoopLaw* spec() const { return spec_ ? &*spec_ : nullptr; }
  double initial_length_m() const { return pieces_.front().free_length_m; }
  double final_length_m() const { return pieces_.back().free_length_m; }
  // Start of the final deceleration (the brake) and end of deployment (exit velocity 0 for good).
  double t_decel_start_s() const { return t_decel_start_s_; }
  double t_deploy_end_s() const { return pieces_.back().t_start_s; }
  // Phase switch times (every piece start after t = 0), in increasing order.
  std::vector<double> knot_times_s() const;

 private:
  DeploymentLaw() = default;
  std::vector<LawPiece> pieces_;
  double t_decel_start_s_ = 0;
  std::optional<OpenLoopLaw> spec_;
};

// The one name table, generated from the variant: the JSON kinds in registration order (for choice lists), a kind by
// its name (default parameters; none for an unknown name, fixed_length or a closed-loop kind), and a law's kind name
// ("fixed_length" for the held length).
std::vector<std::string> open_loop_law_kind_names();
std::optional<OpenLoopLaw> open_loop_law_named(std::string_view name);
std::string_view open_loop_law_kind_name(const OpenLoopLaw& spec);
const char* law_kind_name(const DeploymentLaw& law);
// "`constant_then_brake`, the paper's; `three_phase`; `table`": the kinds with their kNote (the /deployment/law doc).
std::string open_loop_law_kinds_text();

// What the stability maps vary (MODEL.md §6, the paper's Fig. 4 and 6): the exit velocity v0 and brake length l1 of
// a law whose kind declares kStabilityMaps, and that law with them replaced.
struct StabilityMapLaw {
  OpenLoopLaw spec;
  double exit_velocity_m_s = 0, brake_length_m = 0;
  DeploymentLaw with(double exit_velocity_m_s, double brake_length_m) const;
};
// None: fixed_length or a kind the maps do not vary.
std::optional<StabilityMapLaw> stability_map_law(const DeploymentLaw& law);
// The kinds the maps vary (registration order): their messages and docs name them.
std::vector<std::string> stability_map_kind_names();
// The names joined by `separator`, each between `quote`s: "\"a\" or \"b\"", "`a`, `b`".
std::string quoted_list(const std::vector<std::string>& names, std::string_view quote, std::string_view separator);

}  // namespace dtes::deployment
