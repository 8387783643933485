// The closed-loop part of the "Deployment" report section (closed_loop.hpp): law and actuator limits, time at a
// limit, the linearised closed loop's roots and decay times, and the flight comparison (flight, model, difference).
#include <fmt/format.h>

#include <cmath>

#include "dtes/constants.hpp"
#include "dtes/deployment/deployment.hpp"

namespace dtes::deployment {

std::vector<FlightComparison> compare_with_flight(const ObservedDeployment& ob, const Result& r) {
  std::vector<FlightComparison> out;
  const double deg = 180.0 / constants::pi;
  if (ob.final_length_m > 0)
    out.push_back({"final length", "m", ob.final_length_m, r.final_free_length_m, false,
                   "free length at the end of the run"});
  if (ob.deployment_time_s > 0 && r.t_deployed_s >= 0)
    out.push_back({"deployment time", "s", ob.deployment_time_s, r.t_deployed_s, false,
                   "free length within 0.5 % of its final value, or the spool locking"});
  if (ob.max_libration_deg >= 0)
    out.push_back({"libration after deployment", "deg", ob.max_libration_deg, r.libration_amplitude_rad * deg, true,
                   fmt::format("max |θ| after the nominal end of deployment (over the whole run, short-tether "
                               "phase included: {:.1f} deg)", r.max_libration_rad * deg)});
  if (ob.swing_deg >= 0)
    out.push_back({"swing at the end of deployment", "deg", ob.swing_deg, r.libration_amplitude_rad * deg, false,
                   "max |θ| after the nominal end of deployment"});
  if (ob.final_speed_m_s >= 0)
    out.push_back({"final tether speed", "m/s", ob.final_speed_m_s, std::abs(r.final_exit_velocity_m_s), true,
                   fmt::format("|l̇₀|, the tether's speed at the deployer, at the nominal end of deployment (the "
                               "body distance rate l̇ there, axial oscillation included: {:.4f} m/s)",
                               r.final_length_rate_m_s)});
  return out;
}

void add_closed_loop_report(report::Section& sec, const Settings& s, const Result& r) {
  using report::num;
  if (s.closed_loop && r.closed_loop) {
    const ClosedLoopSettings& c = *s.closed_loop;
    const ClosedLoopReport& q = *r.closed_loop;
    const std::string law = std::visit([&](const auto& m) { return m.describe(c); }, c.law);  // its own words
    report::Table t;
    t.caption = "Closed-loop law and actuator limits (MODEL.md §14)";
    t.header = {"quantity", "value"};
    t.rows = {{"law", law},
              {"tension loop time constant τ [s]", num(c.tension_loop_time_s)},
              {"maximum reel speed [m/s]", num(q.max_reel_speed_m_s)},
              {"time at an actuator limit (tension floor, reel speed, brake range, spool stuck) [s]",
               num(q.saturated_time_s, 4)},
              {"limit crossings (entries and exits)", std::to_string(q.saturation_events)}};
    std::visit([&](const auto& m) { m.report_rows(q, t.rows); }, c.law);  // its limits (floor, brake, spool)
    sec.table(t);
    if (q.linear) {
      report::Table lt;
      lt.caption = fmt::format("Linearised in-plane closed loop on station: {} (stability condition {}: {})",
                               "roots of the characteristic polynomial in s/ω", q.linear->condition,
                               q.linear->stable ? "met" : "NOT met");
      lt.header = {"root Re [1/s]", "root Im [rad/s]", "decay time −1/Re [s]"};
      for (const LinearRoot& x : q.linear->roots)
        lt.rows.push_back({num(x.re_per_s, 4), num(x.im_rad_s, 4), x.decay_time_s ? num(*x.decay_time_s, 4) : "none"});
      sec.table(lt);
      if (q.linear->loop_lag_s > 0 && q.linear->slowest_decay_time_s && q.linear->ideal_slowest_decay_time_s)
        sec.note(fmt::format("The roots include the tension loop's first-order lag τ = {} s (MODEL.md §14): slowest "
                             "decay {} s; the lag-free quartic of the literature gives {} s.",
                             num(q.linear->loop_lag_s), num(*q.linear->slowest_decay_time_s, 5),
                             num(*q.linear->ideal_slowest_decay_time_s, 5)));
      if (q.linear->settling_offset_m)
        sec.note(fmt::format("Where the law settles: its 3 l_r is the first-order gravity-gradient tension; a vertical "
                             "dumbbell needs 3 m_r ω² l [1 + (l/R)(M₁ − M₂)/M], so the loop settles "
                             "Δl = 3 l_r δ/(a − 3) = {} m long (δ = (l_r/R)(M₁ − M₂)/M; MODEL.md §14).",
                             num(*q.linear->settling_offset_m, 3)));
    }
    if (!c.note.empty()) sec.note("Mission assumptions: " + c.note);
  }
  if (!r.flight_comparison.empty()) {
    report::Table f;
    f.caption = fmt::format("Flight vs model ({})", s.observed ? s.observed->source : "");
    f.header = {"quantity", "flight", "model", "difference (model − flight)", "model basis"};
    for (const FlightComparison& x : r.flight_comparison) {
      std::string diff = num(x.difference(), 3) + " " + x.unit;
      if (x.upper_bound) diff += x.within_bound() ? " (within the flight's bound)" : " (outside the flight's bound)";
      else if (x.flight != 0) {
        // Signed, with a Unicode minus (num's); 2 significant digits: the flights' references are read off plots.
        const double pct = 100.0 * x.difference() / x.flight;
        diff += fmt::format(" ({}{} %)", pct > 0 ? "+" : "", num(pct, 2));
      }
      f.rows.push_back({x.quantity, (x.upper_bound ? "< " : "") + num(x.flight, 4) + " " + x.unit,
                        num(x.model, 4) + " " + x.unit, diff, x.basis});
    }
    sec.table(f);
  }
  if (s.observed && !s.observed->outcome.empty()) {
    const bool agree = s.observed->outcome == verdict_level_name(r.verdict.level);
    sec.note(fmt::format("Deployment verdict (MODEL.md §6.1) against the flight: the flight was {} ({}); the model's "
                         "verdict is {}{}.",
                         s.observed->outcome, s.observed->outcome_basis, verdict_summary(r.verdict),
                         agree ? ", the same" : " — the model and the flight disagree: see the criteria above"));
  }
}

}  // namespace dtes::deployment
