#pragma once
// What every closed-loop deployment law (/deployment/law/kind, closed_loop.hpp) provides (issue #23 item 3): one
// struct per kind with its own parameters, its header in controllers/ and its reel in src/reel_<kind>.cpp, listed
// once in controllers.hpp (the variant). The shared code reaches a kind only through std::visit and these members:
//   static constexpr std::string_view kName;           the JSON "kind"
//   static constexpr double kDefaultLoopTime_s;         default /deployment/law/tension_loop_time_s
//   void parse(JsonObject& o, ClosedLoopSettings& c, const std::string& mission_dir);  its keys, after the shared
//                                                       ones (settings_closed_loop.cpp), deployment_time_s included
//   std::unique_ptr<ReelModel> make_reel(const ClosedLoopSettings& c, const Common& common) const;
//   std::string describe(const ClosedLoopSettings& c) const;   the report's "law" row
//   void report_rows(const ClosedLoopReport& q, std::vector<std::vector<std::string>>& rows) const;  its limits
// Optional: std::optional<LinearTheory> linear_theory(const ClosedLoopSettings&, double w) const [none];
//   TensionGains tension (a tension law about a reference) [none]; const DeployerSettings* deployer() const [none];
//   static constexpr bool kPassive (no feedback: the spool's locking ends the deployment) [false].
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dtes {
class JsonObject;
struct Common;
}  // namespace dtes

namespace dtes::deployment {

struct ClosedLoopSettings;  // closed_loop.hpp
struct ClosedLoopReport;    // closed_loop.hpp
class ReelModel;            // reel.hpp

// Passive (SEDS-type) deployer (MODEL.md §14): the end mass pulls the tether off a fixed spool through a barberpole
// brake; resisting tension T_res = e^(2π μ n) (T₀ + C ρ_lin v² g(L)), g(L) = 1/(f + (1 − f)(1 − L/L_spool)) the
// growth of the dynamic term as the spool empties (f = (r_core/r_full)²: the exit radius shrinks from r_full to
// r_core, the unwinding rate grows ∝ 1/r²). The spool cannot reel in (l̇₀ ≥ 0); it locks when empty.
struct DeployerSettings {
  double friction_coefficient = 0.18;  // μ, barberpole friction (0.1–0.2, MODEL.md §14)
  double static_tension_N = 0.0;       // T₀, the spool's static resistance
  double dynamic_coefficient = 1.0;    // C, multiplies ρ_lin v²
  double linear_density_kg_m = 0.0;    // ρ_lin; 0: ρ A × strands from /tether
  double spool_length_m = 0.0;         // L_spool, tether on the spool (the locking length)
  double core_radius_ratio_squared = 0.25;  // f = (r_core/r_full)²
  double brake_turns_max = 6;          // brake range [0, n_max]
  // Open-loop brake schedule n(L): [[L_m, n], ...] linear in the paid-out length (constant n if one row).
  std::vector<double> schedule_length_m, schedule_turns;
};

// The Rupp/Kissel tension gains (tension_control, reference_tracking): T_c = m_r ω² [a (l − l_ref) + b (l̇ − l̇_ref)/ω
// + 3 l_ref] − m_r l̈_ref, stable (linearised) iff a > 3 and b > 0; the tension floor T_c ≥ min_tension_N.
struct TensionGains {
  double gain_length = 4, gain_rate = 2;
  double min_tension_N = -1;           // < 0: 1e-3 of the gravity-gradient tension 3 m_r ω² l_r
};

// Linearised in-plane closed loop about l = l_r, θ = 0 (MODEL.md §14), in τ = ω t. Tension control:
//   u'' = (3 − a) u − b u' + 2 θ',  θ'' = −2 u' − 3 θ   →   s⁴ + b s³ + (a + 4) s² + 3 b s + 3 (a − 3) = 0
// (u = (l − l_r)/l_r); stable (Routh) iff a > 3 and b > 0. With the tension loop's first-order lag (the bodies feel
// T_c lagged by τ, tension_servo.hpp; ε = ωτ) the quintic
//   ε s⁵ + s⁴ + (b + 4ε) s³ + (a + 4) s² + (3b − 9ε) s + 3 (a − 3) = 0,
// which is the polynomial solved (`ideal_*` keeps the lag-free quartic's slowest decay). Length-rate control (the reel sets l̇ = l̇_c):
//   u' = −k_l u + k_θ θ + k_θ̇ θ',  θ'' = −2 u' − 3 θ   →   s³ + (k_l + 2k_θ̇) s² + (3 + 2k_θ) s + 3 k_l = 0.
// Decay time of each root −1/(ω Re s) (none for Re s ≥ 0).
struct LinearRoot {
  double re_per_s = 0, im_rad_s = 0;   // ω s
  std::optional<double> decay_time_s;  // −1/Re
};
struct LinearTheory {
  std::vector<double> polynomial;  // coefficients, highest power first (in s = d/dτ)
  std::vector<LinearRoot> roots;
  bool stable = false;
  std::string condition;           // the stability condition checked, in words
  std::optional<double> slowest_decay_time_s;
  // Tension laws: the loop lag the polynomial includes, and the lag-free quartic's slowest decay beside it.
  double loop_lag_s = 0;
  std::optional<double> ideal_slowest_decay_time_s;
  // Tension laws: where the law settles. Its 3 l_r is the first-order gravity-gradient tension; a vertical dumbbell
  // with its centre of mass at radius R needs 3 m_r ω² l [1 + (l/R)(M₁ − M₂)/M] (second order in l/R), so the loop
  // settles Δl = 3 l_r δ/(a − 3) long, δ = (l_r/R)(M₁ − M₂)/M (set by the caller, which knows the masses).
  std::optional<double> settling_offset_m;
};
// The tension laws' linear theory (a, b and the loop lag τ; linear_theory.cpp), and the roots of any polynomial.
LinearTheory tension_linear_theory(const TensionGains& g, double tension_loop_time_s, double orbit_rate_rad_s);
void solve_linear_theory(LinearTheory& lt, double orbit_rate_rad_s);

}  // namespace dtes::deployment
