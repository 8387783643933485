// reference_tracking (closed_loop.hpp, MODEL.md §14; SEDS-2, Lorenzini et al., JGCD 19(5), 1996): a reference
// trajectory l_ref(t) (the paper's law or a table, law.hpp) tracked by feedback on the tension,
//   T_c = m_r [3ω² l_ref − l̈_ref] + m_r ω² [a (l − l_ref) + b (l̇ − l̇_ref)/ω]
// (feed-forward: the tension that holds the reference on the local vertical; feedback: the Rupp gains, so that
// on station — l_ref = l_r constant — it is tension_control and has its linear theory). With a `deployer` the
// tension is realised by the barberpole brake as SEDS-2 flew: n = ln(T_c / (T₀ + Cρ l̇² g(L)))/(2π μ), clamped to
// the brake range [0, brake_turns_max] (the achieved tension is the deployer's at that n; pay-out only), and the
// spool locks when it is empty (l₀ = spool_length_m, a located event, as the passive deployer's: a brake too weak
// for the reference lets the whole spool out, and no more). Without a deployer an ideal tension actuator
// (T_c ≥ min_tension_N, |l̇₀| ≤ max_reel_speed_m_s).
#include <fmt/format.h>

#include "dtes/report.hpp"
#include "settings_detail.hpp"
#include "tension_servo.hpp"
#include "settings_doc.hpp"

namespace dtes::deployment::detail {

class ReferenceTrackingReel final : public TensionServoReel {
 public:
  ReferenceTrackingReel(const ClosedLoopSettings& s, const Common& c, const ReferenceTrackingLaw& law)
      : TensionServoReel(s, c, &law.tension), law_(*law.reference), piece_(&law_.piece_at(0)),
        use_brake_(law.brake.has_value()), d_(law.brake ? *law.brake : DeployerSettings{}),
        brake_{&d_, deployer_linear_density(d_, c)} {}
  std::vector<double> breakpoints_s() const override {
    std::vector<double> k = law_.knot_times_s();
    if (s_.deployment_time_s != law_.t_deploy_end_s()) k.push_back(s_.deployment_time_s);
    std::sort(k.begin(), k.end());
    return k;
  }
  void begin_segment(double t) override { piece_ = &law_.piece_at(t); }
  void on_event(int i, double t, double* x) override {
    if (use_brake_ && i == kSpoolEmptyEvent) {
      spool_.lock(t);  // a crossing after the lock is the lock's, not a saturation
      return;
    }
    TensionServoReel::on_event(i, t, x);
  }
  double t_decel_start_s() const override { return law_.t_decel_start_s(); }
  double final_length_m() const override { return law_.final_length_m(); }

 protected:
  Tension commanded(const ReelInput& in, const Separation& sep) const override {
    const double t = in.t_s;
    const double s = t - piece_->t_start_s;
    const double l_ref = piece_->free_length_at(t), v_ref = piece_->exit_velocity_at(t);
    const double a_ref = piece_->acceleration_m_s2 + piece_->jerk_m_s3 * s;
    const double T = rupp_tension(sep, l_ref, v_ref, a_ref);
    if (!use_brake_) return {std::max(T, t_min_), T < t_min_, T};
    const double base = brake_.base_N(in.reel_state[0], sep.rate_m_s);
    const double n_raw = brake_.turns_for(T, base);
    const double n = std::clamp(n_raw, 0.0, d_.brake_turns_max);
    note_turns(n);
    return {brake_.factor(n) * base, n != n_raw, n_raw};
  }
  int law_event_count() const override { return use_brake_ ? 3 : 1; }
  double law_event(int i, const ReelInput& in, const Tension& T) const override {
    if (!use_brake_) return TensionServoReel::law_event(i, in, T);
    if (i == 2) return spool_.event(in.reel_state[0], d_);  // the spool empty
    return i == 0 ? T.raw - d_.brake_turns_max : -T.raw;      // brake range ends
  }
  double speed_lo() const override { return use_brake_ ? 0.0 : -s_.max_reel_speed_m_s; }
  double speed_hi() const override { return spool_.speed_hi(s_.max_reel_speed_m_s); }
  void law_report(ClosedLoopReport& q) const override {
    q.max_brake_turns = n_max_seen_;
    q.min_brake_turns = n_min_seen_ > 1e299 ? 0 : n_min_seen_;
    spool_.report(q);
  }

 private:
  static constexpr int kSpoolEmptyEvent = 2 + 2;  // after the two speed limits (TensionServoReel) and the brake range
  // Brake turns seen over the run (every right-hand-side evaluation, trial steps included: a bound, not a sample).
  void note_turns(double n) const {
    n_max_seen_ = std::max(n_max_seen_, n);
    n_min_seen_ = std::min(n_min_seen_, n);
  }
  const DeploymentLaw& law_;
  const LawPiece* piece_;
  bool use_brake_;
  DeployerSettings d_;
  Brake brake_;
  mutable double n_max_seen_ = 0, n_min_seen_ = 1e300;
  SpoolLock spool_;
};

}  // namespace dtes::deployment::detail

namespace dtes::deployment {

void ReferenceTrackingLaw::parse(JsonObject& o, ClosedLoopSettings& c, const std::string& mission_dir) {
  detail::parse_tension_gains(o, tension);
  if (o.has("deployer")) {
    brake = detail::parse_deployer(o.object("deployer", doc::deployer));
    c.reference_length_m = brake->spool_length_m;
  }
  JsonObject r = o.object("reference", doc::reference);
  reference = detail::parse_open_loop_law(r, mission_dir);
  if (reference->initial_length_m() != c.initial_length_m)
    o.fail("initial_length_m", fmt::format("{} m differs from the reference's initial length {} m",
                                           c.initial_length_m, reference->initial_length_m()));
  c.reference_length_m = reference->final_length_m();
  if (brake && !(c.reference_length_m <= brake->spool_length_m))
    o.fail("deployer", fmt::format("the spool's {} m is shorter than the reference's final length {} m",
                                   brake->spool_length_m, c.reference_length_m));
  c.deployment_time_s = o.number_or("deployment_time_s", reference->t_deploy_end_s(), Bound::positive(), doc::deployment_time_s);
}

std::unique_ptr<ReelModel> ReferenceTrackingLaw::make_reel(const ClosedLoopSettings& c, const Common& common) const {
  return std::make_unique<detail::ReferenceTrackingReel>(c, common, *this);
}

// On station (l_ref = l_r constant) the law is tension control about l_r: its linear theory.
std::optional<LinearTheory> ReferenceTrackingLaw::linear_theory(const ClosedLoopSettings& c, double w) const {
  return tension_linear_theory(tension, c.tension_loop_time_s, w);
}

std::string ReferenceTrackingLaw::describe(const ClosedLoopSettings&) const {
  using report::num;
  return fmt::format("reference tracking with feedback gains a = {}, b = {} on the {}", num(tension.gain_length),
                     num(tension.gain_rate),
                     brake ? fmt::format("barberpole brake (μ = {}, T₀ = {} N, C = {}, n in [0, {}])",
                                         num(brake->friction_coefficient), num(brake->static_tension_N),
                                         num(brake->dynamic_coefficient), num(brake->brake_turns_max))
                           : std::string("tension (ideal actuator)"));
}

void ReferenceTrackingLaw::report_rows(const ClosedLoopReport& q, std::vector<std::vector<std::string>>& rows) const {
  using report::num;
  if (!brake) rows.push_back({"tension floor [N]", num(q.min_tension_N, 3)});
  else rows.push_back({"brake turns used (range)", num(q.min_brake_turns, 3) + " … " + num(q.max_brake_turns, 3)});
}

}  // namespace dtes::deployment
