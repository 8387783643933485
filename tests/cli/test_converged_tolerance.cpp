// A shipped mission's deployment verdict must not be an integrator artefact: its slack events, maximum libration and
// verdict at the mission's own tolerance are those of a ten times tighter one. two_cubesats at the default 1e-8
// counted 177 slack events (verdict `slack_events` fails) that vanish from 1e-9 on (0 at 1e-9, 1e-10, 1e-11); its
// mission file now sets 1e-10.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <string>

#include "dtes/cli/mission.hpp"
#include "dtes/cli/registry.hpp"

namespace {

const std::string kSource = DTES_SOURCE_DIR;

dtes::deployment::Result deploy(const std::string& mission, const std::vector<std::string>& overrides) {
  auto m = dtes::cli::load_mission(kSource + "/mission_configs/" + mission, overrides);
  return *dtes::cli::run_analyses(m, {dtes::cli::Analysis::deployment}).deployment;
}

TEST(ConvergedTolerance, TwoCubesatsSlackAndLibrationAreThoseOfATighterTolerance) {
  auto m = dtes::cli::load_mission(kSource + "/mission_configs/two_cubesats.json", {});
  const double tol = m.deployment->relative_tolerance;
  const std::string tighter = fmt::format("{:g}", tol / 10);
  const auto at_mission = deploy("two_cubesats.json", {});
  const auto at_tighter = deploy("two_cubesats.json", {"/deployment/relative_tolerance=" + tighter,
                                                       "/deployment/absolute_tolerance=" + tighter});
  EXPECT_EQ(at_mission.slack_events, at_tighter.slack_events);
  EXPECT_EQ(at_mission.slack_events, 0);
  EXPECT_NEAR(at_mission.max_libration_rad, at_tighter.max_libration_rad, 1e-6 * at_tighter.max_libration_rad);
  EXPECT_EQ(at_mission.verdict.level, at_tighter.verdict.level);
  EXPECT_EQ(at_mission.verdict.reasons.size(), at_tighter.verdict.reasons.size());
}

}  // namespace
