// /deployment section of the mission (README "JSON section"): every error names its JSON path.
#include <fmt/format.h>

#include <cmath>

#include "dtes/deployment/deployment.hpp"
#include "dtes/mission_common.hpp"
#include "settings_detail.hpp"
#include "settings_doc.hpp"

namespace dtes::deployment {

namespace {
constexpr std::pair<TetherModel, const char*> kTetherModelNames[] = {{TetherModel::massless, "massless"},
                                                                     {TetherModel::beads, "beads"}};
std::vector<std::string> tether_model_names() {
  std::vector<std::string> out;
  for (const auto& [model, name] : kTetherModelNames) out.emplace_back(name);
  return out;
}
TetherModel tether_model_from_name(const std::string& name) {  // `name` already checked against the table
  for (const auto& [model, n] : kTetherModelNames)
    if (name == n) return model;
  return TetherModel::massless;
}
}  // namespace

const char* tether_model_name(TetherModel m) {
  for (const auto& [model, name] : kTetherModelNames)
    if (model == m) return name;
  return "?";
}

namespace detail {

CruiseBrake parse_cruise_brake(JsonObject& o, double l_init) {
  CruiseBrake cb;
  cb.exit_velocity_m_s = o.number("exit_velocity_m_s", Bound::positive(), doc::exit_velocity_m_s);
  const double lf = cb.final_length_m = o.number("final_length_m", Bound::positive(), doc::final_length_m);
  // The brake point as a length (the paper's l1) or as the distance before the stop (l_f - l1), which keeps the
  // braking the same when a trade study varies the final length.
  if (o.has("brake_length_m") == o.has("brake_distance_m"))
    o.fail("brake_length_m", "give exactly one of brake_length_m or brake_distance_m");
  const double l1 = cb.brake_length_m =
      o.has("brake_length_m") ? o.number("brake_length_m", Bound::positive(), doc::brake_length_m)
                              : lf - o.number("brake_distance_m", Bound::positive(), doc::brake_distance_m);
  if (!(l1 < lf))
    o.fail(o.has("brake_length_m") ? "brake_length_m" : "brake_distance_m", fmt::format("{} m must be less than final_length_m = {} m", l1, lf));
  if (!(l_init < l1)) {
    if (o.has("brake_distance_m"))
      o.fail("brake_distance_m", fmt::format("leaves a brake length of {} m, not above initial_length_m = {} m",
                                             l1, l_init));
    o.fail("initial_length_m", fmt::format("{} m must be less than brake_length_m = {} m", l_init, l1));
  }
  return cb;
}

DeploymentLaw parse_open_loop_law(JsonObject& o, const std::string& mission_dir) {
  // The kind's default spec (the choice allows the registered names only), then its keys (src/law_<kind>.cpp).
  OpenLoopLaw spec = *open_loop_law_named(o.choice("kind", open_loop_law_kind_names(), doc::kind));
  const LawContext ctx{o.number("initial_length_m", Bound::positive(), doc::initial_length_m), mission_dir};
  std::visit([&](auto& k) { k = std::decay_t<decltype(k)>::parse(o, ctx); }, spec);
  o.finish();
  return DeploymentLaw(std::move(spec));
}

}  // namespace detail

namespace {
// The kinds listed from their registrations (open_loop_laws.hpp, controllers.hpp).
Doc law_doc() {
  return {fmt::format("the deployment law: open loop ({}) or closed loop (MODEL.md §14: {}; massless tether only)",
                      open_loop_law_kinds_text(), quoted_list(controller_kind_names(), "`", ", "))};
}
Doc stability_doc() {
  return {fmt::format("the `dtes stability` maps (a {} law); present → `dtes report` includes them",
                      quoted_list(stability_map_kind_names(), "`", " or ")),
          "none"};
}
constexpr const char* kToleranceDoc =
    "Dormand–Prince 5(4) error control (bead tether: Rosenbrock 4(3) on the end bodies and the reel, the bead "
    "positions while a segment is slack)";
constexpr const char* kObservedDoc =
    "flight facts: the report prints flight, model and difference; `outcome` (the flight in the verdict's terms) "
    "with `outcome_basis` (why) is printed beside the model's verdict";
}  // namespace

Settings parse_settings(JsonObject& d, const Common& common) {
  const std::string& mission_dir = common.mission_dir;
  Settings s;
  {
    JsonObject lo = d.object("law", law_doc());
    std::vector<std::string> kinds = open_loop_law_kind_names();
    for (const auto& name : controller_kind_names()) kinds.push_back(name);
    const std::string kind = lo.choice("kind", kinds, doc::kind);
    if (detail::is_closed_loop_kind(kind)) detail::parse_closed_loop_law(lo, kind, s, mission_dir);
    else s.law = detail::parse_open_loop_law(lo, mission_dir);
  }
  s.initial_separation_rate_m_s =
      d.number_or("initial_separation_rate_m_s", s.law.exit_velocity_m_s(0), Bound::non_negative(),
                  Doc{"the spring's relative velocity along the tether (§4–5)", "the law's exit velocity at t = 0"});
  s.initial_swing_rate_rad_s = d.number_or("initial_swing_rate_rad_s", 0.0, Bound::in_closed(-1, 1),
                                             Doc{"W about +Y, > 0 pushes the subsatellite forward (§5)"});
  s.dimensions = static_cast<int>(d.integer_or("dimensions", 2, 2, 3, Doc{"2 (the paper) or 3 (adds the out-of-plane motion)"}));
  if (s.dimensions == 2) {
    for (const char* k : {"initial_out_of_plane_angle_rad", "initial_out_of_plane_rate_rad_s"})
      if (d.has(k)) d.fail(k, "out-of-plane initial conditions need \"dimensions\": 3");
  } else {
    s.initial_out_of_plane_angle_rad =
        d.number_or("initial_out_of_plane_angle_rad", 0.0, Bound::in_closed(-1.5, 1.5),
                    Doc{"only with `dimensions` 3 (separation along (0, sin φ₀, cos φ₀))"});
    s.initial_out_of_plane_rate_rad_s = d.number_or("initial_out_of_plane_rate_rad_s", 0.0, Bound::in_closed(-1, 1),
                                                    Doc{"only with `dimensions` 3"});
  }
  s.tether_model = tether_model_from_name(d.choice_or("tether_model", tether_model_names(), "massless",
                                                      Doc{"the massless tether, or `beads`: a lumped-mass tether "
                                                          "(output `beads.slack_events`, `beads.insertions`)"}));
  if (auto b = d.optional_object("beads", Doc{"required iff `tether_model` is \"beads\": exactly one of `count` or "
                                                "`segment_length_m`", "required with `tether_model` \"beads\""})) {
    if (s.tether_model != TetherModel::beads) d.fail("beads", "bead settings need \"tether_model\": \"beads\"");
    if (b->has("count") == b->has("segment_length_m"))
      b->fail("count", "give exactly one of \"count\" (beads at the end of deployment) or \"segment_length_m\"");
    if (b->has("count")) {
      s.beads.count = static_cast<int>(b->integer("count", 1, 2000, Doc{"l_s = l_f/(count+1): count beads on station", "this or `segment_length_m`"}));
    } else {
      s.beads.segment_length_m = b->number("segment_length_m", Bound::positive(),
                                            Doc{"segment length l_s (at most 2000 beads)", "this or `count`"});
      if (s.law.final_length_m() / s.beads.segment_length_m > 2001)
        b->fail("segment_length_m", fmt::format("{} m gives more than 2000 beads over {} m", s.beads.segment_length_m,
                                                s.law.final_length_m()));
    }
    s.beads.insert_at_segments = b->number_or("insert_at_segments", 1.5, Bound::in_closed(1.2, 2.0),
                                               Doc{"a bead is inserted when the free segment reaches this many "
                                                   "segment lengths"});
    b->finish();
  } else if (s.tether_model == TetherModel::beads) {
    d.fail("beads", "missing: \"tether_model\": \"beads\" needs {\"count\": N} or {\"segment_length_m\": L}");
  }
  s.on_station_s = d.number_or("on_station_s", 20000.0, Bound::non_negative(),
                               Doc{"run length after the stop"});
  s.output_interval_s = d.number_or("output_interval_s", 10.0, Bound::positive(), Doc{"time-series sampling (at most 2e7 samples)"});
  // Below 1e-12 the error control asks for more digits than a double's 16 hold over a 20 000 s run (the step size
  // underflows or the step limit is reached after minutes): refused here, as the lifetime decay refuses it.
  s.relative_tolerance = d.number_or("relative_tolerance", 1e-8, Bound::in_closed(1e-12, 1e-3), Doc{kToleranceDoc});
  s.absolute_tolerance = d.number_or("absolute_tolerance", 1e-8, Bound::in_closed(1e-12, 1e-3), Doc{kToleranceDoc});
  if (auto dm = d.optional_object("end_damper", Doc{"spring–dashpot at the main body; massless tether only"})) {
    if (s.tether_model == TetherModel::beads)
      d.fail("end_damper", "the end damper is implemented for the massless tether only (tether_model \"massless\")");
    s.damper.enabled = true;
    s.damper.stiffness_N_m = dm->number("stiffness_N_m", Bound::non_negative(), Doc{"the damper's spring stiffness"});
    s.damper.damping_N_s_m = dm->number("damping_N_s_m", Bound::positive(), Doc{"the damper's dashpot coefficient"});
    dm->finish();
  }
  if (auto so = d.optional_object("stability", stability_doc()))
    s.stability = parse_stability_settings(*so, s.law.initial_length_m(), final_length_m(s));
  if (auto ob = d.optional_object("observed", Doc{kObservedDoc})) s.observed = detail::parse_observed(*ob);
  if (auto vo = d.optional_object("verdict", Doc{"limits of the deployment verdict `deployment.verdict` "
                                                             "(nominal / marginal / fails, every reason; MODEL.md §6.1)",
                                                             "defaults"})) s.verdict = detail::parse_verdict_criteria(*vo);
  if (s.closed_loop && s.tether_model == TetherModel::beads)
    d.fail("tether_model", "the closed-loop laws and the deployer run with the massless tether only");
  const double t_total = (s.closed_loop ? s.closed_loop->deployment_time_s : s.law.t_deploy_end_s()) + s.on_station_s;
  if (!(t_total > 0)) d.fail("on_station_s", "the run has zero length (the law never moves and on_station_s is 0)");
  if (t_total / s.output_interval_s > 2e7)  // name what makes the run long: a crawling law is the usual cause
    d.fail("output_interval_s",
           fmt::format("{} s gives more than 2e7 samples over the run's {:.4g} s ({:.4g} days: {:.4g} s of deployment "
                       "by the law, {:.4g} s on station)",
                       s.output_interval_s, t_total, t_total / 86400, t_total - s.on_station_s, s.on_station_s));
  d.finish();
  return s;
}

StabilitySettings parse_stability_settings(JsonObject& o, double l_init, double lf) {
  StabilitySettings s;
  if (o.has("swing_rate_range_rad_s")) {
    const auto r = o.number_array("swing_rate_range_rad_s", Bound::any(), 3,
                                  Doc{"[from, to, points]: rates in [−1, 1], from < to, points an integer "
                                      "1…10001", "[−0.01, 0.01, 41]"});
    if (r.size() != 3 || r[2] != std::floor(r[2]) || r[2] < 1 || r[2] > 10001 || std::abs(r[0]) > 1 ||
        std::abs(r[1]) > 1)
      o.fail("swing_rate_range_rad_s",
             "expected [from, to, points]: rates in [-1, 1] rad/s, points an integer in 1..10001");
    if (r[2] > 1 && !(r[1] > r[0])) o.fail("swing_rate_range_rad_s", "expected from < to");
    s.swing_rate_from_rad_s = r[0];
    s.swing_rate_to_rad_s = r[1];
    s.swing_rate_points = static_cast<int>(r[2]);
  }
  if (o.has("exit_velocity_range_m_s")) {
    const auto r = o.number_array("exit_velocity_range_m_s", Bound::positive(), 2,
                                  Doc{"bisection bracket, 0 < min < max", "[0.001, 1.0]"});
    if (r.size() != 2 || !(r[1] > r[0])) o.fail("exit_velocity_range_m_s", "expected [min, max] with 0 < min < max");
    s.exit_velocity_min_m_s = r[0];
    s.exit_velocity_max_m_s = r[1];
  }
  s.exit_velocity_tolerance_m_s = o.number_or("exit_velocity_tolerance_m_s", 1e-3, Bound::positive(),
                                               Doc{"≥ 1e-9 × the range's maximum (the bisection also stops "
                                                   "at 60 halvings or when the bracket cannot be split)"});
  // Below ~1e-9 of the bracket the bisection would only split adjacent doubles (it stops there anyway).
  if (!(s.exit_velocity_tolerance_m_s >= 1e-9 * s.exit_velocity_max_m_s))
    o.fail("exit_velocity_tolerance_m_s",
           fmt::format("{} m/s is below 1e-9 of the exit velocity range's maximum {} m/s", s.exit_velocity_tolerance_m_s,
                       s.exit_velocity_max_m_s));
  s.horizon_s = o.number_or("horizon_s", 10000.0, Bound::positive(), Doc{"simulated span of each map point"});
  if (o.has("comparison_swing_rates_rad_s"))
    s.comparison_swing_rates_rad_s = o.number_array("comparison_swing_rates_rad_s", Bound::in_closed(-1, 1), 0,
                                                        Doc{"W values for the paper's law beside reference_tracking (its "
                                                                "reference the mission's law); `[]` = none",
                                                            "[−0.01, 0, 0.01]"});
  if (o.has("comparison_gains")) {
    const auto g = o.number_array("comparison_gains", Bound::any(), 2,
                                  Doc{"[a, b] of that closed loop, a > 3, b > 0", "[4, 2]"});
    if (g.size() != 2 || !(g[0] > 3) || !(g[1] > 0))
      o.fail("comparison_gains", "expected [a, b] with a > 3 and b > 0 (the closed loop's stability condition)");
    s.comparison_gain_length = g[0];
    s.comparison_gain_rate = g[1];
  }
  if (o.has("brake_lengths_m")) {
    s.brake_lengths_m = o.number_array("brake_lengths_m", Bound::positive(), 0,
                                             Doc{"each in (l_init, l_f); `[]` = no scan",
                                                 "mission l₁ and l_f − (l_f − l₁)/5"});
    for (std::size_t i = 0; i < s.brake_lengths_m->size(); ++i) {
      const double l1 = (*s.brake_lengths_m)[i];
      if (!(l1 > l_init && l1 < lf))
        throw InputError(fmt::format("{}/{}: {} m must lie between the law's initial length {} m and final length {} m",
                                     o.path_of("brake_lengths_m"), i, l1, l_init, lf));
    }
  }
  o.finish();
  return s;
}


const char* law_kind_name(const Settings& s) {
  return s.closed_loop ? controller_kind_name(*s.closed_loop).data() : law_kind_name(s.law);
}

DeployedLength deployed_length(const Settings& s) { return {final_length_m(s), "/deployment/law/final_length_m"}; }

double final_length_m(const Settings& s) {
  return s.closed_loop ? s.closed_loop->reference_length_m : s.law.final_length_m();
}

}  // namespace dtes::deployment
