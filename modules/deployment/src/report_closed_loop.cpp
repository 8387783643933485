// The closed-loop part of the "Deployment" report section (closed_loop.hpp): law and actuator limits, time at a
// limit, the linearised closed loop's roots and decay times, and the flight comparison (flight with its stated
// precision, model, difference; flight_compare.cpp builds the rows and the verdict sentence).
#include <fmt/format.h>

#include <cmath>

#include "dtes/constants.hpp"
#include "dtes/deployment/deployment.hpp"

namespace dtes::deployment {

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
    std::vector<std::string> readings;
    for (const FlightComparison& x : r.flight_comparison) {
      f.rows.push_back({x.quantity, flight_figure_text(x), num(x.model, 4) + " " + x.unit, flight_difference_text(x),
                        x.basis});
      if (!x.reading.empty()) readings.push_back(fmt::format("{} {} — {}", x.quantity, flight_figure_text(x), x.reading));
    }
    sec.table(f);
    // The precision a row is judged by is a reading of the source's words, an assumption: said as one.
    if (!readings.empty())
      sec.note(fmt::format("Flight precision as read from the source: {}.", fmt::join(readings, "; ")));
  }
  if (s.observed && r.flight_verdict) sec.note(flight_verdict_text(*s.observed, *r.flight_verdict, r.verdict));
}

}  // namespace dtes::deployment
