// /deployment/law for the closed-loop kinds and the passive deployer (README "JSON section"; closed_loop.hpp;
// /deployment/observed is read in settings_observed.cpp). Every error names its JSON path; the stability condition of the linearised closed
// loop is checked here (an unstable gain set is an input error naming the gain).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <variant>

#include "dtes/deployment/deployment.hpp"
#include "dtes/io.hpp"
#include "dtes/variant_kinds.hpp"
#include "settings_detail.hpp"
#include "settings_doc.hpp"

namespace dtes::deployment::detail {

DeployerSettings parse_deployer(JsonObject o) {
  DeployerSettings d;
  d.friction_coefficient = o.number_or("friction_coefficient", d.friction_coefficient, Bound::in_closed(0, 1), doc::friction_coefficient);
  d.static_tension_N = o.number_or("static_tension_N", 0.0, Bound::non_negative(), doc::static_tension_N);
  d.dynamic_coefficient = o.number_or("dynamic_coefficient", 1.0, Bound::non_negative(), doc::dynamic_coefficient);
  d.linear_density_kg_m = o.number_or("linear_density_kg_m", 0.0, Bound::non_negative(), doc::linear_density_kg_m);
  d.spool_length_m = o.number("spool_length_m", Bound::positive(), doc::spool_length_m);
  d.core_radius_ratio_squared = o.number_or("core_radius_ratio_squared", 0.25, Bound::in_open_closed(0, 1), doc::core_radius_ratio_squared);
  d.brake_turns_max = o.number_or("brake_turns_max", 6.0, Bound::in_closed(0, 20), doc::brake_turns_max);
  o.finish();
  return d;
}

// brake_schedule: a number (constant turns) or [[L_m, n], ...] with increasing lengths.
void parse_schedule(JsonObject& o, DeployerSettings& d) {
  const nlohmann::json& v = o.raw("brake_schedule", doc::brake_schedule);
  const std::string p = o.path_of("brake_schedule");
  if (v.is_number()) {
    d.schedule_length_m = {0.0};
    d.schedule_turns = {v.get<double>()};
  } else if (v.is_array() && !v.empty()) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      const auto& row = v[i];
      if (!row.is_array() || row.size() != 2 || !row[0].is_number() || !row[1].is_number())
        throw InputError(fmt::format("{}/{}: expected [paid_out_length_m, brake_turns], got {}", p, i, describe(row)));
      const double L = row[0].get<double>();
      if (i > 0 && !(L > d.schedule_length_m.back()))
        throw InputError(fmt::format("{}/{}: length {} m is not after the previous row's (lengths must increase)", p, i, L));
      d.schedule_length_m.push_back(L);
      d.schedule_turns.push_back(row[1].get<double>());
    }
  } else {
    throw InputError(fmt::format("{}: expected a number of turns or [[paid_out_length_m, brake_turns], ...], got {}",
                                 p, describe(v)));
  }
  for (std::size_t i = 0; i < d.schedule_turns.size(); ++i)
    if (!(d.schedule_turns[i] >= 0 && d.schedule_turns[i] <= d.brake_turns_max))
      throw InputError(fmt::format("{}{}: {} turns outside the brake range [0, brake_turns_max = {}]", p,
                                   v.is_array() ? fmt::format("/{}/1", i) : "", d.schedule_turns[i],
                                   d.brake_turns_max));
}

void parse_tension_gains(JsonObject& o, TensionGains& g) {
  // Linear theory (linear_theory.cpp): stable iff a > 3 and b > 0.
  g.gain_length = o.number("gain_length", doc::gain_length);
  if (!(g.gain_length > 3))
    o.fail("gain_length", fmt::format("a = {} must be > 3: the linearised in-plane closed loop "
                                      "s^4 + b s^3 + (a+4) s^2 + 3b s + 3(a-3) is unstable otherwise", g.gain_length));
  g.gain_rate = o.number("gain_rate", doc::gain_rate);
  if (!(g.gain_rate > 0))
    o.fail("gain_rate", fmt::format("b = {} must be > 0: without rate feedback the closed loop does not damp "
                                    "(Routh, s^4 + b s^3 + (a+4) s^2 + 3b s + 3(a-3))", g.gain_rate));
  g.min_tension_N = o.number_or("min_tension_N", -1.0, Bound::non_negative(),
                                Doc{doc::min_tension_N.meaning, "10⁻³ × 3ω²m_r l_r (a thousandth of the "
                                                                "gravity-gradient tension at the reference length)"});
}

namespace {

// The registered kind named `kind`, default-constructed (its parse fills it).
template <std::size_t I = 0>
ControllerLaw law_named(const std::string& kind) {
  if constexpr (I == std::variant_size_v<ControllerLaw>) {
    throw std::logic_error("unregistered closed-loop kind " + kind);
  } else {
    using Law = std::variant_alternative_t<I, ControllerLaw>;
    if (kind == Law::kName) return ControllerLaw(std::in_place_index<I>);
    return law_named<I + 1>(kind);
  }
}

template <class Law>
constexpr bool takes_deployer() {
  return requires(const Law& m) { m.deployer(); };
}

// "\"passive_deployer\" or \"reference_tracking\"": the kinds that run on a deployer.
std::string deployer_kinds() {
  std::vector<std::string> names;
  for_each_kind<ControllerLaw>([&]<class Law>(std::type_identity<Law>) {
    if constexpr (takes_deployer<Law>()) names.push_back(fmt::format("\"{}\"", Law::kName));
  });
  return fmt::format("{}", fmt::join(names, " or "));
}

}  // namespace

bool is_closed_loop_kind(const std::string& kind) {
  const std::vector<std::string> kinds = controller_kind_names();
  return std::find(kinds.begin(), kinds.end(), kind) != kinds.end();
}

void parse_closed_loop_law(JsonObject& o, const std::string& kind, Settings& s, const std::string& mission_dir) {
  ClosedLoopSettings c;
  c.law = law_named(kind);
  c.initial_length_m = o.number("initial_length_m", Bound::positive(), doc::initial_length_m);
  c.max_reel_speed_m_s = o.number_or("max_reel_speed_m_s", 10.0, Bound::positive(), doc::max_reel_speed_m_s);
  // The reel's tension loop (tension_servo.hpp) or, for a speed actuator, its speed loop's yield time.
  const double loop_default = std::visit([](const auto& m) { return m.kDefaultLoopTime_s; }, c.law);
  c.tension_loop_time_s = o.number_or("tension_loop_time_s", loop_default, Bound::positive(), doc::tension_loop_time_s);
  c.note = o.string_or("note", "", doc::note);
  std::visit([&](auto& m) { m.parse(o, c, mission_dir); }, c.law);  // its keys (src/reel_<kind>.cpp)
  const bool deployer = std::visit([](const auto& m) { return takes_deployer<std::decay_t<decltype(m)>>(); }, c.law);
  if (!deployer && o.has("deployer")) o.fail("deployer", "a passive deployer goes with kind " + deployer_kinds());
  o.finish();
  const DeploymentLaw* reference = reference_law(c);
  s.law = reference ? *reference : DeploymentLaw::fixed_length(c.initial_length_m);
  s.closed_loop = c;
}

}  // namespace dtes::deployment::detail
