// The deployment verdict (verdict.hpp, MODEL.md §6.1): each criterion measured on the finished run, compared with
// its marginal and fail limits; /deployment/verdict sets the limits.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "dtes/constants.hpp"
#include "dtes/deployment/deployment.hpp"
#include "settings_detail.hpp"

namespace dtes::deployment {

using report::num;

const char* verdict_level_name(VerdictLevel v) {
  switch (v) {
    case VerdictLevel::nominal: return "nominal";
    case VerdictLevel::marginal: return "marginal";
    case VerdictLevel::fails: return "fails";
  }
  return "?";
}

namespace detail {

VerdictCriteria parse_verdict_criteria(JsonObject o) {
  VerdictCriteria c;
  c.marginal_libration_deg = o.number_or("marginal_libration_deg", c.marginal_libration_deg, Bound::in_closed(0, 180),
                                           Doc{"final libration above it: marginal"});
  c.fail_libration_deg = o.number_or("fail_libration_deg", c.fail_libration_deg, Bound::in_closed(0, 180),
                                       Doc{"final libration above it: fails (≥ marginal_libration_deg)"});
  if (!(c.fail_libration_deg >= c.marginal_libration_deg))
    o.fail("fail_libration_deg", fmt::format("{}° is below marginal_libration_deg {}°: expected fail ≥ marginal",
                                             c.fail_libration_deg, c.marginal_libration_deg));
  c.marginal_slack_events = static_cast<int>(o.integer_or("marginal_slack_events", c.marginal_slack_events, 0, 1000000000,
                                                                 Doc{"slack events from this many: marginal"}));
  c.fail_slack_events = static_cast<int>(o.integer_or("fail_slack_events", c.fail_slack_events, 0, 1000000000,
                                                             Doc{"slack events from this many: fails"}));
  if (c.fail_slack_events < c.marginal_slack_events)
    o.fail("fail_slack_events", fmt::format("{} is below marginal_slack_events {}: expected fail ≥ marginal",
                                            c.fail_slack_events, c.marginal_slack_events));
  c.fail_slack_orbit_fraction = o.number_or("fail_slack_orbit_fraction", c.fail_slack_orbit_fraction, Bound::positive(),
                                              Doc{"the longest slack spell as a fraction of the orbit period above "
                                                  "which it fails"});
  c.marginal_tension_margin = o.number_or("marginal_tension_margin", c.marginal_tension_margin, Bound::positive(),
                                            Doc{"breaking load ÷ peak tension below it: marginal"});
  c.fail_tension_margin = o.number_or("fail_tension_margin", c.fail_tension_margin, Bound::positive(),
                                        Doc{"breaking load ÷ peak tension below it: fails (also the snap loads after "
                                            "slack)"});
  if (!(c.marginal_tension_margin >= c.fail_tension_margin))
    o.fail("marginal_tension_margin", fmt::format("{} is below fail_tension_margin {}: expected marginal ≥ fail",
                                                  c.marginal_tension_margin, c.fail_tension_margin));
  c.fail_spool_lock_speed_m_s = o.number_or("fail_spool_lock_speed_m_s", c.fail_spool_lock_speed_m_s, Bound::positive(),
                                              Doc{"a deployer's spool stopping while the tether still leaves faster "
                                                  "than this: fails"});
  c.reel_out_criterion = o.choice_or("reel_out_criterion", {"fails", "marginal", "ignore"}, c.reel_out_criterion,
                                      Doc{"what the paper's reel-out criterion (z₂ never below its initial value) "
                                          "makes of a deployment that breaks it"});
  o.finish();
  return c;
}

}  // namespace detail

namespace {

class Assessment {
 public:
  explicit Assessment(Verdict& v) : v_(v) {}
  // A criterion checked: `check` says what was measured against which limits; a level above nominal adds a reason.
  void add(VerdictLevel level, const std::string& criterion, const std::string& check) {
    v_.checks.push_back({level, criterion, check});
    if (level == VerdictLevel::nominal) return;
    v_.reasons.push_back({level, criterion, check});
    v_.level = std::max(v_.level, level);
  }
  static VerdictLevel above(double value, double marginal, double fail) {
    return value > fail ? VerdictLevel::fails : value > marginal ? VerdictLevel::marginal : VerdictLevel::nominal;
  }
  static VerdictLevel below(double value, double marginal, double fail) {
    return value < fail ? VerdictLevel::fails : value < marginal ? VerdictLevel::marginal : VerdictLevel::nominal;
  }

 private:
  Verdict& v_;
};

void assess_tension(Assessment& a, const Result& r, const VerdictCriteria& c) {
  if (r.max_tension_N > 0) {
    const double margin = r.breaking_load_N / r.max_tension_N;
    a.add(Assessment::below(margin, c.marginal_tension_margin, c.fail_tension_margin), "tension_margin",
          fmt::format("breaking load {} N / maximum tension {} N (t = {} s) = {} (marginal below {}, fails below {})",
                      num(r.breaking_load_N, 4), num(r.max_tension_N, 4), num(r.t_max_tension_s, 5), num(margin, 3),
                      num(c.marginal_tension_margin), num(c.fail_tension_margin)));
  } else {
    a.add(VerdictLevel::fails, "tension_margin", "the tether never came taut");
  }
  if (r.snap_load_N > 0) {
    const double margin = r.breaking_load_N / r.snap_load_N;
    a.add(Assessment::below(margin, c.marginal_tension_margin, c.fail_tension_margin), "snap_load",
          fmt::format("peak tension {} N (t = {} s) within an axial period of coming taut after slack: breaking load "
                      "/ snap load = {} ({} × the gravity-gradient tension {} N)",
                      num(r.snap_load_N, 4), num(r.t_snap_load_s, 5), num(margin, 3),
                      num(r.gravity_gradient_tension_N > 0 ? r.snap_load_N / r.gravity_gradient_tension_N : 0.0, 3),
                      num(r.gravity_gradient_tension_N, 3)));
  }
}

void assess_slack(Assessment& a, const Result& r, const VerdictCriteria& c) {
  const VerdictLevel events = r.slack_events >= c.fail_slack_events + 1 ? VerdictLevel::fails
                              : r.slack_events >= c.marginal_slack_events ? VerdictLevel::marginal
                                                                         : VerdictLevel::nominal;
  a.add(events, "slack_events",
        fmt::format("{} (marginal from {}, fails above {}){}", report::count_of(r.slack_events, "slack event"),
                    c.marginal_slack_events, c.fail_slack_events,
                    r.unresolved_slack_switches > 0
                        ? fmt::format("; not counted: {} within the integration's length tolerance",
                                      report::count_of(r.unresolved_slack_switches, "switch", "switches"))
                        : std::string()));
  if (r.slack_events > 0) {
    const double limit_s = c.fail_slack_orbit_fraction * r.orbital_period_s;
    a.add(r.longest_slack_s > limit_s ? VerdictLevel::fails : VerdictLevel::nominal, "longest_slack",
          fmt::format("longest slack interval {} s (fails above {} of the {} s orbit = {} s)", num(r.longest_slack_s, 4),
                      num(c.fail_slack_orbit_fraction), num(r.orbital_period_s, 5), num(limit_s, 4)));
  }
  if (!r.taut_at_end) a.add(VerdictLevel::marginal, "taut_at_end", "the tether is slack at the end of the run");
}

}  // namespace

Verdict assess_deployment(const Result& r, const VerdictCriteria& c, bool on_spool, bool paper_case) {
  Verdict v;
  Assessment a(v);
  // 3-D: the angle from the local vertical, which holds both the in-plane and the out-of-plane swing.
  const bool three_d = r.dimensions == 3;
  const double lib_deg = (three_d ? r.vertical_amplitude_rad : r.libration_amplitude_rad) * 180 / constants::pi;
  const std::string measured =
      three_d ? fmt::format("max angle from the local vertical after the stop {}° (in-plane |θ| up to {}°, "
                            "out-of-plane |φ| up to {}°)",
                            num(lib_deg, 3), num(r.libration_amplitude_rad * 180 / constants::pi, 3),
                            num(r.out_of_plane_amplitude_rad * 180 / constants::pi, 3))
              : fmt::format("max |θ| after the stop {}°", num(lib_deg, 3));
  a.add(Assessment::above(lib_deg, c.marginal_libration_deg, c.fail_libration_deg), "final_libration",
        fmt::format("{} (marginal above {}°, fails above {}°)", measured, num(c.marginal_libration_deg),
                    num(c.fail_libration_deg)));
  assess_slack(a, r, c);
  assess_tension(a, r, c);
  a.add(r.collided ? VerdictLevel::fails : VerdictLevel::nominal, "recontact",
        r.collided ? fmt::format("the bodies met at t = {} s (run ended)", num(r.t_unstable_s, 5))
                   : "the bodies never came within 10⁻³ of the initial length of each other");
  if (on_spool && r.closed_loop) {
    const bool locked = r.closed_loop->spool_locked;
    a.add(locked && r.spool_lock_speed_m_s > c.fail_spool_lock_speed_m_s ? VerdictLevel::fails : VerdictLevel::nominal,
          "spool_exhaustion",
          locked ? fmt::format("the spool emptied at t = {} s with the tether leaving at {} m/s (fails above {} m/s)",
                               num(r.closed_loop->t_spool_locked_s, 5), num(r.spool_lock_speed_m_s, 3),
                               num(c.fail_spool_lock_speed_m_s))
                 : "the spool did not empty");
  }
  if (c.reel_out_criterion != "ignore") {
    // Named as the paper's only beside the paper's case (a mission of its own carries no paper text, issue #15).
    const std::string name = paper_case ? "the paper's reel-out criterion (AAS 97-406 Fig. 4: z₂ never below its "
                                          "initial value)"
                                        : "the reel-out criterion (z₂ never below its initial value)";
    const VerdictLevel bad = c.reel_out_criterion == "fails" ? VerdictLevel::fails : VerdictLevel::marginal;
    a.add(r.stable || r.collided ? VerdictLevel::nominal : bad, "reel_out_criterion",
          r.stable ? name + " holds" : fmt::format("{} is violated at t = {} s", name, num(r.t_unstable_s, 5)));
  }
  return v;
}

nlohmann::json to_json(const Verdict& v) {
  auto list = [](const std::vector<VerdictReason>& xs) {
    nlohmann::json out = nlohmann::json::array();
    for (const VerdictReason& x : xs)
      out.push_back({{"level", verdict_level_name(x.level)}, {"criterion", x.criterion}, {"text", x.text}});
    return out;
  };
  return {{"level", verdict_level_name(v.level)}, {"reasons", list(v.reasons)}, {"checks", list(v.checks)}};
}

nlohmann::json to_json(const VerdictCriteria& c) {
  return {{"marginal_libration_deg", c.marginal_libration_deg}, {"fail_libration_deg", c.fail_libration_deg},
          {"marginal_slack_events", c.marginal_slack_events},   {"fail_slack_events", c.fail_slack_events},
          {"fail_slack_orbit_fraction", c.fail_slack_orbit_fraction},
          {"marginal_tension_margin", c.marginal_tension_margin}, {"fail_tension_margin", c.fail_tension_margin},
          {"fail_spool_lock_speed_m_s", c.fail_spool_lock_speed_m_s}, {"reel_out_criterion", c.reel_out_criterion}};
}

std::string verdict_criterion_prose(const std::string& key) {
  std::string s = key;
  std::replace(s.begin(), s.end(), '_', ' ');
  return s;
}

std::string verdict_summary(const Verdict& v) {
  if (v.reasons.empty()) return verdict_level_name(v.level);
  std::string s = verdict_level_name(v.level);
  s += ": ";
  for (std::size_t i = 0; i < v.reasons.size(); ++i) {
    if (i) s += "; ";
    s += fmt::format("{} ({})", verdict_criterion_prose(v.reasons[i].criterion), verdict_level_name(v.reasons[i].level));
  }
  return s;
}

}  // namespace dtes::deployment
