// Slack events the integration resolves, and the switches it does not (diagnostics.hpp, MODEL.md §6.1): a slack
// interval counts only if the slack l₀ − (l − d) exceeded the length tolerance atol + rtol·l. The convergence test:
// the counted events must not depend on the tolerance, where the raw switches do.
#include <gtest/gtest.h>

#include <string>

#include "dtes/deployment/deployment.hpp"
#include "dtes_test.hpp"

using namespace dtes;
using namespace dtes::deployment;

namespace {

// A mission file's deployment at the given tolerance (relative = absolute, as the configs set them).
Result run_config(const std::string& file, double tolerance, const nlohmann::json& law_patch = {}) {
  nlohmann::json doc = read_json_file(test::source_path("mission_configs/" + file).string());
  for (const char* section : {"debris", "survivability", "lifetime"}) doc.erase(section);
  doc["deployment"]["relative_tolerance"] = tolerance;
  doc["deployment"]["absolute_tolerance"] = tolerance;
  if (!law_patch.is_null()) doc["deployment"]["law"].update(law_patch);
  JsonObject root(doc, "");
  JsonObject dep = root.object("deployment");
  const Settings s = parse_settings(dep, Common{});
  const Common c = parse_common(root, deployed_length(s));
  root.finish();
  return run(s, c);
}

}  // namespace

// The two CubeSats (2 km, 0.5 m/s, 100 m brake) at the default tolerance 1e-8: the first 40 s, with the tension at
// ~1e-4 N, chatter across zero 177 times at depths ≤ 1.3e-7 m — within the length tolerance (1e-8 + 1e-8 × l), and
// gone at 1e-9 and 1e-11. Counting them made the deployment "fail on slack events"; now none counts, at every
// tolerance, and the run says how many it set aside and where.
TEST(SlackResolution, ChatterWithinTheToleranceIsNotCounted) {
  const Result loose = run_config("two_cubesats.json", 1e-8), tight = run_config("two_cubesats.json", 1e-11);
  EXPECT_EQ(loose.slack_events, 0);
  EXPECT_EQ(tight.slack_events, 0);
  EXPECT_EQ(tight.unresolved_slack_switches, 0) << "converged: no switch at all at 1e-11";
  EXPECT_GT(loose.unresolved_slack_switches, 100) << "the artefact this guards against is still produced at 1e-8";
  EXPECT_LT(loose.unresolved_slack_max_depth_m, 1e-8 + 1e-8 * 200.0) << "every one within the tolerance at l ≤ 200 m";
  EXPECT_GT(loose.unresolved_slack_first_s, 0.0);
  EXPECT_LT(loose.unresolved_slack_last_s, 100.0) << "only while the tether is short and its tension near zero";
  EXPECT_EQ(loose.longest_slack_s, 0.0);
  EXPECT_EQ(loose.snap_load_N, 0.0);
  // The rest of the run is the same solution: libration to 1e-8 rad.
  EXPECT_NEAR(loose.libration_amplitude_rad, tight.libration_amplitude_rad, 1e-8);
  EXPECT_EQ(loose.verdict.level, tight.verdict.level);
}

// TiPS (passive deployer, 4 km): the tether really goes slack, metres deep, for up to 62 s. Every one of the 102
// events at 1e-11 is counted at 1e-9; at 1e-8 one (3e-5 m deep, under the 4e-5 m tolerance at 4 km) is set aside,
// so the count is converged to that one, and the longest interval and the snap load stay what they were.
TEST(SlackResolution, RealSlackIsCountedAtEveryTolerance) {
  const Result r8 = run_config("tips.json", 1e-8), r9 = run_config("tips.json", 1e-9),
               r11 = run_config("tips.json", 1e-11);
  EXPECT_EQ(r11.slack_events, 102);
  EXPECT_EQ(r11.unresolved_slack_switches, 0);
  EXPECT_EQ(r9.slack_events, r11.slack_events);
  EXPECT_GE(r8.slack_events, r11.slack_events - 1);
  EXPECT_LE(r8.slack_events + r8.unresolved_slack_switches, r11.slack_events);
  EXPECT_GT(r11.max_slack_depth_m, 1.0) << "metres of loose tether";
  EXPECT_NEAR(r8.max_slack_depth_m, r11.max_slack_depth_m, 0.01 * r11.max_slack_depth_m);
  EXPECT_NEAR(r8.longest_slack_s, r11.longest_slack_s, 1e-3);
  EXPECT_NEAR(r8.snap_load_N, r11.snap_load_N, 1e-4 * r11.snap_load_N);
}
