#pragma once
// Closed-loop deployment laws and the passive deployer (issue #13, MODEL.md §14): settings, linear theory and what
// a closed-loop run reports. Each is a ReelModel (reel.hpp) in its own source file:
//  * tension_control      (src/reel_tension_control.cpp)  T_c = m_r ω² [a (l − l_r) + b l̇/ω + 3 l_r]  (Rupp 1975)
//  * length_rate_control  (src/reel_length_rate.cpp)      l̇_c = ω l_r k_l (1 − l/l_r) + k_θ ω l θ + k_θ̇ l θ̇
//  * passive_deployer     (src/reel_deployer.cpp)         T = e^(2π μ n) (T₀ + C ρ_lin l̇² g(L))  (Carroll 1993)
//  * reference_tracking   (src/reel_deployer.cpp)         the deployer's n from feedback on a reference l_ref(t)
// The tension-servo formulation shared by the tension laws and the deployer is in src/tension_servo.hpp.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dtes/deployment/controllers.hpp"
#include "dtes/deployment/flight.hpp"
#include "dtes/deployment/law.hpp"

namespace dtes {
struct Common;
}

namespace dtes::deployment {

struct ClosedLoopSettings {
  ControllerLaw law;                   // the kind and its own parameters (controllers.hpp)
  double initial_length_m = 1;
  double reference_length_m = 20000;   // l_r (tension/length-rate control), the spool (deployer), the reference's end
  double deployment_time_s = 0;        // nominal end of deployment: on-station statistics start there
  // Actuator limits (all laws): |l̇₀| ≤ max_reel_speed_m_s; the tension floor and brake range are the kinds' own.
  double max_reel_speed_m_s = 10;
  double tension_loop_time_s = 5;      // τ: the reel's tension loop (tension_servo.hpp)
  std::string note;                    // what the mission reconstructs or assumes (report)
};
// The registered kinds' JSON names (controllers.hpp order), and the settings' kind.
std::vector<std::string> controller_kind_names();
std::string_view controller_kind_name(const ClosedLoopSettings& s);
// The tension gains of a kind that commands a tension about a reference (null: none), and whether the kind is a
// passive deployer (no feedback: its deployment ends when the spool locks; the verdict reads it).
const TensionGains* tension_gains(const ClosedLoopSettings& s);
bool is_passive(const ClosedLoopSettings& s);
// The deployer (spool and brake) the kind runs on (null: none); the reference trajectory it tracks (null: none).
const DeployerSettings* deployer_of(const ClosedLoopSettings& s);
const DeploymentLaw* reference_law(const ClosedLoopSettings& s);

// Δl = 3 l_r δ/(a − 3), δ = (l_r/R)(M₁ − M₂)/M (LinearTheory::settling_offset_m).
double gravity_gradient_settling_offset_m(double gain_length, double reference_length_m, double orbit_radius_m,
                                          double main_mass_kg, double sub_mass_kg);
// For tension_control, length_rate_control and reference_tracking (with its a, b); none for the others.
std::optional<LinearTheory> linear_theory(const ClosedLoopSettings& s, double orbit_rate_rad_s);

// What a closed-loop run adds to Result.
struct ClosedLoopReport {
  std::string kind;
  double saturated_time_s = 0;  // time at a limit (tension floor, reel speed, brake range)
  int saturation_events = 0;    // entries into a limit
  double min_tension_N = 0, max_reel_speed_m_s = 0;
  double max_brake_turns = 0, min_brake_turns = 0;  // deployer / tracking
  bool spool_locked = false;    // deployer: the spool emptied
  double t_spool_locked_s = -1;
  std::optional<LinearTheory> linear;
};

}  // namespace dtes::deployment
