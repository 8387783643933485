// length_rate_control (closed_loop.hpp, MODEL.md §14): the reel is a speed actuator, l̇₀ = l̇_c with
//   l̇_c = ω l_r k_l (1 − l/l_r) + k_θ ω l θ + k_θ̇ l θ̇,   |l̇_c| ≤ max_reel_speed_m_s,
// θ = atan2(x₂ − x₁, z₂ − z₁) the in-plane angle (> 0 subsatellite ahead, the paper's frame) and θ̇ its rate: the
// family of length-rate laws with angle feedback (Beletsky & Levin 1993 ch. 3; Kim & Vadali 1995), of which
// k_θ = k_θ̇ = 0 is pure exponential length control (it leaves the libration undamped: s² + 3 = 0 is a factor).
// k_θ̇ < 0 pays out while the subsatellite swings back and damps it. Extra states: l₀, time at the speed limit.
#include <cmath>

#include <fmt/format.h>

#include "dtes/report.hpp"
#include "settings_detail.hpp"
#include "tension_servo.hpp"
#include "settings_doc.hpp"

namespace dtes::deployment::detail {

class LengthRateReel final : public ClosedLoopReel {
 public:
  LengthRateReel(const ClosedLoopSettings& s, const Common& c, const LengthRateControlLaw& law)
      : ClosedLoopReel(s, c), k_(law) {}
  ReelOutput evaluate(const ReelInput& in, double* rate) const override {
    const double v_raw = commanded(in) + yield(in);
    const double v = std::clamp(v_raw, -s_.max_reel_speed_m_s, s_.max_reel_speed_m_s);
    if (rate) {
      rate[0] = v;
      rate[1] = v != v_raw ? 1.0 : 0.0;
    }
    return {in.reel_state[0], v};
  }
  int event_count() const override { return 2; }
  double event(int i, const ReelInput& in) const override {
    const double v = commanded(in) + yield(in);
    return i == 0 ? v - s_.max_reel_speed_m_s : -s_.max_reel_speed_m_s - v;
  }
  void report(Result& r) const override { report_saturation(r); }

 private:
  double commanded(const ReelInput& in) const {
    const int D = in.dimensions;
    const double dx = in.r2[0] - in.r1[0], dz = in.r2[D - 1] - in.r1[D - 1];
    const double dvx = in.v2[0] - in.v1[0], dvz = in.v2[D - 1] - in.v1[D - 1];
    const double rho2 = dx * dx + dz * dz;
    const double theta = std::atan2(dx, dz);
    const double theta_dot = (dz * dvx - dx * dvz) / rho2;
    // The length loop closes on the reel's own paid-out length l₀ (its encoder), not the stretched body distance:
    // fed back through the elastic tether, a speed actuator drives the undamped axial mode unstable
    // (m s³ + (k − 3mω²) s + k ω k_l has no s² term: Routh fails for any k_l > 0).
    const double l = in.reel_state[0];
    return w_ * s_.reference_length_m * k_.gain_length * (1.0 - l / s_.reference_length_m) +
           k_.gain_angle * w_ * l * theta + k_.gain_angle_rate * l * theta_dot;
  }
  // The speed loop yields to the tension's departure from the gravity-gradient value 3 m_r ω² l₀ with time
  // constant τ (a series compliance at the reel, like the end damper): without it a stiff speed actuator drives
  // the undamped axial mode of the elastic tether unstable through the angle feedback's Coriolis coupling. Its
  // effect on the slow closed loop is of order l₀ m_r ω/(EA τ) (0.6 % on the baseline with τ = 100 s).
  double yield(const ReelInput& in) const {
    const double l0 = in.reel_state[0];
    const double T_el = EA_ * (separation(in).length_m - l0) / l0;
    return l0 * (T_el - 3 * m_r_ * w_ * w_ * l0) / (EA_ * s_.tension_loop_time_s);
  }
  const LengthRateControlLaw& k_;
};

}  // namespace dtes::deployment::detail

namespace dtes::deployment {

void LengthRateControlLaw::parse(JsonObject& o, ClosedLoopSettings& c, const std::string&) {
  c.reference_length_m = o.number("reference_length_m", Bound::positive(), doc::reference_length_m);
  gain_length = o.number_or("gain_length", 1.0, Bound::positive(), doc::gain_length);
  gain_angle = o.number_or("gain_angle", 0.0, doc::gain_angle);
  gain_angle_rate = o.number_or("gain_angle_rate", -1.0, doc::gain_angle_rate);
  const double c2 = gain_length - 2 * gain_angle_rate, c1 = 3 - 2 * gain_angle, c0 = 3 * gain_length;
  if (!(c1 > 0)) o.fail("gain_angle", fmt::format("k_theta = {} must be < 1.5 (3 - 2 k_theta > 0, Routh)", gain_angle));
  if (!(c2 > 0 && c2 * c1 > c0))
    o.fail("gain_angle_rate",
           fmt::format("k_thetadot = {} leaves s^3 + {} s^2 + {} s + {} unstable (Routh needs (k_l - 2 k_thetadot)"
                       "(3 - 2 k_theta) > 3 k_l): use k_thetadot < 0", gain_angle_rate, c2, c1, c0));
  c.deployment_time_s = o.number("deployment_time_s", Bound::positive(), doc::deployment_time_s);
}

std::unique_ptr<ReelModel> LengthRateControlLaw::make_reel(const ClosedLoopSettings& c, const Common& common) const {
  return std::make_unique<detail::LengthRateReel>(c, common, *this);
}

// u' = −k_l u + k_θ θ + k_θ̇ θ',  θ'' = −2 u' − 3 θ  →  s³ + (k_l + 2k_θ̇) s² + (3 + 2k_θ) s + 3 k_l = 0 (closed_loop.hpp).
std::optional<LinearTheory> LengthRateControlLaw::linear_theory(const ClosedLoopSettings&, double w) const {
  LinearTheory lt;
  const double kl = gain_length, kt = gain_angle, kd = gain_angle_rate;
  lt.polynomial = {1, kl - 2 * kd, 3 - 2 * kt, 3 * kl};
  lt.condition = "k_l > 0, k_l - 2 k_thetadot > 0, 3 - 2 k_theta > 0, (k_l - 2 k_thetadot)(3 - 2 k_theta) > 3 k_l (Routh)";
  solve_linear_theory(lt, w);
  return lt;
}

std::string LengthRateControlLaw::describe(const ClosedLoopSettings& c) const {
  using report::num;
  return fmt::format("length-rate control l̇ = ω l_r k_l (1 − l/l_r) + k_θ ω l θ + k_θ̇ l θ̇, k_l = {}, k_θ = {}, "
                     "k_θ̇ = {}, l_r = {} m", num(gain_length), num(gain_angle), num(gain_angle_rate),
                     num(c.reference_length_m));
}

void LengthRateControlLaw::report_rows(const ClosedLoopReport&, std::vector<std::vector<std::string>>&) const {}

}  // namespace dtes::deployment
