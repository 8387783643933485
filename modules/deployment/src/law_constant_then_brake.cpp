// constant_then_brake (laws/constant_then_brake.hpp, MODEL.md §4): its keys and its pieces.
#include <stdexcept>

#include "dtes/deployment/law.hpp"
#include "law_phases.hpp"
#include "settings_detail.hpp"

namespace dtes::deployment {

ConstantThenBrakeLaw ConstantThenBrakeLaw::parse(JsonObject& o, const LawContext& ctx) {
  const detail::CruiseBrake cb = detail::parse_cruise_brake(o, ctx.initial_length_m);
  return {ctx.initial_length_m, cb.exit_velocity_m_s, cb.brake_length_m, cb.final_length_m};
}

LawPhases ConstantThenBrakeLaw::phases() const {
  const double l_init = initial_length_m, v0 = exit_velocity_m_s, l1 = brake_length_m, lf = final_length_m;
  if (!(v0 > 0) || !(l_init > 0) || !(l1 >= l_init) || !(lf >= l1))
    throw std::invalid_argument("constant_then_brake: need v0 > 0, 0 < l_init <= l1 <= lf");
  LawPhases law;
  LawPiece c;
  c.phase = "constant reel-out";
  c.free_length_m = l_init;
  c.exit_velocity_m_s = v0;
  law.pieces.push_back(c);
  detail::add_cruise_brake_station(law.pieces, v0, l1, lf, law.t_decel_start_s);
  return law;
}

}  // namespace dtes::deployment
