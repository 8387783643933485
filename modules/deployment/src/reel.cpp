// The reel seam's shared pieces (reel.hpp): the body separation a closed-loop law measures, the choice of reel, and
// the closed-loop kinds' dispatch (controllers.hpp: every question asked of a kind answered by std::visit).
#include "dtes/deployment/reel.hpp"

#include <cmath>

#include "dtes/deployment/deployment.hpp"
#include "dtes/variant_kinds.hpp"
#include "tension_servo.hpp"

namespace dtes::deployment {

Separation separation(const ReelInput& in) {
  double l2 = 0, dot = 0;
  for (int c = 0; c < in.dimensions; ++c) {
    const double dr = in.r2[c] - in.r1[c];
    l2 += dr * dr;
    dot += dr * (in.v2[c] - in.v1[c]);
  }
  const double l = std::sqrt(l2);
  return {l, dot / l};
}

std::unique_ptr<ReelModel> make_reel(const Settings& s, const Common& c) {
  if (s.reel_factory) return s.reel_factory(s);
  if (s.closed_loop) return std::visit([&](const auto& m) { return m.make_reel(*s.closed_loop, c); }, s.closed_loop->law);
  return std::make_unique<OpenLoopReel>(s.law);
}

std::vector<std::string> controller_kind_names() {
  return kind_names<ControllerLaw>();
}

std::string_view controller_kind_name(const ClosedLoopSettings& s) {
  return std::visit([](const auto& m) { return std::decay_t<decltype(m)>::kName; }, s.law);
}

const TensionGains* tension_gains(const ClosedLoopSettings& s) {
  return std::visit(
      [](const auto& m) -> const TensionGains* {
        if constexpr (requires { m.tension; }) return &m.tension;
        else return nullptr;
      },
      s.law);
}

bool is_passive(const ClosedLoopSettings& s) {
  return std::visit(
      [](const auto& m) {
        using Law = std::decay_t<decltype(m)>;
        if constexpr (requires { Law::kPassive; }) return Law::kPassive;
        else return false;
      },
      s.law);
}

const DeployerSettings* deployer_of(const ClosedLoopSettings& s) {
  return std::visit(
      [](const auto& m) -> const DeployerSettings* {
        if constexpr (requires { m.deployer(); }) return m.deployer();
        else return nullptr;
      },
      s.law);
}

const DeploymentLaw* reference_law(const ClosedLoopSettings& s) {
  return std::visit(
      [](const auto& m) -> const DeploymentLaw* {
        if constexpr (requires { m.reference; }) return m.reference ? &*m.reference : nullptr;
        else return nullptr;
      },
      s.law);
}

std::optional<LinearTheory> linear_theory(const ClosedLoopSettings& s, double orbit_rate_rad_s) {
  return std::visit(
      [&](const auto& m) -> std::optional<LinearTheory> {
        if constexpr (requires { m.linear_theory(s, orbit_rate_rad_s); }) return m.linear_theory(s, orbit_rate_rad_s);
        else return std::nullopt;
      },
      s.law);
}

}  // namespace dtes::deployment
