#pragma once
// "kind": "constant_then_brake" (MODEL.md §4, AAS 97-406's law; src/law_constant_then_brake.cpp): constant v0 from
// l_init until l1, then the constant deceleration k = v0²/(2(lf − l1)) to lf:
//   t1 = (l1 − l_init)/v0,  t2 = t1 + 2(lf − l1)/v0.  With l1 == lf there is no brake (instant stop at t1).
#include "dtes/deployment/law_kind.hpp"

namespace dtes::deployment {

struct ConstantThenBrakeLaw {
  static constexpr std::string_view kName = "constant_then_brake";
  static constexpr std::string_view kNote = "the paper's";
  static constexpr bool kStabilityMaps = true;  // the paper's Fig. 4 and 6 vary its v0 and l1
  // The paper's baseline.
  double initial_length_m = 1;
  double exit_velocity_m_s = 0.5;  // v0
  double brake_length_m = 19500;   // l1
  double final_length_m = 20000;   // lf

  static ConstantThenBrakeLaw parse(JsonObject& o, const LawContext& ctx);
  LawPhases phases() const;  // throws std::invalid_argument unless v0 > 0, 0 < l_init <= l1 <= lf
};

}  // namespace dtes::deployment
