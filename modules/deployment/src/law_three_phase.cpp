// three_phase (laws/three_phase.hpp): its keys and its pieces.
#include <fmt/format.h>

#include <stdexcept>

#include "dtes/deployment/law.hpp"
#include "law_phases.hpp"
#include "settings_detail.hpp"

namespace dtes::deployment {

namespace {
const Doc kAccelerationTimeDoc{"t_a: the acceleration phase pays out v₀t_a/2 (or /3) and must end before "
                               "`brake_length_m`; the passive deployer only pulls, so the initial separation rate "
                               "must suit it"};
const Doc kAccelerationProfileDoc{
    "`linear_velocity`: l̇₀ = v₀ t/t_a; `linear_acceleration`: l̈₀ ∝ t, l̇₀ = v₀ (t/t_a)²"};
}  // namespace

ThreePhaseLaw ThreePhaseLaw::parse(JsonObject& o, const LawContext& ctx) {
  const double l_init = ctx.initial_length_m;
  const detail::CruiseBrake cb = detail::parse_cruise_brake(o, l_init);
  const double v0 = cb.exit_velocity_m_s, l1 = cb.brake_length_m;
  const double ta = o.number("acceleration_time_s", Bound::positive(), kAccelerationTimeDoc);
  const std::string prof = o.choice_or("acceleration_profile", {"linear_velocity", "linear_acceleration"},
                                       "linear_velocity", kAccelerationProfileDoc);
  const bool prop = prof == "linear_acceleration";
  const double l_at_v0 = l_init + v0 * ta * (prop ? 1.0 / 3.0 : 0.5);
  if (!(l_at_v0 <= l1))
    o.fail("acceleration_time_s",
           fmt::format("the acceleration phase pays out {} m before reaching exit_velocity_m_s = {} m/s, "
                       "beyond brake_length_m = {} m: shorten it or raise the brake length",
                       l_at_v0, v0, l1));
  return {l_init, v0, ta, prop, l1, cb.final_length_m};
}

LawPhases ThreePhaseLaw::phases() const {
  const double l_init = initial_length_m, v0 = exit_velocity_m_s, ta = acceleration_time_s, l1 = brake_length_m,
               lf = final_length_m;
  if (!(v0 > 0) || !(ta > 0) || !(l_init > 0) || !(lf >= l1))
    throw std::invalid_argument("three_phase: need v0 > 0, acceleration time > 0, l_init > 0, l1 <= lf");
  LawPhases law;
  LawPiece a;
  a.phase = "accelerate";
  a.free_length_m = l_init;
  if (acceleration_proportional_to_time)
    a.jerk_m_s3 = 2.0 * v0 / (ta * ta);  // l0'' = j t, l0' = j t²/2 = v0 at ta
  else
    a.acceleration_m_s2 = v0 / ta;
  law.pieces.push_back(a);
  LawPiece c = detail::next_piece(a, ta, "constant reel-out");
  c.exit_velocity_m_s = v0;  // exact, no round-off from the polynomial
  c.acceleration_m_s2 = 0;
  if (!(l1 >= c.free_length_m))
    throw std::invalid_argument("three_phase: the acceleration phase passes the brake length before reaching v0");
  law.pieces.push_back(c);
  detail::add_cruise_brake_station(law.pieces, v0, l1, lf, law.t_decel_start_s);
  return law;
}

}  // namespace dtes::deployment
