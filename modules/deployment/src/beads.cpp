// Lumped-mass (bead) tether (MODEL.md §7; Banerjee 1990, Kim & Vadali 1995 variable-length scheme). The equations
// and the state layout are in bead_chain.hpp (chain order: subsatellite, beads oldest first, main body; only the
// active beads are in the state), the stepper in rosenbrock_chain.hpp (why implicit: there).
// The deployer segment has free length l0 − n l_s; when it reaches `insert_at_segments`·l_s (a located event,
// events.hpp, on the dense output) a bead of mass ρA l_s is inserted at free-length distance l_s from the outer
// node, with the tether's local (linearly interpolated) material velocity; its mass and momentum are taken from the
// main body, so mass and momentum are conserved exactly and the momentum flux ρA l0'² of the paid-out tether reaches
// the deployed tether in these steps. Each segment's taut ↔ slack switch (the sign of min(ξ, ξ + cξ̇/E), the clamp
// of MODEL.md §3) is located the same way: the step ends there, and taut → slack is reported with time and segment.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "dtes/deployment/deployment.hpp"
#include "dtes/cancel.hpp"
#include "dtes/progress.hpp"
#include "diagnostics.hpp"
#include "events.hpp"
#include "rosenbrock_chain.hpp"

namespace dtes::deployment {

namespace {

using Vec = std::vector<double>;

// Beads of the whole run: one per insertion level (n + f_ins) l_s <= l_f.
int bead_capacity(double l_f, double l_s, double f_ins) {
  int n = 0;
  while ((n + f_ins) * l_s <= l_f && n <= 100000) ++n;
  return n;
}

// One bead-chain run: the set-up in the constructor, run() integrates segment by segment (the reel's breakpoints),
// each accepted step in integrate_step(), its events fired in fire_events().
template <int D>
class ChainRun {
 public:
  ChainRun(const Settings& st, const Common& cm) : st_(st), cm_(cm), law_(st.law), reel_(make_reel(st, cm)) {
    ch_.reel = reel_.get();
    ch_.reel_states = reel_->state_count();
    ch_.g = detail::FrameGravity(cm.orbit);
    const double A = detail::load_bearing_area_m2(cm.tether);  // n strands (tether_strands.hpp)
    ch_.EA = cm.tether.youngs_modulus_Pa * A;
    ch_.damping = detail::MaterialDamping(cm.tether, cm.reduced_mass_kg());
    const double lf = reel_->final_length_m();
    ch_.l_s = st.beads.segment_length_m > 0 ? st.beads.segment_length_m : lf / (st.beads.count + 1);
    ch_.m_b = cm.tether.density_kg_m3 * A * ch_.l_s;
    ch_.M1_0 = cm.main.mass_kg;
    ch_.M2 = cm.sub.mass_kg;
    f_ins_ = st.beads.insert_at_segments;
    n_max_ = bead_capacity(lf, ch_.l_s, f_ins_);
    // The beads' mass is taken from the main body as they are paid out: it must stay positive (BeadChain::mass, the
    // momentum transfer at insertion), i.e. the whole tether ρ·A·l_f must weigh less than the main body.
    const double tether_mass = cm.tether.density_kg_m3 * A * lf;
    if (!(tether_mass < ch_.M1_0 && n_max_ * ch_.m_b < ch_.M1_0))
      throw InputError(fmt::format(
          "/tether/density_kg_m3: the tether (ρ·A·l_f = {} kg/m³ × {:.4g} m² × {} m = {:.4g} kg) outweighs the main "
          "body ({} kg), which carries the undeployed tether in the bead model",
          cm.tether.density_kg_m3, A, lf, tether_mass, ch_.M1_0));

    res_.dimensions = D;
    res_.t_decel_start_s = reel_->t_decel_start_s();
    res_.t_deploy_end_s = reel_->t_deploy_end_s();
    res_.t_end_s = st.horizon_s > 0 ? st.horizon_s : res_.t_deploy_end_s + st.on_station_s;
    res_.final_free_length_m = lf;
    res_.gravity_gradient_tension_N = 3.0 * ch_.g.w2 * cm.reduced_mass_kg() * lf;
    res_.breaking_load_N = detail::tether_breaking_load_N(cm.tether);
    res_.bead_count = n_max_;
    res_.bead_segment_length_m = ch_.l_s;
    res_.bead_mass_kg = ch_.m_b;

    x_.assign(ch_.size(), 0.0);
    reel_->initial_state(x_.data() + ch_.reel_offset());
    {  // MODEL.md §5 initial conditions, the same as the massless model's (node 0 subsatellite, node 1 main body)
      const auto bodies = detail::initial_bodies(st, cm.main.mass_kg, cm.sub.mass_kg);
      for (int b = 0; b < 2; ++b)
        for (int c = 0; c < D; ++c) {
          const std::size_t k = static_cast<std::size_t>((b == 0 ? 1 : 0) * 2 * D);
          x_[k + static_cast<std::size_t>(c)] = bodies[b].r[detail::xyz_index(D, c)];
          x_[k + static_cast<std::size_t>(D + c)] = bodies[b].v[detail::xyz_index(D, c)];
        }
    }
    const double z2_initial = x_[static_cast<std::size_t>(D - 1)];

    diag_.emplace(res_, z2_initial, st.stop_when_unstable);
    diag_->set_axial_mode(cm.reduced_mass_kg(), ch_.EA);

    // The reel's breakpoints (law knots) inside the run, then the end.
    for (double k : reel_->breakpoints_s())
      if (k > 0 && k < res_.t_end_s) ends_.push_back(k);
    ends_.push_back(res_.t_end_s);
    R_ = reel_->event_count();

    // On-station body-distance record for the axial-mode period, decay time and amplitudes (as the massless model;
    // the period is the two-body value with k = EA/l_f, the tether being a small fraction of the system mass).
    station_.emplace(res_, detail::axial_period_s(cm, lf, 0.0));
    // Maxima are taken on the dense output at least every 1/40 of the axial period (a step can be longer than that).
    dt_observe_ = res_.axial_period_s / 40.0;
    dt_out_ = st.output_interval_s;
    if (st.keep_samples) res_.samples.reserve(static_cast<std::size_t>(res_.t_end_s / dt_out_) + 2);
  }

  Result run() {
    reel_->begin_segment(0);
    {
      events_at(x_, 0, ev_prev_);
      while (ev_prev_[0] >= 0) {  // a deployer segment already long enough at t = 0
        insert_bead(x_, 0);
        events_at(x_, 0, ev_prev_);
      }
      const Sample q0 = sample_at(0, x_);
      observe(q0, x_);
      if (st_.keep_samples) res_.samples.push_back(q0);
    }
    // Long runs (many beads: minutes at 1000+ on the project machine) say how far they are through dtes::Progress (a
    // bar on a terminal, a line every ~10 s in a log, silent under --quiet), in simulated seconds; bounded by the
    // step limit below.
    Progress progress("bead deployment (simulated s)", static_cast<std::size_t>(std::ceil(res_.t_end_s)));
    h_ = 0.01 * std::sqrt(cm_.reduced_mass_kg() * law_.initial_length_m() / ch_.EA);
    for (double t_seg_end : ends_) {
      if (stop_) break;
      reel_->begin_segment(t_);
      ch_.set_modes(x_.data(), t_);
      events_at(x_, t_, ev_prev_);
      while (t_ < t_seg_end && !stop_) {
        throw_if_cancelled();  // a cancelled run (Python's Ctrl-C) stops between steps
        integrate_step(t_seg_end);
        if (const auto reached = static_cast<std::size_t>(std::max(t_, 0.0)); reached > progress.done())
          progress.advance(reached - progress.done());
      }
    }
    finish();
    return std::move(res_);
  }

 private:
  using Vec = std::vector<double>;

  // Sample at (t, s): the end bodies, the stretched chain length and the largest segment tension.
  Sample sample_at(double t, const Vec& s) const {
    Sample q{};
    q.t_s = t;
    const double *r1 = ch_.r(s.data(), ch_.main_node()), *r2 = ch_.r(s.data(), 0);
    const double *v1 = ch_.v(s.data(), ch_.main_node()), *v2 = ch_.v(s.data(), 0);
    q.x1_m = r1[0]; q.z1_m = r1[D - 1]; q.x2_m = r2[0]; q.z2_m = r2[D - 1];
    q.vx1_m_s = v1[0]; q.vz1_m_s = v1[D - 1]; q.vx2_m_s = v2[0]; q.vz2_m_s = v2[D - 1];
    if constexpr (D == 3) {
      q.y1_m = r1[1]; q.y2_m = r2[1]; q.vy1_m_s = v1[1]; q.vy2_m_s = v2[1];
    }
    const ReelOutput ro = ch_.reel_at(s.data(), t);
    q.free_length_m = ro.free_length_m;
    q.exit_velocity_m_s = ro.exit_velocity_m_s;
    ch_.segment_states(s.data(), ro);
    double total = 0, T_max = 0;
    for (const auto& g : ch_.seg) {
      total += g.l;
      T_max = std::max(T_max, g.T);
    }
    q.length_m = total;   // stretched tether length along the chain
    q.tension_N = T_max;  // largest segment tension
    const double dx = q.x2_m - q.x1_m, dz = q.z2_m - q.z1_m, dy = q.y2_m - q.y1_m;
    q.theta_rad = std::atan2(dx, dz);
    if constexpr (D == 3) q.phi_rad = std::asin(std::clamp(dy / std::sqrt(dx * dx + dy * dy + dz * dz), -1.0, 1.0));
    return q;
  }
  double body_distance(const Vec& s) const {
    const double *r1 = ch_.r(s.data(), ch_.main_node()), *r2 = ch_.r(s.data(), 0);
    double l2 = 0;
    for (int c = 0; c < D; ++c) l2 += (r2[c] - r1[c]) * (r2[c] - r1[c]);
    return std::sqrt(l2);
  }
  void observe(const Sample& q, const Vec& s) {
    double mx = 0, mt = 0;  // centre of mass x over all nodes
    for (int k = 0; k < ch_.nodes(); ++k) {
      mx += ch_.mass(k) * ch_.r(s.data(), k)[0];
      mt += ch_.mass(k);
    }
    if (diag_->observe(q, mx / mt)) stop_ = true;
    if (body_distance(s) < 1e-3 * law_.initial_length_m()) {
      diag_->collision(q.t_s);
      stop_ = true;
    }
  }

  // Events (> 0 past the event; a sign change over a step is located on the dense output): 0 bead insertion (the
  // deployer segment's free length reaches f_ins·l_s, while beads remain), 1…R the reel's own, then R + 1 + s the
  // switching function of segment s (> 0 taut).
  void events_at(const Vec& s, double t, std::vector<double>& out) const {
    out.assign(static_cast<std::size_t>(1 + R_ + ch_.n + 1), 0.0);
    const ReelOutput ro = ch_.reel_at(s.data(), t);
    out[0] = ch_.n < n_max_ ? ro.free_length_m - (ch_.n + f_ins_) * ch_.l_s : -1.0;
    for (int i = 0; i < R_; ++i) out[static_cast<std::size_t>(1 + i)] = reel_->event(i, ch_.reel_input(s.data(), t));
    ch_.segment_states(s.data(), ro);
    for (int k = 0; k <= ch_.n; ++k)
      out[static_cast<std::size_t>(1 + R_ + k)] = ch_.pull(ch_.seg[static_cast<std::size_t>(k)]);
  }
  // Insert one bead at time t into state xs (mass and momentum from the main body): the state grows by one node
  // before the main body.
  void insert_bead(Vec& xs, double t) {
    const int outer = ch_.n, main = ch_.main_node();  // the deployer segment joins them
    const ReelOutput ro = ch_.reel_at(xs.data(), t);
    const double l_dep = ro.free_length_m - ch_.n * ch_.l_s;
    const double frac = (l_dep - ch_.l_s) / l_dep;  // free-length fraction from the deployer
    ch_.segment_states(xs.data(), ro);
    const auto e = ch_.seg[static_cast<std::size_t>(ch_.n)].e;  // from the outer node to the deployer
    res_.bead_insertions.push_back({t, ro.free_length_m});
    const double l0dot = ro.exit_velocity_m_s, m1 = ch_.mass(main);
    constexpr std::size_t N2 = 2 * D;
    std::array<double, N2> bead{};
    for (int c = 0; c < D; ++c) {
      const double r0 = ch_.r(xs.data(), main)[c], ro_c = ch_.r(xs.data(), outer)[c];
      const double v_exit = ch_.v(xs.data(), main)[c] - l0dot * e[c];  // tether leaves the deployer toward outer
      const double vb = v_exit + frac * (ch_.v(xs.data(), outer)[c] - v_exit);
      bead[static_cast<std::size_t>(c)] = r0 + frac * (ro_c - r0);
      bead[static_cast<std::size_t>(D + c)] = vb;
      double& v1 = xs[static_cast<std::size_t>(main) * N2 + static_cast<std::size_t>(D + c)];
      v1 = (m1 * v1 - ch_.m_b * vb) / (m1 - ch_.m_b);  // momentum conserved
    }
    xs.insert(xs.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(main) * N2), bead.begin(), bead.end());
    ++ch_.n;
    ch_.set_modes(xs.data(), t);
  }

  // The step size after an accepted step of error e (odeint's rosenbrock4_controller, Gustafsson's predictive
  // form), or false with the retry size in h_ after a rejected one.
  bool control_step(double e, double hs, bool to_end) {
    double fac = std::max(1.0 / 6.0, std::min(5.0, std::pow(e, 0.25) / 0.9));
    if (!(e <= 1.0)) {
      h_ = std::isfinite(e) ? hs / fac : 0.2 * hs;
      rejected_ = true;
      if (h_ < 1e-12 * std::max(1.0, t_))
        throw detail::integration_failed(st_, "the step size underflowed (beads)", t_);
      return false;
    }
    if (!first_) {
      const double fp = std::max(1.0 / 6.0, std::min(5.0, (h_old_ / hs) * std::pow(e * e / err_old_, 0.25) / 0.9));
      fac = std::max(fac, fp);
    }
    first_ = false;
    h_old_ = hs;
    err_old_ = std::max(0.01, e);
    const double h_next = rejected_ ? std::min(hs / fac, hs) : hs / fac;
    rejected_ = false;
    if (!(to_end && hs < h_)) h_ = h_next;  // a step shortened to a breakpoint keeps h
    return true;
  }

  // The earliest event inside the accepted step [t_, tn] (ev_hi_ at tn): its index (−1: none) and time t_hi; zeno
  // when a segment switch at the step's start was stepped across.
  int earliest_event(double tn, double& t_hi, bool& zeno) {
    t_hi = tn;
    events_at(xn_, tn, ev_hi_);
    int event = -1;
    zeno = false;
    for (std::size_t i = 0; i < ev_hi_.size(); ++i) {
      const double g0 = ev_prev_[i], g1 = ev_hi_[i];
      if ((g0 < 0) == (g1 < 0)) continue;
      const double te = detail::locate_sign_change(
          [&](double tc) {
            stepper_.calc_state(tc, xo_);
            events_at(xo_, tc, ev_probe_);
            return ev_probe_[i];
          },
          t_, g0, tn, g1);
      if (i > static_cast<std::size_t>(R_) && te - t_ <= 1e-9 * std::max(1.0, t_)) {
        // A switch at the step's start: a segment restarted at its free length (pull = 0) that leaves it at once,
        // or a Zeno point (two segments of a bead switching each other ever faster; the force-free test meets
        // one). Cutting there would make no progress: take the step across it in the current mode (the force is
        // ≈ 0 at the switch) and set the modes from the step's end below.
        zeno = true;
        continue;
      }
      if (event < 0 || te < t_hi) {
        t_hi = te;
        event = static_cast<int>(i);
      }
    }
    return event;
  }

  // Outputs, on-station records and the observed maxima on the dense output over (t_, t_hi], the step's end in tmp_.
  void record_step(double t_hi) {
    while (st_.keep_samples) {
      const double to = static_cast<double>(next_out_) * dt_out_;
      if (to >= t_hi || to > res_.t_end_s) break;
      stepper_.calc_state(to, xo_);
      res_.samples.push_back(sample_at(to, xo_));
      ++next_out_;
    }
    while (true) {
      const double tr = station_->next_time();
      if (tr >= t_hi || tr > res_.t_end_s) break;
      stepper_.calc_state(tr, xo_);
      station_->add(tr, body_distance(xo_));
    }
    const int sub = static_cast<int>(std::ceil((t_hi - t_) / dt_observe_));
    for (int k = 1; k < sub; ++k) {
      const double to = t_ + (t_hi - t_) * k / sub;
      stepper_.calc_state(to, xo_);
      observe(sample_at(to, xo_), xo_);
    }
    observe(sample_at(t_hi, tmp_), tmp_);
  }

  // Every event that changed sign up to the cut fires here, in index order (insertion first): two events at the
  // same instant (a reel event at an insertion length) must not hide each other.
  void fire_events() {
    events_at(x_, t_, ev_hi_);
    for (std::size_t i = 0; i < ev_hi_.size(); ++i) {
      if ((ev_prev_[i] < 0) == (ev_hi_[i] < 0)) continue;
      if (i == 0) {
        insert_bead(x_, t_);
      } else if (i <= static_cast<std::size_t>(R_)) {
        reel_->on_event(static_cast<int>(i) - 1, t_, x_.data() + ch_.reel_offset());
      } else if (ev_hi_[i] < 0) {  // taut → slack
        ++res_.slack_events;
        res_.bead_slack_events.push_back({t_, static_cast<int>(i) - 1 - R_});
      }
    }
    ch_.set_modes(x_.data(), t_);
    events_at(x_, t_, ev_prev_);
    first_ = true;
  }

  // One step attempt toward t_seg_end: rejected (h_ shrunk) or accepted, cut at the earliest event.
  void integrate_step(double t_seg_end) {
    const double hs = std::min(h_, t_seg_end - t_);
    const bool to_end = hs == t_seg_end - t_;
    stepper_.do_step(ch_, x_, t_, hs, xn_, err_);
    // Error control on the end bodies and the reel (what the results are made of: body distance, libration,
    // swing, the reel's states). The beads follow in the L-stable step: their slow motion couples into the
    // bodies' error, their undamped high axial modes (re-excited at every insertion) are damped instead of
    // resolved. Controlling the bead velocities too keeps h at ~5–50 ms for those modes alone (1.3 million steps
    // at 100 beads, 1e-7) for a change in the results of 4e-5 in maximum tension, 2e-8 in libration (README); the
    // bead positions only while a segment is slack (chain_error: why).
    const bool beads_free = std::find(ch_.taut_mode.begin(), ch_.taut_mode.end(), 0) != ch_.taut_mode.end();
    const double e = detail::chain_error<D>(x_, xn_, err_, st_.absolute_tolerance, st_.relative_tolerance,
                                            ch_.main_node(), beads_free);
    if (!control_step(e, hs, to_end)) return;
    if (++res_.steps > 50'000'000)
      throw detail::integration_failed(st_, "the step limit (50 000 000) was reached (beads)", t_);
    const double tn = to_end ? t_seg_end : t_ + hs;
    stepper_.prepare_dense(x_, t_, xn_, tn);
    double t_hi = tn;
    bool zeno = false;
    const int event = earliest_event(tn, t_hi, zeno);
    if (event >= 0) {
      stepper_.calc_state(t_hi, tmp_);
    } else {
      tmp_ = xn_;
    }
    record_step(t_hi);
    t_ = t_hi;
    x_ = tmp_;
    if (event >= 0) {
      fire_events();
    } else if (zeno) {
      for (std::size_t i = static_cast<std::size_t>(1 + R_); i < ev_hi_.size(); ++i)
        if (ev_hi_[i] < 0 && ch_.taut_mode[i - 1 - static_cast<std::size_t>(R_)]) {
          ++res_.slack_events;
          res_.bead_slack_events.push_back({t_, static_cast<int>(i) - 1 - R_});
        }
      ch_.set_modes(x_.data(), t_);
      events_at(x_, t_, ev_prev_);
    } else {
      ev_prev_ = ev_hi_;
    }
  }

  void finish() {
    reel_->begin_segment(t_);
    const Sample qe = sample_at(t_, x_);
    if (st_.keep_samples && !stop_ && (res_.samples.empty() || res_.samples.back().t_s < res_.t_end_s))
      res_.samples.push_back(qe);
    res_.final_length_m = qe.length_m;
    res_.taut_at_end = ch_.seg.back().T > 0;  // deployer segment (sample_at filled the segment states)
    reel_->on_finish(t_, x_.data() + ch_.reel_offset());
    reel_->report(res_);
    res_.rhs_evaluations = ch_.evals;
    diag_->finish();
    station_->finish();
    // Conservation diagnostics (exact in a force-free frame, ω = 0).
    res_.total_mass_kg = 0;
    for (int c = 0; c < 3; ++c) res_.total_momentum_kg_m_s[c] = 0;
    for (int k = 0; k < ch_.nodes(); ++k) {
      res_.total_mass_kg += ch_.mass(k);
      for (int c = 0; c < D; ++c)
        res_.total_momentum_kg_m_s[static_cast<std::size_t>(detail::xyz_index(D, c))] +=
            ch_.mass(k) * ch_.v(x_.data(), k)[c];
    }
  }

  const Settings& st_;
  const Common& cm_;
  const DeploymentLaw& law_;
  const std::unique_ptr<ReelModel> reel_;
  detail::BeadChain<D> ch_;
  Result res_;
  Vec x_, xn_, err_, tmp_, xo_;
  std::vector<double> ends_, ev_prev_, ev_hi_, ev_probe_;
  std::optional<detail::Diagnostics> diag_;
  std::optional<detail::AxialRecord> station_;
  detail::RosenbrockChain<D> stepper_;
  double f_ins_ = 0, dt_observe_ = 0, dt_out_ = 0, t_ = 0, h_ = 0, err_old_ = 1, h_old_ = 0;
  int n_max_ = 0, R_ = 0;
  long next_out_ = 1;
  bool stop_ = false, first_ = true, rejected_ = false;
};

template <int D>
Result run_chain(const Settings& st, const Common& cm) {
  return ChainRun<D>(st, cm).run();
}

}  // namespace

Result run_beads(const Settings& st, const Common& cm) {
  return st.dimensions == 3 ? run_chain<3>(st, cm) : run_chain<2>(st, cm);
}

}  // namespace dtes::deployment
