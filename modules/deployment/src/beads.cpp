// Lumped-mass (bead) tether (MODEL.md §7; Banerjee 1990, Kim & Vadali 1995 variable-length scheme).
// Nodes: 0 main body (deployer), 1 subsatellite, 2.. beads, oldest first. Chain from the subsatellite:
// 1 — 2 — 3 — … — (n+1) — 0; every segment has the nominal free length l_s except the one at the deployer, whose
// free length is l0(t) − n l_s. When that reaches `insert_at_segments`·l_s a bead of mass ρA l_s is inserted at
// free-length distance l_s from the outer node, with the tether's local (linearly interpolated) material velocity;
// its mass and momentum are taken from the main body, so mass and momentum are conserved exactly and the momentum
// flux ρA l0'² of the paid-out tether reaches the deployed tether in these steps.
// Integrator: Dormand–Prince 5(4) (explicit). The fast modes are undamped bead oscillations (c ≈ 0), not decaying
// stiff modes: an L-stable implicit method would damp them artificially and gains little at ~100 states; the
// explicit step limit (~0.3 s at 20 beads) keeps the full run at about a second. Segment slack (T = 0 for ξ <= 0
// or EAξ + cAξ̇ <= 0) is a clamp inside the RHS; the error control refines the step at the kinks.
#include <boost/numeric/odeint.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dtes/deployment/deployment.hpp"
#include "diagnostics.hpp"
#include "dynamics.hpp"

namespace dtes::deployment {

namespace {

namespace odeint = boost::numeric::odeint;
using Vec = std::vector<double>;

struct Chain {
  int D = 2;
  detail::FrameGravity g;  // rotating-frame gravity (MODEL.md §2)
  double EA = 0, cA = 0, l_s = 0, m_b = 0, M1_0 = 0, M2 = 0;
  int n = 0;  // active beads
  const LawPiece* piece = nullptr;
  long* evals = nullptr;
  int node_count() const { return n + 2; }
  // Chain order from the subsatellite to the deployer.
  int chain(int k) const { return k == 0 ? 1 : (k <= n ? k + 1 : 0); }
  double mass(int i) const { return i == 0 ? M1_0 - n * m_b : (i == 1 ? M2 : m_b); }
  double free_length(int seg, double t) const { return seg < n ? l_s : piece->free_length_at(t) - n * l_s; }
  double free_rate(int seg, double t) const { return seg < n ? 0.0 : piece->exit_velocity_at(t); }
  const double* r(const Vec& x, int i) const { return &x[static_cast<std::size_t>(i * 2 * D)]; }
  const double* v(const Vec& x, int i) const { return &x[static_cast<std::size_t>(i * 2 * D + D)]; }

  // Tension of segment `seg` (clamped: exactly 0 when slack) and its unit vector from chain(seg) to chain(seg+1).
  double tension(const Vec& x, int seg, double t, double* e, double* len = nullptr, bool* taut = nullptr) const {
    const int a = chain(seg), b = chain(seg + 1);
    const double *ra = r(x, a), *rb = r(x, b), *va = v(x, a), *vb = v(x, b);
    double l2 = 0;
    for (int c = 0; c < D; ++c) {
      e[c] = rb[c] - ra[c];
      l2 += e[c] * e[c];
    }
    const double l = std::sqrt(l2);
    double ldot = 0;
    for (int c = 0; c < D; ++c) {
      e[c] /= l;
      ldot += e[c] * (vb[c] - va[c]);
    }
    const detail::Strain sn = detail::tether_strain(l, ldot, free_length(seg, t), free_rate(seg, t));
    const double T = detail::viscoelastic_force(EA, cA, sn);
    const bool tt = detail::pulls(sn, T);
    if (len) *len = l;
    if (taut) *taut = tt;
    return tt ? T : 0.0;
  }

  void operator()(const Vec& x, Vec& dx, double t) const {
    ++*evals;
    std::fill(dx.begin(), dx.end(), 0.0);
    const int N = node_count();
    for (int i = 0; i < N; ++i) {  // gravity and Coriolis (MODEL.md §2), accelerations as forces/mass later
      const double *ri = r(x, i), *vi = v(x, i);
      double* dr = &dx[static_cast<std::size_t>(i * 2 * D)];
      double* dv = dr + D;
      for (int c = 0; c < D; ++c) dr[c] = vi[c];
      g.accel(D, ri, vi, dv);
    }
    double e[3];
    for (int s = 0; s <= n; ++s) {  // segment s pulls chain(s) toward chain(s+1) and back
      const double T = tension(x, s, t, e);
      if (T == 0.0) continue;
      const int a = chain(s), b = chain(s + 1);
      const double fa = T / mass(a), fb = -T / mass(b);
      double* dva = &dx[static_cast<std::size_t>(a * 2 * D + D)];
      double* dvb = &dx[static_cast<std::size_t>(b * 2 * D + D)];
      for (int c = 0; c < D; ++c) {
        dva[c] += fa * e[c];
        dvb[c] += fb * e[c];
      }
    }
  }
};

// Time at which l0(t) = target on the non-decreasing law (bisection to round-off).
double time_of_free_length(const DeploymentLaw& law, double target, double t_hi) {
  double lo = 0, hi = t_hi;
  for (int it = 0; it < 200 && hi - lo > 1e-12 * std::max(1.0, hi); ++it) {
    const double mid = 0.5 * (lo + hi);
    (law.free_length_m(mid) < target ? lo : hi) = mid;
  }
  return hi;
}

}  // namespace

Result run_beads(const Settings& st, const Common& cm) {
  const DeploymentLaw& law = st.law;
  Chain ch;
  ch.D = st.dimensions;
  const int D = ch.D;
  ch.g = detail::FrameGravity(cm.orbit);
  const double A = cm.tether.area_m2();
  ch.EA = cm.tether.youngs_modulus_Pa * A;
  ch.cA = cm.tether.damping_Pa_s * A;
  const double lf = law.final_length_m();
  ch.l_s = st.beads.segment_length_m > 0 ? st.beads.segment_length_m : lf / (st.beads.count + 1);
  ch.m_b = cm.tether.density_kg_m3 * A * ch.l_s;
  ch.M1_0 = cm.main.mass_kg;
  ch.M2 = cm.sub.mass_kg;
  const double f_ins = st.beads.insert_at_segments;
  // Insertion times: l0(t) = (n + f_ins) l_s, n = 0, 1, ...
  std::vector<double> insert_t;
  for (int n = 0;; ++n) {
    const double target = (n + f_ins) * ch.l_s;
    if (target > lf || n > 100000) break;
    insert_t.push_back(time_of_free_length(law, target, std::max(law.t_deploy_end_s(), 1.0)));
  }
  const int n_max = static_cast<int>(insert_t.size());
  // The beads' mass is taken from the main body as they are paid out: it must stay positive (Chain::mass, the
  // momentum transfer at insertion), i.e. the whole tether ρ·A·l_f must weigh less than the main body.
  const double tether_mass = cm.tether.density_kg_m3 * A * lf;
  if (!(tether_mass < ch.M1_0 && n_max * ch.m_b < ch.M1_0))
    throw InputError(fmt::format(
        "/tether/density_kg_m3: the tether (ρ·A·l_f = {} kg/m³ × {:.4g} m² × {} m = {:.4g} kg) outweighs the main "
        "body ({} kg), which carries the undeployed tether in the bead model",
        cm.tether.density_kg_m3, A, lf, tether_mass, ch.M1_0));

  Result res;
  res.dimensions = D;
  res.t_decel_start_s = law.t_decel_start_s();
  res.t_deploy_end_s = law.t_deploy_end_s();
  res.t_end_s = st.horizon_s > 0 ? st.horizon_s : res.t_deploy_end_s + st.on_station_s;
  res.final_free_length_m = lf;
  res.gravity_gradient_tension_N = 3.0 * ch.g.w2 * cm.reduced_mass_kg() * lf;
  res.breaking_load_N = cm.tether.breaking_load_N();
  res.bead_count = n_max;
  res.bead_segment_length_m = ch.l_s;
  res.bead_mass_kg = ch.m_b;

  Vec x(static_cast<std::size_t>((n_max + 2) * 2 * D), 0.0);
  {  // MODEL.md §5 initial conditions, the same as the massless model's
    const auto bodies = detail::initial_bodies(st, cm.main.mass_kg, cm.sub.mass_kg);
    for (int b = 0; b < 2; ++b)
      for (int c = 0; c < D; ++c) {
        x[static_cast<std::size_t>(b * 2 * D + c)] = bodies[b].r[detail::xyz_index(D, c)];
        x[static_cast<std::size_t>(b * 2 * D + D + c)] = bodies[b].v[detail::xyz_index(D, c)];
      }
  }
  const double z2_initial = x[static_cast<std::size_t>(2 * D + D - 1)];

  detail::Diagnostics diag(res, z2_initial, st.stop_when_unstable);
  std::vector<char> was_taut(static_cast<std::size_t>(n_max + 1), 0);
  bool stop = false;
  auto sample_at = [&](double t, const Vec& s) {
    Sample q{};
    q.t_s = t;
    const double *r1 = ch.r(s, 0), *r2 = ch.r(s, 1), *v1 = ch.v(s, 0), *v2 = ch.v(s, 1);
    q.x1_m = r1[0]; q.z1_m = r1[D - 1]; q.x2_m = r2[0]; q.z2_m = r2[D - 1];
    q.vx1_m_s = v1[0]; q.vz1_m_s = v1[D - 1]; q.vx2_m_s = v2[0]; q.vz2_m_s = v2[D - 1];
    if (D == 3) {
      q.y1_m = r1[1]; q.y2_m = r2[1]; q.vy1_m_s = v1[1]; q.vy2_m_s = v2[1];
    }
    q.free_length_m = law.free_length_m(t);
    double e[3], len, total = 0, T_max = 0;
    for (int sgm = 0; sgm <= ch.n; ++sgm) {
      const double T = ch.tension(s, sgm, t, e, &len);
      total += len;
      T_max = std::max(T_max, T);
    }
    q.length_m = total;            // stretched tether length along the chain
    q.tension_N = T_max;           // largest segment tension
    const double dx = q.x2_m - q.x1_m, dz = q.z2_m - q.z1_m, dy = q.y2_m - q.y1_m;
    q.theta_rad = std::atan2(dx, dz);
    if (D == 3) q.phi_rad = std::asin(std::clamp(dy / std::sqrt(dx * dx + dy * dy + dz * dz), -1.0, 1.0));
    return q;
  };
  auto observe = [&](const Sample& q, const Vec& s) {
    double mx = 0, mt = 0;  // centre of mass x over all nodes
    for (int i = 0; i < ch.node_count(); ++i) {
      mx += ch.mass(i) * ch.r(s, i)[0];
      mt += ch.mass(i);
    }
    if (diag.observe(q, mx / mt)) stop = true;
    double e[3];
    bool taut;
    for (int sgm = 0; sgm <= ch.n; ++sgm) {  // slack transitions seen at accepted steps
      ch.tension(s, sgm, q.t_s, e, nullptr, &taut);
      if (was_taut[static_cast<std::size_t>(sgm)] && !taut) ++res.slack_events;
      was_taut[static_cast<std::size_t>(sgm)] = taut;
    }
    const double* r1 = ch.r(s, 0);
    const double* r2 = ch.r(s, 1);
    double l2 = 0;
    for (int c = 0; c < D; ++c) l2 += (r2[c] - r1[c]) * (r2[c] - r1[c]);
    if (std::sqrt(l2) < 1e-3 * law.initial_length_m()) {
      diag.collision(q.t_s);
      stop = true;
    }
  };

  std::vector<double> ends;  // law knots and insertions inside the run, then the end
  for (double k : law.knot_times_s())
    if (k > 0 && k < res.t_end_s) ends.push_back(k);
  for (double k : insert_t)
    if (k > 0 && k < res.t_end_s) ends.push_back(k);
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
  ends.push_back(res.t_end_s);
  std::size_t next_insert = 0;

  // On-station body-distance record for the axial-mode period, decay time and amplitudes (as the massless model;
  // the period is the two-body value with k = EA/l_f, the tether being a small fraction of the system mass).
  detail::AxialRecord station(res, detail::axial_period_s(cm, lf, 0.0));
  auto body_distance = [&](const Vec& s) {
    const double *r1 = ch.r(s, 0), *r2 = ch.r(s, 1);
    double l2 = 0;
    for (int c = 0; c < D; ++c) l2 += (r2[c] - r1[c]) * (r2[c] - r1[c]);
    return std::sqrt(l2);
  };
  long evals = 0;
  ch.evals = &evals;
  const double dt_out = st.output_interval_s;
  long next_out = 1;
  if (st.keep_samples) res.samples.reserve(static_cast<std::size_t>(res.t_end_s / dt_out) + 2);
  double t = 0;
  ch.piece = &law.piece_at(0);
  {
    const Sample q0 = sample_at(0, x);
    observe(q0, x);
    if (st.keep_samples) res.samples.push_back(q0);
  }
  auto dense = odeint::make_dense_output(st.absolute_tolerance, st.relative_tolerance,
                                         odeint::runge_kutta_dopri5<Vec>());
  double dt = 0.01 * std::sqrt(cm.reduced_mass_kg() * law.initial_length_m() / ch.EA);
  Vec tmp(x.size()), xo(x.size());
  for (double t_seg_end : ends) {
    if (stop) break;
    // Insert the beads due at this time (mass and momentum from the main body).
    while (next_insert < insert_t.size() && insert_t[next_insert] <= t) {
      const int outer = ch.chain(ch.n);  // outer node of the deployer segment
      const double l_dep = law.free_length_m(t) - ch.n * ch.l_s;
      const double frac = (l_dep - ch.l_s) / l_dep;  // free-length fraction from the deployer
      double e[3];
      ch.tension(x, ch.n, t, e);
      const double l0dot = law.exit_velocity_m_s(t);
      const int nb = ch.n + 2;  // index of the new bead
      const std::size_t ob = static_cast<std::size_t>(nb * 2 * D);
      const double m1 = ch.mass(0);
      for (int c = 0; c < D; ++c) {
        const double r0 = ch.r(x, 0)[c], ro = ch.r(x, outer)[c];
        const double v_exit = ch.v(x, 0)[c] - l0dot * e[c];  // e points from the outer node to the deployer
        const double vb = v_exit + frac * (ch.v(x, outer)[c] - v_exit);
        x[ob + static_cast<std::size_t>(c)] = r0 + frac * (ro - r0);
        x[ob + static_cast<std::size_t>(D + c)] = vb;
        double& v1 = x[static_cast<std::size_t>(D + c)];
        v1 = (m1 * v1 - ch.m_b * vb) / (m1 - ch.m_b);  // momentum conserved
      }
      ++ch.n;
      ++next_insert;
    }
    ch.piece = &law.piece_at(t);
    dense.initialize(x, t, dt);
    while (t < t_seg_end && !stop) {
      const auto [tp, tn] = dense.do_step(std::ref(ch));
      ++res.steps;
      dt = dense.current_time_step();
      const double t_hi = std::min(tn, t_seg_end);
      if (tn > t_seg_end) {
        dense.calc_state(t_hi, tmp);
      } else {
        tmp = dense.current_state();
      }
      while (st.keep_samples) {
        const double to = static_cast<double>(next_out) * dt_out;
        if (to >= t_hi || to > res.t_end_s) break;
        dense.calc_state(to, xo);
        res.samples.push_back(sample_at(to, xo));
        ++next_out;
      }
      while (true) {
        const double tr = station.next_time();
        if (tr >= t_hi || tr > res.t_end_s) break;
        dense.calc_state(tr, xo);
        station.add(tr, body_distance(xo));
      }
      (void)tp;  // steps are far shorter than the axial period here: step ends suffice for the maxima
      observe(sample_at(t_hi, tmp), tmp);
      t = t_hi;
      x = tmp;
      if (tn >= t_seg_end) t = t_seg_end;
      if (res.steps > 50'000'000) throw std::runtime_error("deployment (beads): step limit exceeded");
    }
  }
  const Sample qe = sample_at(t, x);
  if (st.keep_samples && !stop && (res.samples.empty() || res.samples.back().t_s < res.t_end_s))
    res.samples.push_back(qe);
  res.final_length_m = qe.length_m;
  {
    double e[3];
    res.taut_at_end = ch.tension(x, ch.n, t, e) > 0;  // deployer segment
  }
  res.rhs_evaluations = evals;
  diag.finish();
  station.finish();
  // Conservation diagnostics (exact in a force-free frame, ω = 0).
  res.total_mass_kg = 0;
  for (int c = 0; c < 3; ++c) res.total_momentum_kg_m_s[c] = 0;
  for (int i = 0; i < ch.node_count(); ++i) {
    res.total_mass_kg += ch.mass(i);
    for (int c = 0; c < D; ++c) res.total_momentum_kg_m_s[D == 3 ? c : (c == 0 ? 0 : 2)] += ch.mass(i) * ch.v(x, i)[c];
  }
  return res;
}

}  // namespace dtes::deployment
