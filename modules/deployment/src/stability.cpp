// Stability maps: Fig. 4 (minimum v0 vs initial swing rate) and Fig. 6 (tension oscillation vs brake length).
#include "dtes/deployment/stability.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "dtes/deployment/deployment.hpp"
#include "dtes/parallel.hpp"

namespace dtes::deployment {

StabilitySettings parse_stability_settings(JsonObject& o, double l_init, double lf) {
  StabilitySettings s;
  if (o.has("swing_rate_range_rad_s")) {
    const auto r = o.number_array("swing_rate_range_rad_s", Bound::any(), 3);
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
    const auto r = o.number_array("exit_velocity_range_m_s", Bound::positive(), 2);
    if (r.size() != 2 || !(r[1] > r[0])) o.fail("exit_velocity_range_m_s", "expected [min, max] with 0 < min < max");
    s.exit_velocity_min_m_s = r[0];
    s.exit_velocity_max_m_s = r[1];
  }
  s.exit_velocity_tolerance_m_s = o.number_or("exit_velocity_tolerance_m_s", 1e-3, Bound::positive());
  // Below ~1e-9 of the bracket the bisection would only split adjacent doubles (it stops there anyway).
  if (!(s.exit_velocity_tolerance_m_s >= 1e-9 * s.exit_velocity_max_m_s))
    o.fail("exit_velocity_tolerance_m_s",
           fmt::format("{} m/s is below 1e-9 of the exit velocity range's maximum {} m/s", s.exit_velocity_tolerance_m_s,
                       s.exit_velocity_max_m_s));
  s.horizon_s = o.number_or("horizon_s", 10000.0, Bound::positive());
  if (o.has("brake_lengths_m")) {
    s.brake_lengths_m = o.number_array("brake_lengths_m", Bound::positive(), 0);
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

StabilityResult run_stability(const Settings& s, const Common& c) {
  const DeploymentLaw& law = s.law;
  if (law.kind != "constant_then_brake")
    throw InputError(fmt::format("/deployment/law/kind: the stability maps vary the exit velocity and brake length of a "
                                 "\"constant_then_brake\" law, this mission has \"{}\"", law.kind));
  const double l_init = law.initial_length_m(), lf = law.final_length_m();
  const double l1_mission = law.pieces()[1].free_length_m;
  const double v0_mission = law.pieces()[0].exit_velocity_m_s;
  const StabilitySettings& ss = s.stability;
  StabilityResult res;
  res.settings = ss;
  res.mission_exit_velocity_m_s = v0_mission;

  auto stable_at = [&](double W, double v0) {
    Settings t = s;
    t.law = DeploymentLaw::constant_then_brake(l_init, v0, l1_mission, lf);
    t.initial_separation_rate_m_s = v0;
    t.initial_swing_rate_rad_s = W;
    t.horizon_s = ss.horizon_s;
    t.keep_samples = false;
    t.stop_when_unstable = true;
    t.damper.compare_without = false;  // only .stable is used: no second, undamped run
    return run(t, c).stable;
  };

  const int n = ss.swing_rate_points;
  res.swing_rate_map.resize(static_cast<std::size_t>(n));
  parallel_for(
      static_cast<std::size_t>(n),
      [&](std::size_t i) {
        SwingRatePoint& p = res.swing_rate_map[i];
        p.swing_rate_rad_s = n == 1 ? ss.swing_rate_from_rad_s
                                    : ss.swing_rate_from_rad_s + (ss.swing_rate_to_rad_s - ss.swing_rate_from_rad_s) *
                                                                     static_cast<double>(i) / (n - 1);
        double lo = ss.exit_velocity_min_m_s, hi = ss.exit_velocity_max_m_s;
        ++p.runs;
        if (!stable_at(p.swing_rate_rad_s, hi)) return;  // none in the bracket
        ++p.runs;
        if (stable_at(p.swing_rate_rad_s, lo)) {
          p.min_exit_velocity_m_s = lo;
          p.at_bracket_minimum = true;
          return;
        }
        // Stops at the tolerance, when the bracket cannot be split any more (adjacent doubles), or after
        // kMaxBisections halvings (2^-60 of the bracket: far below any tolerance the parser accepts).
        constexpr int kMaxBisections = 60;
        for (int it = 0; it < kMaxBisections && hi - lo > ss.exit_velocity_tolerance_m_s; ++it) {
          const double mid = 0.5 * (lo + hi);
          if (mid <= lo || mid >= hi) break;
          ++p.runs;
          (stable_at(p.swing_rate_rad_s, mid) ? hi : lo) = mid;
        }
        p.min_exit_velocity_m_s = hi;
      },
      ss.threads);

  const std::vector<double> brakes =
      ss.brake_lengths_m ? *ss.brake_lengths_m : std::vector<double>{l1_mission, lf - (lf - l1_mission) / 5};
  res.settings.brake_lengths_m = brakes;
  res.brake_scan.resize(brakes.size());
  parallel_for(
      brakes.size(),
      [&](std::size_t i) {
        BrakeLengthPoint& b = res.brake_scan[i];
        b.brake_length_m = brakes[i];
        Settings t = s;
        t.law = DeploymentLaw::constant_then_brake(l_init, v0_mission, b.brake_length_m, lf);
        t.damper.compare_without = false;  // the undamped comparison is not reported here
        const Result r = run(t, c);
        b.t_decel_start_s = r.t_decel_start_s;
        b.t_deploy_end_s = r.t_deploy_end_s;
        b.max_tension_N = r.max_tension_N;
        b.on_station_tension_half_range_N = r.on_station_tension_half_range_N;
        b.on_station_length_half_range_m = r.on_station_length_half_range_m;
        b.libration_amplitude_rad = r.libration_amplitude_rad;
        for (std::size_t k : report::thin_indices(r.samples.size(), 3000)) {
          b.t_s.push_back(r.samples[k].t_s);
          b.tension_N.push_back(r.samples[k].tension_N);
        }
      },
      ss.threads);
  return res;
}

nlohmann::json to_json(const StabilityResult& r) {
  nlohmann::json j;
  j["horizon_s"] = r.settings.horizon_s;
  j["exit_velocity_range_m_s"] = {r.settings.exit_velocity_min_m_s, r.settings.exit_velocity_max_m_s};
  j["exit_velocity_tolerance_m_s"] = r.settings.exit_velocity_tolerance_m_s;
  j["mission_exit_velocity_m_s"] = r.mission_exit_velocity_m_s;
  j["swing_rate_map"] = nlohmann::json::array();
  for (const auto& p : r.swing_rate_map)
    j["swing_rate_map"].push_back({{"swing_rate_rad_s", p.swing_rate_rad_s},
                                   {"min_exit_velocity_m_s", p.min_exit_velocity_m_s
                                                                 ? nlohmann::json(*p.min_exit_velocity_m_s)
                                                                 : nlohmann::json(nullptr)},
                                   {"at_bracket_minimum", p.at_bracket_minimum},
                                   {"runs", p.runs}});
  j["brake_scan"] = nlohmann::json::array();
  for (const auto& b : r.brake_scan)
    j["brake_scan"].push_back({{"brake_length_m", b.brake_length_m},
                               {"t_decel_start_s", b.t_decel_start_s},
                               {"t_deploy_end_s", b.t_deploy_end_s},
                               {"max_tension_N", b.max_tension_N},
                               {"on_station_tension_half_range_N", b.on_station_tension_half_range_N},
                               {"on_station_length_half_range_m", b.on_station_length_half_range_m},
                               {"libration_amplitude_rad", b.libration_amplitude_rad}});
  return j;
}

void add_stability_report_section(report::Document& doc, const Common&, const Settings& s, const StabilityResult& r) {
  using report::num;
  auto& sec = doc.add_section("Deployment stability");
  sec.paragraph(fmt::format(
      "Minimum exit velocity v₀ that deploys stably for each initial swing rate W (the paper's Fig. 4): bisection on "
      "v₀ in [{}, {}] m/s to {} m/s over a {} s horizon; brake at {} m, final length {} m. Unstable means the "
      "subsatellite's z fell below its initial value (or the bodies met).",
      num(r.settings.exit_velocity_min_m_s), num(r.settings.exit_velocity_max_m_s),
      num(r.settings.exit_velocity_tolerance_m_s), num(r.settings.horizon_s), num(s.law.pieces()[1].free_length_m),
      num(s.law.final_length_m())));
  report::Table t;
  t.caption = "Minimum stable exit velocity vs initial swing rate";
  t.header = {"W [rad/s]", "min v₀ [m/s]", "runs"};
  report::Figure f{"stability_min_exit_velocity", "Minimum exit velocity for a stable deployment",
                   "initial swing rate W [rad/s]", "minimum v₀ [m/s]", {}, false, false, false,
                   "The paper's Fig. 4: a positive W (subsatellite pushed forward) needs a larger v₀; points at the "
                   "bracket minimum mean the true minimum is at or below it."};
  report::Series ser{"min v₀", {}, {}, true};
  for (const auto& p : r.swing_rate_map) {
    t.rows.push_back({num(p.swing_rate_rad_s, 4),
                      p.min_exit_velocity_m_s ? (p.at_bracket_minimum ? "≤ " : "") + num(*p.min_exit_velocity_m_s, 4)
                                              : fmt::format("> {}", num(r.settings.exit_velocity_max_m_s)),
                      std::to_string(p.runs)});
    if (p.min_exit_velocity_m_s) {
      ser.x.push_back(p.swing_rate_rad_s);
      ser.y.push_back(*p.min_exit_velocity_m_s);
    }
  }
  f.series.push_back(ser);
  sec.table(t);
  if (!ser.x.empty()) sec.figure(f);

  if (!r.brake_scan.empty()) {
    report::Table b;
    b.caption = fmt::format("Tension after the stop vs brake length (the paper's Fig. 6), v₀ = {} m/s",
                            num(r.mission_exit_velocity_m_s));
    b.header = {"brake length l₁ [m]", "t₁ [s]", "t₂ [s]", "max tension [N]", "tension oscillation after stop [N]",
                "libration after stop [rad]"};
    report::Figure ft{"stability_brake_tension", "Tension for different brake lengths", "time [s]", "tension [N]",
                      {}, false, false, false, "The paper's Fig. 6: tension vs time for each brake length l₁."};
    double t_lo = 1e300, t_hi = 0;
    for (const auto& p : r.brake_scan) {
      b.rows.push_back({num(p.brake_length_m, 6), num(p.t_decel_start_s, 6), num(p.t_deploy_end_s, 6),
                        num(p.max_tension_N, 4), num(p.on_station_tension_half_range_N, 3),
                        num(p.libration_amplitude_rad, 3)});
      ft.series.push_back({fmt::format("l₁ = {} m", num(p.brake_length_m, 6)), p.t_s, p.tension_N, false});
      t_lo = std::min(t_lo, p.t_decel_start_s - 1000);
      t_hi = std::max(t_hi, p.t_deploy_end_s + 3000);
    }
    sec.table(b);
    sec.figure(ft);
    report::Figure fz = ft;
    fz.id = "stability_brake_tension_final";
    fz.title = "Tension in the final phase of deployment";
    fz.caption = "Fig. 6 (right): the final phase, from 1 000 s before the earliest brake start.";
    for (auto& ser2 : fz.series) {
      report::Series z{ser2.name, {}, {}, false};
      for (std::size_t k = 0; k < ser2.x.size(); ++k)
        if (ser2.x[k] >= t_lo && ser2.x[k] <= t_hi) {
          z.x.push_back(ser2.x[k]);
          z.y.push_back(ser2.y[k]);
        }
      ser2 = z;
    }
    sec.figure(fz);
  }
  sec.note("The bisection assumes the stable exit velocities form one interval v₀ ≥ v*; each map point is computed "
           "independently (deterministic whatever the thread count).");
}

}  // namespace dtes::deployment
