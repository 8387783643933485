// passive_deployer (closed_loop.hpp, MODEL.md §14; Carroll 1993, the SEDS/TiPS deployer): the end body pulls the
// tether off a fixed spool through a barberpole brake of n turns (open-loop schedule n(L)); the exit holds the
// resisting tension e^(2π μ n)(T₀ + C ρ_lin l̇² g(L)) through tension_servo.hpp with pay-out only (l̇₀ ≥ 0: the
// spool sticks while the tether pulls less, slips when it pulls more); the spool locks when it is empty
// (l₀ = spool_length_m, a located event).
#include <fmt/format.h>

#include "dtes/report.hpp"
#include "settings_detail.hpp"
#include "tension_servo.hpp"
#include "settings_doc.hpp"

namespace dtes::deployment::detail {

class PassiveDeployerReel final : public TensionServoReel {
 public:
  PassiveDeployerReel(const ClosedLoopSettings& s, const Common& c, const DeployerSettings& d)
      : TensionServoReel(s, c, nullptr), d_(d), brake_{&d, deployer_linear_density(d, c)} {}
  double final_length_m() const override { return d_.spool_length_m; }
  void on_event(int i, double t, double* x) override {
    if (i == 2 && !locked_) {
      locked_ = true;
      t_locked_ = t;
      return;
    }
    TensionServoReel::on_event(i, t, x);
  }

 protected:
  Tension commanded(const ReelInput& in, const Separation& sep) const override {
    const double L = in.reel_state[0];
    const double n = std::clamp(brake_.scheduled_turns(L), 0.0, d_.brake_turns_max);
    return {brake_.factor(n) * brake_.base_N(L, sep.rate_m_s), false, 0.0};
  }
  int law_event_count() const override { return 1; }
  double law_event(int, const ReelInput& in, const Tension&) const override {
    return in.reel_state[0] - d_.spool_length_m;  // spool empty
  }
  double speed_lo() const override { return 0.0; }
  double speed_hi() const override { return locked_ ? 0.0 : s_.max_reel_speed_m_s; }
  void law_report(ClosedLoopReport& q) const override {
    q.spool_locked = locked_;
    q.t_spool_locked_s = t_locked_;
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
  bool locked_ = false;
  double t_locked_ = -1;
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
