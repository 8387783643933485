#pragma once
// "kind": "three_phase" (the paper's abstract; src/law_three_phase.cpp): the exit velocity rises from 0 to v0 in
// acceleration_time_s, either linearly in time ("linear_velocity": l0'' constant) or with the acceleration ∝ time
// ("linear_acceleration": l0'' = j t), then constant v0 until l1, then the constant-deceleration brake to lf.
#include "dtes/deployment/law_kind.hpp"

namespace dtes::deployment {

struct ThreePhaseLaw {
  static constexpr std::string_view kName = "three_phase";
  double initial_length_m = 1;
  double exit_velocity_m_s = 0.5;                  // v0
  double acceleration_time_s = 100;                // t_a
  bool acceleration_proportional_to_time = false;  // "linear_acceleration" (else "linear_velocity")
  double brake_length_m = 19500;                   // l1
  double final_length_m = 20000;                   // lf

  static ThreePhaseLaw parse(JsonObject& o, const LawContext& ctx);
  // Throws std::invalid_argument unless v0 > 0, t_a > 0, l_init > 0, l1 <= lf and the acceleration ends before l1.
  LawPhases phases() const;
};

}  // namespace dtes::deployment
