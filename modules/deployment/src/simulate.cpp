// Two-body massless-tether integration (MODEL.md §2–5) with Dormand–Prince 5(4) dense output (Boost.Odeint), in
// centre-of-mass and tether-frame coordinates (two_body.hpp: why, and the error norm).
// The right-hand side is smooth only between events, so the run is cut into segments:
//  * the reel's breakpoints (an open-loop law's knots) are integration end points (reel.hpp begin_segment);
//  * the tether is integrated in a fixed mode (taut: T = EAξ + cAξ̇ unclamped; slack: T = 0); the switching
//    function g = min(ξ, ξ + (c/E)ξ̇) is located on the dense output (events.hpp) and the stepper restarted there;
//  * the reel's own event functions are located the same way (the step is cut there, on_event, restart).
#include <boost/numeric/odeint.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <utility>

#include "dtes/constants.hpp"
#include "dtes/error.hpp"
#include "dtes/deployment/deployment.hpp"
#include "diagnostics.hpp"
#include "dynamics.hpp"
#include "events.hpp"
#include "two_body.hpp"

namespace dtes::deployment {

double tau_minus_one(double u) { return detail::tau_minus_one_inline(u); }

std::array<double, 3> free_body_acceleration(const Orbit& o, const std::array<double, 3>& r,
                                             const std::array<double, 3>& v) {
  std::array<double, 3> a;
  detail::FrameGravity(o).accel<3>(r.data(), v.data(), a.data());
  return a;
}

namespace {

namespace odeint = boost::numeric::odeint;

using namespace detail::two_body;

// One massless run. Reel is OpenLoopReel (final: the compiler calls its evaluate() directly on this hot path) or
// ReelModel. run() integrates segment by segment (the reel's breakpoints), each step in integrate_step().
template <int D, int R, class Reel>
class TwoBodyRun {
 public:
  using StateT = State<D, R>;
  TwoBodyRun(const Settings& st, const Common& cm, Reel& reel) : st_(st), cm_(cm), reel_(reel) {
    p_.g = detail::FrameGravity(cm.orbit);
    p_.M1 = cm.main.mass_kg;
    p_.M2 = cm.sub.mass_kg;
    p_.EA = detail::axial_stiffness_N(cm.tether);  // n strands sharing the load (tether_strands.hpp)
    p_.damping = detail::MaterialDamping(cm.tether, cm.reduced_mass_kg());
    M_ = p_.M1 + p_.M2;
    p_.share1 = p_.M2 / M_;
    p_.share2 = p_.M1 / M_;
    p_.inv_mr = 1.0 / cm.reduced_mass_kg();
    if (st.damper.enabled) {
      p_.k_d = st.damper.stiffness_N_m;
      p_.c_d = st.damper.damping_N_s_m;
    }
    damper_on_ = st.damper.enabled;  // active from the start, in every law phase

    res_.dimensions = D;
    res_.t_decel_start_s = reel.t_decel_start_s();
    res_.t_deploy_end_s = reel.t_deploy_end_s();
    res_.t_end_s = st.horizon_s > 0 ? st.horizon_s : res_.t_deploy_end_s + st.on_station_s;
    res_.final_free_length_m = reel.final_length_m();
    res_.gravity_gradient_tension_N = 3.0 * p_.g.w2 * cm.reduced_mass_kg() * reel.final_length_m();
    res_.breaking_load_N = detail::tether_breaking_load_N(cm.tether);

    // Initial conditions (MODEL.md §5): centre of mass at rest at O.
    {
      const auto bodies = detail::initial_bodies(st, p_.M1, p_.M2);
      std::array<std::array<double, D>, 4> rv;  // r1, r2, v1, v2
      for (int b = 0; b < 2; ++b)
        for (int c = 0; c < D; ++c) {
          rv[b][c] = bodies[b].r[detail::xyz_index(D, c)];
          rv[2 + b][c] = bodies[b].v[detail::xyz_index(D, c)];
        }
      x_ = detail::two_body_state<D, R>(p_, rv[0], rv[1], rv[2], rv[3]);
    }
    if constexpr (R > 0) reel.initial_state(&x_[Lay<D>::reel]);
    const double z2_initial = detail::two_body_frame<D, R>(x_, p_).r2[D - 1];
    l_collide_ = 1e-3 * st.law.initial_length_m();

    // --- diagnostics at one time point ---
    diag_.emplace(res_, z2_initial, st.stop_when_unstable);
    diag_->set_axial_mode(cm.reduced_mass_kg(), p_.EA);
    diag_->use_located_switches(st.absolute_tolerance, st.relative_tolerance);

    // Segment ends: knots inside the run, then the end.
    for (double k : reel.breakpoints_s())
      if (k > 0 && k < res_.t_end_s) ends_.push_back(k);
    ends_.push_back(res_.t_end_s);

    dt_out_ = st.output_interval_s;
    if (st.keep_samples) res_.samples.reserve(static_cast<std::size_t>(res_.t_end_s / dt_out_) + 2);
    // On-station length record for the axial-mode decay time, 1/20 of the axial period apart (bounded).
    station_.emplace(res_, detail::axial_period_s(cm, reel.final_length_m(), p_.k_d));
  }

  Result run() {
    reel_.begin_segment(0);
    taut_ = g_of(x_, 0) >= 0;
    // Start state diagnostics.
    const Sample q0 = sample_at(0, x_);
    observe(q0);
    if (st_.keep_samples) res_.samples.push_back(q0);
    next_out_ = 1;
    dt_ = 0.01 * std::sqrt(cm_.reduced_mass_kg() * st_.law.initial_length_m() / p_.EA);  // ~ axial period / 600
    // Reel events: values at the last accepted point (a sign change over a step is an event).
    n_events_ = reel_.event_count();
    ev_prev_.resize(static_cast<std::size_t>(n_events_));
    reel_events_at(x_, 0, ev_prev_);
    ev_hi_.resize(ev_prev_.size());
    for (double t_seg_end : ends_) {
      if (stop_) break;
      reel_.begin_segment(t_);
      TwoBody<D, R, Reel> sys{&p_, &reel_, taut_, damper_on_, &evals_};
      restart();
      while (t_ < t_seg_end && !stop_) integrate_step(sys, t_seg_end);
    }
    // Sample at the final time from the final state.
    reel_.begin_segment(t_);
    const Sample qe = sample_at(t_, x_);
    if (st_.keep_samples && !stop_ && (res_.samples.empty() || res_.samples.back().t_s < res_.t_end_s))
      res_.samples.push_back(qe);
    res_.final_length_m = qe.length_m;
    res_.taut_at_end = qe.tension_N > 0;
    res_.final_damper_extension_m = x_[Lay<D>::damper];
    if constexpr (R > 0) reel_.on_finish(t_, &x_[Lay<D>::reel]);
    else reel_.on_finish(t_, nullptr);
    reel_.report(res_);
    station_->finish();
    res_.rhs_evaluations = evals_;
    diag_->finish();
    return std::move(res_);
  }

 private:
  Sample sample_at(double t, const StateT& s) const {
    const auto f = detail::two_body_frame<D, R>(s, p_);
    const TetherKinematics k = kinematics<D, R, Reel>(f, s, reel_, t);
    const TetherForce tf = tether_force(p_, k, s[Lay<D>::damper], damper_on_);
    Sample q{};
    q.t_s = t;
    q.x1_m = f.r1[0]; q.z1_m = f.r1[D - 1]; q.x2_m = f.r2[0]; q.z2_m = f.r2[D - 1];
    q.vx1_m_s = f.v1[0]; q.vz1_m_s = f.v1[D - 1]; q.vx2_m_s = f.v2[0]; q.vz2_m_s = f.v2[D - 1];
    if constexpr (D == 3) {
      q.y1_m = f.r1[1]; q.y2_m = f.r2[1]; q.vy1_m_s = f.v1[1]; q.vy2_m_s = f.v2[1];
    }
    q.free_length_m = k.l0;
    q.exit_velocity_m_s = k.l0dot;
    q.length_m = k.l;
    q.tension_N = switching(p_, k, tf) > 0 ? tf.T_taut : 0.0;  // physical tension: exactly 0 when slack
    q.damper_extension_m = s[Lay<D>::damper];
    q.theta_rad = std::atan2(f.e[0], f.e[D - 1]);  // atan2(x₂ − x₁, z₂ − z₁)
    if constexpr (D == 3) q.phi_rad = std::asin(std::clamp(f.e[1], -1.0, 1.0));
    return q;
  }
  void observe(const Sample& q) {
    last_observed_ = q;
    if (diag_->observe(q, (p_.M1 * q.x1_m + p_.M2 * q.x2_m) / M_)) stop_ = true;
    if (q.length_m < l_collide_) {
      diag_->collision(q.t_s);
      stop_ = true;
    }
  }
  // The quantities whose run maxima are reported: tension, |θ|, swing |x₂ − x_cm|, |φ|.
  double peak_metric(const Sample& q, int m) const {
    if (m == 0) return q.tension_N;
    if (m == 1) return std::abs(q.theta_rad);
    if (m == 2) return std::abs(q.x2_m - (p_.M1 * q.x1_m + p_.M2 * q.x2_m) / M_);
    return std::abs(q.phi_rad);
  }
  // Observations of the step (t0, t1]: its middle, each reported quantity's interior peak located on the dense
  // output (events.hpp refine_maximum) and the end, in time order (the diagnostics integrate over them).
  void observe_step(double t0, double t1, const StateT& x1) {
    const double tm = 0.5 * (t0 + t1);
    const Sample qa = last_observed_, qm = sample_at(tm, state_at(tm)), qc = sample_at(t1, x1);
    std::array<double, 5> at{tm};
    int n = 1;
    for (int m = 0; m < (D == 3 ? 4 : 3) && t1 > t0; ++m) {
      auto f = [&](double t) { return peak_metric(sample_at(t, state_at(t)), m); };
      const double fa = peak_metric(qa, m), fm = peak_metric(qm, m), fc = peak_metric(qc, m);
      if (fm > fa && fm > fc) {
        at[n++] = detail::refine_maximum(f, t0, fa, tm, fm, t1, fc);
        continue;
      }
      // A peak beside the middle (rising to it past an end's value): the parabola's vertex brackets it.
      const double u = detail::parabola_vertex(t0, fa, tm, fm, t1, fc);
      if (!(u > t0 && u < t1)) continue;
      const double fu = f(u);
      if (u > tm && fu > fc && fu > fm) at[n++] = detail::refine_maximum(f, tm, fm, u, fu, t1, fc);
      else if (u < tm && fu > fa && fu > fm) at[n++] = detail::refine_maximum(f, t0, fa, u, fu, tm, fm);
    }
    for (int i = 1; i < n; ++i)  // time order (n ≤ 5: insertion, not std::sort's introsort set-up)
      for (int j = i; j > 0 && at[j] < at[j - 1]; --j) std::swap(at[j], at[j - 1]);
    for (int i = 0; i < n; ++i) observe(at[i] == tm ? qm : sample_at(at[i], state_at(at[i])));
    observe(qc);
  }
  template <class StateAt>
  void emit_outputs_until(double t_hi, StateAt&& state_at, bool inclusive) {
    auto due = [&](double to) { return !(to > res_.t_end_s || (inclusive ? to > t_hi : to >= t_hi)); };
    while (true) {
      const double to = static_cast<double>(next_out_) * dt_out_;
      if (!due(to)) break;
      if (st_.keep_samples) res_.samples.push_back(sample_at(to, state_at(to)));
      ++next_out_;
    }
    while (true) {
      const double tr = station_->next_time();
      if (!due(tr)) break;
      station_->add(tr, state_at(tr)[Lay<D>::l]);
    }
  }
  void reel_events_at(const StateT& xs, double tt, std::vector<double>& out) const {
    const auto f = detail::two_body_frame<D, R>(xs, p_);
    for (int i = 0; i < n_events_; ++i) out[static_cast<std::size_t>(i)] = reel_.event(i, reel_input<D, R>(f, xs, tt));
  }
  double g_of(const StateT& xs, double tt) const {
    const auto f = detail::two_body_frame<D, R>(xs, p_);
    const TetherKinematics kk = kinematics<D, R, Reel>(f, xs, reel_, tt);
    return switching(p_, kk, tether_force(p_, kk, xs[Lay<D>::damper], damper_on_));
  }
  // The stepper (re)starts from x_ at t_ (the frame renormalised: two_body.hpp).
  void restart() {
    detail::renormalise_frame<D, R>(x_);
    dense_.initialize(x_, t_, dt_);
  }
  StateT state_at(double tt) const {
    StateT out;
    dense_.calc_state(tt, out);
    return out;
  }

  // One accepted step of the segment ending at t_seg_end; cut at the earliest located slack/taut switch or reel
  // event, with the diagnostics and outputs up to the cut.
  void integrate_step(TwoBody<D, R, Reel>& sys, double t_seg_end) {
    sys.taut = taut_;
    const auto [tp, tn] = dense_.do_step(std::ref(sys));
    ++res_.steps;
    dt_ = dense_.current_time_step();
    const bool past_end = tn >= t_seg_end;
    const double t_hi = past_end ? t_seg_end : tn;
    if (past_end) dense_.calc_state(t_hi, tmp_);
    const StateT& x_hi = past_end ? tmp_ : dense_.current_state();
    const double g_hi = g_of(x_hi, t_hi);
    auto at = [&](double tt) { return state_at(tt); };
    const bool inconsistent = taut_ ? g_hi < 0 : g_hi > 0;
    double t_stop = t_hi;
    StateT x_stop = x_hi;
    bool switched = false;
    if (inconsistent && armed_) {
      // Locate g = 0 in (tp, t_hi] on the dense output; t_stop is the first point on the new mode's side.
      t_stop = detail::locate_sign_change([&](double c) { return g_of(state_at(c), c); }, tp,
                                          g_of(dense_.previous_state(), tp), t_hi, g_hi);
      x_stop = state_at(t_stop);
      switched = true;
    } else if (inconsistent) {
      switched = true;  // a graze shorter than one step: switch at the step end
    } else if (!armed_ && (taut_ ? g_hi > 0 : g_hi < 0)) {
      armed_ = true;
    }
    // A reel event before the switch point (or the step end) ends the step there instead; the mode is kept
    // (a pending switch is seen again on the next step).
    int reel_event = -1;
    if (n_events_ > 0) {
      reel_events_at(x_hi, t_hi, ev_hi_);
      for (int i = 0; i < n_events_; ++i) {
        const double g0 = ev_prev_[static_cast<std::size_t>(i)], g1 = ev_hi_[static_cast<std::size_t>(i)];
        if ((g0 < 0) == (g1 < 0)) continue;
        const double te = detail::locate_sign_change(
            [&](double c) {
              const StateT xc = state_at(c);
              return reel_.event(i, reel_input<D, R>(detail::two_body_frame<D, R>(xc, p_), xc, c));
            },
            tp, g0, t_hi, g1);
        if (te < t_stop || (reel_event < 0 && te <= t_stop && !switched)) {
          t_stop = te;
          reel_event = i;
        }
      }
      if (reel_event >= 0) {
        x_stop = state_at(t_stop);
        switched = false;
      }
    }
    // Diagnostics over the step (its middle, the peaks, the end), outputs up to t_stop.
    observe_step(tp, t_stop, x_stop);
    emit_outputs_until(t_stop, at, false);
    t_ = t_stop;
    x_ = x_stop;
    if (reel_event >= 0) {
      // Every reel event that changed sign up to the cut fires here (simultaneous events must not hide).
      reel_events_at(x_, t_, ev_hi_);
      for (int i = 0; i < n_events_; ++i) {
        if ((ev_prev_[static_cast<std::size_t>(i)] < 0) == (ev_hi_[static_cast<std::size_t>(i)] < 0)) continue;
        if constexpr (R > 0) reel_.on_event(i, t_, &x_[Lay<D>::reel]);
        else reel_.on_event(i, t_, nullptr);
      }
      if (!past_end || t_stop < t_seg_end) restart();
      else t_ = t_seg_end;
    } else if (switched) {
      if (taut_) diag_->slack_begins(t_);  // counted when it ends, if resolved (diagnostics.hpp)
      else diag_->slack_ends(t_, last_observed_.free_length_m);
      taut_ = !taut_;
      armed_ = false;
      if (!past_end || t_stop < t_seg_end) restart();
    } else if (past_end) {
      t_ = t_seg_end;  // exact knot time
    }
    if (n_events_ > 0) reel_events_at(x_, t_, ev_prev_);
    if (res_.steps > 20'000'000) throw detail::integration_failed(st_, "the step limit (20 000 000) was reached", t_);
  }

  const Settings& st_;
  const Common& cm_;
  Reel& reel_;
  Params p_;
  double M_ = 0, l_collide_ = 0, dt_out_ = 0, dt_ = 0, t_ = 0;
  bool damper_on_ = false, stop_ = false, taut_ = false;
  bool armed_ = false;  // the switching function has been seen strictly on the current mode's side
  Result res_;
  Sample last_observed_{};  // the diagnostics' latest sample (the start of the next step)
  StateT x_{}, tmp_;
  std::optional<detail::Diagnostics> diag_;
  std::optional<detail::AxialRecord> station_;
  std::vector<double> ends_, ev_prev_, ev_hi_;
  long next_out_ = 0, evals_ = 0;
  int n_events_ = 0;
  // Dormand–Prince 5(4) with dense output, the error norm of two_body.hpp.
  using Checker = detail::TwoBodyErrorChecker<D, R>;
  using Controlled = odeint::controlled_runge_kutta<odeint::runge_kutta_dopri5<StateT>, Checker>;
  odeint::dense_output_runge_kutta<Controlled> dense_{
      Controlled(Checker{st_.absolute_tolerance, st_.relative_tolerance})};
};

template <int D, int R, class Reel>
Result simulate(const Settings& st, const Common& cm, Reel& reel) {
  return TwoBodyRun<D, R, Reel>(st, cm, reel).run();
}

// The massless model with the run's reel: no extra reel states (the open-loop laws) keeps the minimal state.
template <int D>
Result simulate(const Settings& s, const Common& common) {
  const std::unique_ptr<ReelModel> reel = make_reel(s, common);
  const int n = reel->state_count();
  if (n < 0 || n > kMaxReelStates)
    throw std::invalid_argument("deployment: a reel model declares more extra states than kMaxReelStates");
  if (auto* open = dynamic_cast<OpenLoopReel*>(reel.get())) return simulate<D, 0>(s, common, *open);
  return n == 0 ? simulate<D, 0>(s, common, *reel) : simulate<D, kMaxReelStates>(s, common, *reel);
}

// Measured end of deployment (Result::t_deployed_s): the spool locking, else the first sample with the free
// length within 0.5 % of its final value. With a locked spool, the exit speed of the last sample before it.
void measure_deployment_end(Result& r) {
  if (r.closed_loop && r.closed_loop->spool_locked) {
    r.t_deployed_s = r.closed_loop->t_spool_locked_s;
    for (const Sample& q : r.samples)
      if (q.t_s < r.t_deployed_s) r.spool_lock_speed_m_s = q.exit_velocity_m_s;
    return;
  }
  if (r.samples.empty()) return;
  const double lf = r.samples.back().free_length_m;
  for (const Sample& q : r.samples)
    if (std::abs(q.free_length_m - lf) <= 5e-3 * lf) {
      r.t_deployed_s = q.t_s;
      return;
    }
}

}  // namespace

Result run(const Settings& s, const Common& common) {
  if (s.closed_loop && s.tether_model == TetherModel::beads)
    throw InputError("/deployment/tether_model: the closed-loop laws and the deployer run with the massless tether "
                     "only (they measure the end-body distance)");
  // A law on a spool (the passive deployer, reference tracking on the barberpole brake): the verdict's spool criterion.
  const bool deployer = s.closed_loop && deployer_of(*s.closed_loop) != nullptr;
  // The verdict, and with a flight's outcome the verdict against it (either tether model).
  auto judge = [&](Result& r) {
    r.verdict = assess_deployment(r, s.verdict, deployer, common.is_paper_case());
    if (s.observed && !s.observed->outcome.empty()) r.flight_verdict = compare_verdict_with_flight(*s.observed, r.verdict);
  };
  if (s.tether_model == TetherModel::beads) {
    Result rb = run_beads(s, common);
    measure_deployment_end(rb);
    rb.orbital_period_s = 2 * constants::pi / common.orbit.rate_rad_s;
    judge(rb);
    return rb;
  }
  Result r = s.dimensions == 3 ? simulate<3>(s, common) : simulate<2>(s, common);
  measure_deployment_end(r);
  r.orbital_period_s = 2 * constants::pi / common.orbit.rate_rad_s;
  if (s.observed) r.flight_comparison = compare_with_flight(*s.observed, r);
  if (s.damper.enabled && s.damper.compare_without) {  // the same run without the damper, for the report
    Settings u = s;
    u.damper.enabled = false;
    u.keep_samples = false;
    const Result ru = s.dimensions == 3 ? simulate<3>(u, common) : simulate<2>(u, common);
    r.undamped_length_decay_time_s = ru.length_decay_time_s;
    r.undamped_axial_amplitude_start_m = ru.axial_amplitude_start_m;
    r.undamped_axial_amplitude_end_m = ru.axial_amplitude_end_m;
    r.undamped_length_half_range_m = ru.on_station_length_half_range_m;
    r.undamped_tension_half_range_N = ru.on_station_tension_half_range_N;
  }
  judge(r);
  return r;
}

}  // namespace dtes::deployment
