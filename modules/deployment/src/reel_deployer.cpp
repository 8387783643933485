// passive_deployer (closed_loop.hpp, MODEL.md §14; Carroll 1993, the SEDS/TiPS deployer): the end body pulls the
// tether off a fixed spool through a barberpole brake of n turns (open-loop schedule n(L)); the exit holds the
// resisting tension e^(2π μ n)(T₀ + C ρ_lin l̇² g(L)) through tension_servo.hpp with pay-out only (l̇₀ ≥ 0: the
// spool sticks while the tether pulls less, slips when it pulls more); the spool locks when it is empty
// (l₀ = spool_length_m, a located event).
#include <fmt/format.h>

#include <limits>

#include "dtes/report.hpp"
#include "settings_detail.hpp"
#include "tension_servo.hpp"
#include "settings_doc.hpp"

namespace dtes::deployment::detail {

// The free length at which the brake schedule first adds turns (where its ramp starts: the node before the first
// rise above the initial turns); 0 when it brakes from the start; negative when its turns never rise.
double brake_start_length_m(const DeployerSettings& d) {
  const auto& x = d.schedule_length_m;
  const auto& y = d.schedule_turns;
  if (y.empty()) return -1;
  if (y.front() > 0) return 0;
  for (std::size_t i = 1; i < y.size(); ++i)
    if (y[i] > y.front()) return x[i - 1];
  return -1;
}

class PassiveDeployerReel final : public TensionServoReel {
 public:
  PassiveDeployerReel(const ClosedLoopSettings& s, const Common& c, const DeployerSettings& d)
      : TensionServoReel(s, c, nullptr), d_(d), brake_{&d, deployer_linear_density(d, c)},
        brake_start_m_(brake_start_length_m(d)) {}
  double final_length_m() const override { return d_.spool_length_m; }
  void on_event(int i, double t, double* x) override {
    if (i == 2 && spool_.lock(t)) return;
    if (i == 3) {  // the free length reaches the schedule's ramp: the brake starts (t₁), once
      if (t_brake_ < 0) t_brake_ = t;
      return;
    }
    TensionServoReel::on_event(i, t, x);
  }
  // t₁ is when the brake actually starts, located on the run (the law has no time of its own for it: the
  // schedule is in free length): 0 when it brakes from the start, NaN when the ramp is never reached.
  void report(Result& r) const override {
    TensionServoReel::report(r);
    if (brake_start_m_ < 0) r.t_decel_start_s = std::numeric_limits<double>::quiet_NaN();
    else if (brake_start_m_ <= s_.initial_length_m) r.t_decel_start_s = 0;
    else r.t_decel_start_s = t_brake_ >= 0 ? t_brake_ : std::numeric_limits<double>::quiet_NaN();
  }

 protected:
  Tension commanded(const ReelInput& in, const Separation& sep) const override {
    const double L = in.reel_state[0];
    const double n = std::clamp(brake_.scheduled_turns(L), 0.0, d_.brake_turns_max);
    return {brake_.factor(n) * brake_.base_N(L, sep.rate_m_s), false, 0.0};
  }
  int law_event_count() const override { return 2; }
  double law_event(int k, const ReelInput& in, const Tension&) const override {
    // 0: spool empty; 1: the brake's ramp reached (a kink in the commanded tension, and t₁)
    return k == 0 ? spool_.event(in.reel_state[0], d_) : in.reel_state[0] - brake_start_m_;
  }
  double speed_lo() const override { return 0.0; }
  double speed_hi() const override { return spool_.speed_hi(s_.max_reel_speed_m_s); }
  void law_report(ClosedLoopReport& q) const override {
    spool_.report(q);
    q.min_brake_turns = 1e300;
    for (double n : d_.schedule_turns) {
      q.max_brake_turns = std::max(q.max_brake_turns, n);
      q.min_brake_turns = std::min(q.min_brake_turns, n);
    }
    if (d_.schedule_turns.empty()) q.min_brake_turns = 0;
  }

 private:
  const DeployerSettings& d_;
  Brake brake_;
  double brake_start_m_;
  SpoolLock spool_;
  double t_brake_ = -1;
};

}  // namespace dtes::deployment::detail

namespace dtes::deployment {

void PassiveDeployerLaw::parse(JsonObject& o, ClosedLoopSettings& c, const std::string&) {
  spool = detail::parse_deployer(o.object("deployer", doc::deployer));
  c.reference_length_m = spool.spool_length_m;
  detail::parse_schedule(o, spool);
  if (!(c.initial_length_m < spool.spool_length_m))
    o.fail("initial_length_m", fmt::format("{} m must be less than the spool's {} m", c.initial_length_m,
                                           spool.spool_length_m));
  c.deployment_time_s = o.number("deployment_time_s", Bound::positive(), doc::deployment_time_s);
}

std::unique_ptr<ReelModel> PassiveDeployerLaw::make_reel(const ClosedLoopSettings& c, const Common& common) const {
  return std::make_unique<detail::PassiveDeployerReel>(c, common, spool);
}

std::string PassiveDeployerLaw::describe(const ClosedLoopSettings&) const {
  using report::num;
  return fmt::format("passive deployer, open-loop brake schedule: T = e^(2π μ n)(T₀ + C ρ l̇² g(L)), μ = {}, "
                     "T₀ = {} N, C = {}, spool {} m", num(spool.friction_coefficient), num(spool.static_tension_N),
                     num(spool.dynamic_coefficient), num(spool.spool_length_m));
}

void PassiveDeployerLaw::report_rows(const ClosedLoopReport& q, std::vector<std::vector<std::string>>& rows) const {
  using report::num;
  rows.push_back({"brake turns used (range)", num(q.min_brake_turns, 3) + " … " + num(q.max_brake_turns, 3)});
  rows.push_back({"spool emptied (locked) at [s]", q.spool_locked ? num(q.t_spool_locked_s, 5) : "no"});
}

}  // namespace dtes::deployment
