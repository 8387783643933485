// tension_control (closed_loop.hpp, MODEL.md §14; Rupp 1975, Kissel): the reel holds the tension
//   T_c = m_r ω² [a (l − l_r) + b l̇/ω + 3 l_r],   T_c ≥ min_tension_N (a reel cannot push),
// through the tension loop of tension_servo.hpp; |l̇₀| ≤ max_reel_speed_m_s. Reel-out (l < l_r) and retrieval
// (l > l_r) alike: the sign of l − l_r decides. Linearised in-plane roots: linear_theory.cpp.
#include <fmt/format.h>

#include "dtes/report.hpp"
#include "settings_detail.hpp"
#include "tension_servo.hpp"
#include "settings_doc.hpp"

namespace dtes::deployment::detail {

class TensionControlReel final : public TensionServoReel {
 public:
  using TensionServoReel::TensionServoReel;

 protected:
  Tension commanded(const ReelInput&, const Separation& sep) const override {
    const double T = rupp_tension(sep, s_.reference_length_m, 0.0, 0.0);
    return {std::max(T, t_min_), T < t_min_, T};
  }
};

}  // namespace dtes::deployment::detail

namespace dtes::deployment {

void TensionControlLaw::parse(JsonObject& o, ClosedLoopSettings& c, const std::string&) {
  detail::parse_tension_gains(o, tension);
  c.reference_length_m = o.number("reference_length_m", Bound::positive(), doc::reference_length_m);
  c.deployment_time_s = o.number("deployment_time_s", Bound::positive(), doc::deployment_time_s);
}

std::unique_ptr<ReelModel> TensionControlLaw::make_reel(const ClosedLoopSettings& c, const Common& common) const {
  return std::make_unique<detail::TensionControlReel>(c, common, &tension);
}

std::optional<LinearTheory> TensionControlLaw::linear_theory(const ClosedLoopSettings& c, double w) const {
  return tension_linear_theory(tension, c.tension_loop_time_s, w);
}

std::string TensionControlLaw::describe(const ClosedLoopSettings& c) const {
  using report::num;
  return fmt::format("tension control T = m_r ω² [a (l − l_r) + b l̇/ω + 3 l_r], a = {}, b = {}, l_r = {} m",
                     num(tension.gain_length), num(tension.gain_rate), num(c.reference_length_m));
}

void TensionControlLaw::report_rows(const ClosedLoopReport& q, std::vector<std::vector<std::string>>& rows) const {
  rows.push_back({"tension floor [N]", report::num(q.min_tension_N, 3)});
}

}  // namespace dtes::deployment
