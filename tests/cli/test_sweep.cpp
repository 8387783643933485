// Trade studies: grid construction, sharding + merge identical to the single run, thread-count independence.
#include <gtest/gtest.h>

#include "dtes/cli/sweep.hpp"
#include "dtes/error.hpp"
#include "dtes/io.hpp"

using namespace dtes::cli;

namespace {
const std::string kBaseline = std::string(DTES_SOURCE_DIR) + "/mission_configs/dtes_baseline.json";
nlohmann::json baseline() { return dtes::read_json_file(kBaseline); }
const std::string kDir = std::string(DTES_SOURCE_DIR) + "/mission_configs";
}  // namespace

TEST(Sweep, AxisParsing) {
  auto a = parse_axis("/tether/diameter_m=1e-4:5e-4:5");
  EXPECT_EQ(a.pointer, "/tether/diameter_m");
  ASSERT_EQ(a.values.size(), 5u);
  EXPECT_DOUBLE_EQ(a.values[0], 1e-4);
  EXPECT_NEAR(a.values[2], 3e-4, 1e-18);
  EXPECT_DOUBLE_EQ(a.values[4], 5e-4);
  auto l = parse_axis("/tether/knots=[1000,4000,40000]");
  EXPECT_EQ(l.values, (std::vector<double>{1000, 4000, 40000}));
  auto g = parse_axis("/x=log:1:100:3");
  EXPECT_NEAR(g.values[1], 10.0, 1e-12);
  EXPECT_THROW(parse_axis("tether=1:2:3"), dtes::InputError);
  EXPECT_THROW(parse_axis("/t=1:2"), dtes::InputError);
  EXPECT_THROW(parse_axis("/t=1:2:0"), dtes::InputError);
  EXPECT_THROW(parse_axis("/t=a,b"), dtes::InputError);
  SweepSpec s;
  EXPECT_THROW(parse_shard("3/2", s), dtes::InputError);
  parse_shard("2/3", s);
  EXPECT_EQ(s.shard_index, 2u);
  EXPECT_EQ(s.shard_count, 3u);
  // Whole ends a whole number of steps apart give whole points exactly (an integer field refused point 193's
  // 7369.000000000001: an adversarial pass).
  const Axis knots = parse_axis("/tether/knots=1000:99967:3000");
  ASSERT_EQ(knots.values.size(), 3000u);
  for (std::size_t i = 0; i < knots.values.size(); ++i) ASSERT_EQ(knots.values[i], 1000.0 + 33.0 * i) << i;
  EXPECT_EQ(knots.values[193], 7369.0);
}

TEST(Sweep, BadGridPointNamesPointAndPath) {
  SweepSpec s;
  s.axes = {parse_axis("/tether/diameter_m=-1e-4:1e-4:3")};
  s.analyses = {Analysis::survivability};
  try {
    run_sweep(baseline(), kBaseline, kDir, s);
    FAIL() << "expected InputError";
  } catch (const dtes::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sweep point 0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("/tether/diameter_m"), std::string::npos) << e.what();
  }
}

// A point that passes the mission reader but fails in its analysis (here a 10 000 km tether whose deployment reaches
// the integrator's step limit: ~11 s of CPU, the cheapest such failure found) names the point and its swept values,
// as a refused point does; the error said only "/deployment/relative_tolerance: the deployment could not be
// integrated", whichever of thousands of points it was (an adversarial pass).
TEST(Sweep, APointWhoseAnalysisFailsIsNamed) {
  SweepSpec s;
  s.axes = {parse_axis("/deployment/law/final_length_m=[1e7]")};
  s.analyses = {Analysis::deployment};
  nlohmann::json m = baseline();
  for (const char* set : {"/deployment/law/brake_length_m=null", "/deployment/law/brake_distance_m=500",
                          "/deployment/output_interval_s=1000", "/deployment/stability=null",
                          "/survivability/monte_carlo/trials=0", "/lifetime=null"})
    dtes::apply_override(m, set);
  try {
    run_sweep(m, kBaseline, kDir, s);
    FAIL() << "expected InputError";
  } catch (const dtes::InputError& e) {
    EXPECT_EQ(e.location(), "/deployment/relative_tolerance") << e.what();
    EXPECT_EQ(e.message().rfind("sweep point 0 (/deployment/law/final_length_m=10000000): the deployment could not "
                                "be integrated", 0), 0u) << e.what();
  }
}

TEST(Sweep, ShardedThenMergedEqualsSingleRunAndThreadsDoNotMatter) {
  SweepSpec s;
  s.vary_specs = {"/tether/diameter_m=1e-4:3e-4:3", "/tether/knots=[1000,40000]"};
  for (const auto& v : s.vary_specs) s.axes.push_back(parse_axis(v));
  s.analyses = {Analysis::debris, Analysis::survivability};
  s.fingerprint = sweep_fingerprint(baseline(), s, "test");
  s.context.threads = 1;
  const std::string single = to_csv(run_sweep(baseline(), kBaseline, kDir, s));
  s.context.threads = 2;
  EXPECT_EQ(to_csv(run_sweep(baseline(), kBaseline, kDir, s)), single);
  std::vector<SweepTable> shards;
  const std::vector<std::string> names{"s1.csv", "s2.csv", "s3.csv", "s4.csv"};
  for (unsigned k = 1; k <= 4; ++k) {
    SweepSpec sh = s;
    sh.shard_index = k;
    sh.shard_count = 4;
    shards.push_back(parse_sweep_csv(to_csv(run_sweep(baseline(), kBaseline, kDir, sh)), "shard.csv"));
  }
  EXPECT_EQ(to_csv(merge(shards, names)), single);
  EXPECT_EQ(single.rfind("# dtes-sweep/1 fingerprint=" + s.fingerprint + " shard=1/1 points=6\n", 0), 0u) << single;
  // 6 points + header; the swept inputs are columns.
  auto t = parse_sweep_csv(single, "single.csv");
  EXPECT_EQ(t.rows.size(), 6u);
  EXPECT_EQ(t.columns[1], "/tether/diameter_m");
  EXPECT_EQ(t.columns[2], "/tether/knots");
  // Missing shard is an error.
  shards.pop_back();
  EXPECT_THROW(merge(shards, {"s1.csv", "s2.csv", "s3.csv"}), dtes::InputError);
}

TEST(Sweep, OversizedGridIsAnInputErrorNotAnAllocationFailure) {
  SweepSpec s;
  for (int k = 0; k < 4; ++k) s.axes.push_back(parse_axis("/tether/knots=1:1000:1000"));  // 10^12 points
  EXPECT_THROW(run_sweep(baseline(), kBaseline, kDir, s), dtes::InputError);
}

TEST(Sweep, RepeatedAxisIsAnInputError) {
  SweepSpec s;
  s.axes = {parse_axis("/tether/diameter_m=[1e-4,2e-4]"), parse_axis("/tether/diameter_m=[3e-4,4e-4]")};
  s.analyses = {Analysis::debris};
  EXPECT_THROW(run_sweep(baseline(), kBaseline, kDir, s), dtes::InputError);
}

TEST(Sweep, MergeRejectsShardsOfDifferentSweepsAndBadPoints) {
  const std::string head = "# dtes-sweep/1 fingerprint=0123456789abcdef shard=1/1 points=2\n# vary /x=[1,2]\n";
  auto a = parse_sweep_csv(head + "point,/x,y\n0,1,2\n", "a.csv");
  auto b = parse_sweep_csv(head + "point,/z,y\n1,2,2\n", "b.csv");
  EXPECT_THROW(merge({a, b}, {"a.csv", "b.csv"}), dtes::InputError);
  EXPECT_THROW(parse_sweep_csv(head + "point,/x\n1e0,1\n", "c.csv"), dtes::InputError);
  EXPECT_THROW(parse_sweep_csv(head + "point,/x\n99999999999999999999,1\n", "d.csv"), dtes::InputError);
  EXPECT_THROW(parse_sweep_csv("point,/x\n0,1\n", "e.csv"), dtes::InputError);  // no fingerprint line
}

// Found by fuzz_merge (CI, 2026-12-16): a header cell with a quote was accepted, written back CSV-quoted, and the
// merged file then did not read back to itself. dtes never writes such a column name, so the reader refuses it.
TEST(Sweep, HeaderCellThatNeedsQuotingIsRefusedWithItsLineAndColumn) {
  const std::string head = "# dtes-sweep/1 fingerprint=0123456789abcdef shard=1/1 points=2\n# vary /x=[1,2]\n";
  for (const std::string bad : {"point,/x,a\"b\n0,1,2\n", "point,/x,\n0,1,2\n", "point,/x,a b\n0,1,2\n"}) {
    try {
      (void)parse_sweep_csv(head + bad, "q.csv");
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const dtes::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("q.csv:3"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("column 3"), std::string::npos) << e.what();
    }
  }
}

// The fields the dispersion example varies get names a reader uses, not their keys word by word ("lifetime: drag
// coefficient tether", "lifetime atmosphere: f107 [sfu]" labelled the tornado's rows).
TEST(Sweep, DispersedFieldsHaveReadableNames) {
  for (const char* key : {"/debris/flux_scale", "/lifetime/drag_coefficient_tether", "/lifetime/atmosphere/f107_sfu"}) {
    const std::string name = sweep_column_label(key);
    EXPECT_EQ(name.find(':'), std::string::npos) << key << " → " << name;  // no "section: leaf" fallback
    EXPECT_EQ(name.find('_'), std::string::npos) << key << " → " << name;
  }
  EXPECT_EQ(sweep_column_label("/lifetime/atmosphere/f107_sfu"), "solar flux F10.7 [sfu]");
}
