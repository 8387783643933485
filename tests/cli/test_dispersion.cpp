// Dispersion sweeps: distributions against their closed forms, the reproducible sample plan (Monte Carlo and Latin
// hypercube), the summary statistics (quantiles within their stated error, Spearman, Wilson), success flags, and
// the sweep invariants (same bytes for any thread count and sharding; merge checks every sampled value).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include "dtes/cli/dispersion.hpp"
#include "dtes/cli/sweep.hpp"
#include "dtes/error.hpp"
#include "dtes/io.hpp"
#include "cli_run.hpp"

using namespace dtes::cli;

namespace {
const std::string kBaseline = std::string(DTES_SOURCE_DIR) + "/mission_configs/dtes_baseline.json";
const std::string kDir = std::string(DTES_SOURCE_DIR) + "/mission_configs";
nlohmann::json baseline() { return dtes::read_json_file(kBaseline); }

SampleDesign design_of(const std::vector<std::string>& specs, std::size_t n, std::uint64_t seed,
                       SampleDesignKind kind = SampleDesignKind::monte_carlo) {
  SampleDesign d;
  for (const auto& s : specs) d.inputs.push_back(parse_dispersed_input(s));
  d.samples = n;
  d.seed = seed;
  d.design = kind;
  return d;
}

std::vector<double> sorted_values(const SampleDesign& d, std::size_t k) {
  const SamplePlan plan(d);
  std::vector<double> v;
  for (std::size_t j = 0; j < d.samples; ++j) v.push_back(plan.value(j, k));
  std::sort(v.begin(), v.end());
  return v;
}

std::size_t column(const SweepTable& t, const std::string& name) {
  const auto it = std::find(t.columns.begin(), t.columns.end(), name);
  EXPECT_NE(it, t.columns.end()) << name;
  return static_cast<std::size_t>(it - t.columns.begin());
}
}  // namespace

TEST(Dispersion, InverseCdfsMatchClosedForms) {
  EXPECT_NEAR(standard_normal_quantile(0.975), 1.959963984540054, 1e-13);
  EXPECT_NEAR(standard_normal_quantile(0.5), 0.0, 1e-15);
  EXPECT_NEAR(standard_normal_quantile(1e-6), -4.753424308822899, 1e-11);  // tail branch
  EXPECT_NEAR(standard_normal_quantile(0.999), 3.090232306167814, 1e-12);
  const auto ln = parse_dispersed_input("/x=lognormal:2:1.5").distribution;
  EXPECT_NEAR(ln.quantile(0.5), 2.0, 1e-14);
  EXPECT_NEAR(ln.quantile(0.8413447460685429), 3.0, 1e-12);  // median × factor at +1σ
  EXPECT_NEAR(ln.mean(), 2 * std::exp(0.5 * std::pow(std::log(1.5), 2)), 1e-14);
  const auto tri = parse_dispersed_input("/x=triangular:0:1:4").distribution;
  EXPECT_NEAR(tri.quantile(0.25), 1.0, 1e-14);                      // CDF at the mode = (1−0)/(4−0)
  EXPECT_NEAR(tri.quantile(0.5), 4 - std::sqrt(0.5 * 4 * 3), 1e-14);
  const auto ch = parse_dispersed_input("/x=choice:[1,2,5]").distribution;
  EXPECT_EQ(ch.quantile(0.1), 1);
  EXPECT_EQ(ch.quantile(0.5), 2);
  EXPECT_EQ(ch.quantile(0.99), 5);
  EXPECT_DOUBLE_EQ(parse_dispersed_input("/x=uniform:2:4").distribution.quantile(0.25), 2.5);
}

TEST(Dispersion, BadDistributionsNameTheSpec) {
  for (const char* bad : {"x=normal:1:2", "/x=normal:1", "/x=normal:1:-2", "/x=lognormal:0:2", "/x=lognormal:1:0.5",
                          "/x=uniform:2:1", "/x=triangular:0:5:4", "/x=choice:[]", "/x=gamma:1:2", "/x=normal:a:1"}) {
    try {
      parse_dispersed_input(bad);
      ADD_FAILURE() << bad;
    } catch (const dtes::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("--sample ") + bad), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(parse_design("sobol"), dtes::InputError);
}

TEST(Dispersion, SamplesDependOnSeedIndexAndInputOnly) {
  const auto d = design_of({"/a=uniform:0:1", "/b=normal:0:1"}, 100, 7);
  const auto big = design_of({"/a=uniform:0:1", "/b=normal:0:1"}, 1000, 7);
  const SamplePlan p(d), q(big);
  for (std::size_t j = 0; j < 100; ++j) {
    EXPECT_EQ(p.value(j, 0), q.value(j, 0));  // Monte Carlo: independent of N (and so of any shard)
    EXPECT_EQ(p.value(j, 1), q.value(j, 1));
  }
  EXPECT_NE(SamplePlan(design_of({"/a=uniform:0:1"}, 10, 8)).value(0, 0), p.value(0, 0));
  EXPECT_NE(p.value(0, 0), p.uniform(0, 1));  // inputs have their own streams
}

TEST(Dispersion, LatinHypercubeHasOneSampleInEveryStratum) {
  const auto d = design_of({"/a=uniform:0:1", "/b=uniform:0:1"}, 500, 3, SampleDesignKind::latin_hypercube);
  const SamplePlan p(d);
  for (std::size_t k = 0; k < 2; ++k) {
    std::set<std::size_t> strata;
    for (std::size_t j = 0; j < 500; ++j) strata.insert(static_cast<std::size_t>(p.uniform(j, k) * 500));
    EXPECT_EQ(strata.size(), 500u);
  }
  // The two inputs' permutations differ (else the inputs would be perfectly correlated).
  std::vector<double> a, b;
  for (std::size_t j = 0; j < 500; ++j) { a.push_back(p.uniform(j, 0)); b.push_back(p.uniform(j, 1)); }
  EXPECT_LT(std::abs(spearman(a, b)), 0.15);
}

// Closed form: a uniform and a normal input: the estimated quantiles are the distribution's within their stated
// error, the interval has the asymptotic width and its coverage is its nominal 95 %.
TEST(Dispersion, QuantilesMatchTheDistributionWithinTheirStatedError) {
  const std::size_t n = 4000;
  const auto d = design_of({"/u=uniform:2:5", "/z=normal:10:3"}, n, 11);
  const auto u = sorted_values(d, 0), z = sorted_values(d, 1);
  for (double p : {0.05, 0.5, 0.95}) {
    const QuantileEstimate qu = quantile_estimate(u, p), qz = quantile_estimate(z, p);
    const double exact_u = 2 + 3 * p, exact_z = 10 + 3 * standard_normal_quantile(p);
    EXPECT_NEAR(qu.value, exact_u, 1.5 * 0.5 * (qu.high - qu.low)) << p;  // ≈ 2.9 σ (see the test below)
    EXPECT_NEAR(qz.value, exact_z, 1.5 * 0.5 * (qz.high - qz.low)) << p;
    // Asymptotic width 2·1.96·√(p(1−p)/n)/f(ξ_p): uniform f = 1/3.
    const double width_u = 2 * 1.96 * std::sqrt(p * (1 - p) / n) * 3;
    EXPECT_NEAR(qu.high - qu.low, width_u, 0.35 * width_u) << p;
  }
  // The stated interval's coverage over 400 independent seeds (n = 300 each): at least its nominal 95 % less 2.5
  // binomial σ (≈ 2.7 %), at most 99.5 % (the outward rounding makes it a little conservative, not useless).
  for (double p : {0.05, 0.5, 0.95}) {
    int covered = 0;
    for (std::uint64_t seed = 1000; seed < 1400; ++seed) {
      const auto v = sorted_values(design_of({"/u=uniform:0:1"}, 300, seed), 0);
      const QuantileEstimate q = quantile_estimate(v, p);
      covered += q.low <= p && p <= q.high;
    }
    EXPECT_GE(covered, 0.95 * 400 - 2.5 * std::sqrt(400 * 0.95 * 0.05)) << p;
    EXPECT_LE(covered, 0.995 * 400) << p;
  }
  // Type 7 by hand on a small sample: h = (n−1)p.
  const std::vector<double> x{1, 2, 4, 8};
  EXPECT_DOUBLE_EQ(quantile_sorted(x, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(quantile_sorted(x, 0.95), 4 + 0.85 * 4);
}

TEST(Dispersion, SpearmanIsOneForMonotoneAndSmallForIndependent) {
  const auto d = design_of({"/a=normal:0:1", "/b=normal:0:1"}, 2000, 5);
  const SamplePlan p(d);
  std::vector<double> a, b, f;
  for (std::size_t j = 0; j < d.samples; ++j) {
    a.push_back(p.value(j, 0));
    b.push_back(p.value(j, 1));
    f.push_back(std::exp(3 * a.back()));  // monotone, very non-linear
  }
  EXPECT_NEAR(spearman(a, f), 1.0, 1e-12);
  for (double& v : f) v = -v;
  EXPECT_NEAR(spearman(a, f), -1.0, 1e-12);
  EXPECT_LT(std::abs(spearman(a, b)), 3 / std::sqrt(2000.0));  // 3σ of ρ under independence
  EXPECT_TRUE(std::isnan(spearman(a, std::vector<double>(a.size(), 1.0))));  // constant column
  EXPECT_NEAR(spearman({1, 2, 2, 3}, {1, 2, 2, 3}), 1.0, 1e-15);  // ties
}

TEST(Dispersion, WilsonIntervalMatchesPublishedValues) {
  const Proportion half = wilson_interval(5, 10);  // Newcombe 1998 (Stat. Med. 17:857), Table I: 0.2366–0.7634
  EXPECT_NEAR(half.low, 0.2366, 5e-5);
  EXPECT_NEAR(half.high, 0.7634, 5e-5);
  const Proportion none = wilson_interval(0, 10);  // closed form z²/(n + z²)
  EXPECT_EQ(none.low, 0.0);
  EXPECT_NEAR(none.high, 3.841458820694124 / 13.841458820694124, 1e-12);
  const Proportion all = wilson_interval(29, 29);  // Newcombe Table I: 29/29 → 0.8830–1
  EXPECT_NEAR(all.low, 0.8830, 5e-5);
}

TEST(Dispersion, SuccessFlagsFollowTheCriteria) {
  const nlohmann::json r = {{"deployment", {{"stable", true}, {"tension_margin", 29.3}}},
                            {"survivability", {{"accumulating", {{"mission_survival", 0.37}}}}},
                            {"lifetime", {{"lifetime_days", 160}, {"compliance", {{{"verdict", "PASS"}}, {{"verdict", "FAIL"}}}}}}};
  SuccessCriteria c;
  auto flags = success_flags(c, 0.9, r);
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"success.stable_deployment", "1"}, {"success.tension_margin", "1"}, {"success.survival", "0"},
      {"success.compliance", "0"}, {"success.all", "0"}};
  EXPECT_EQ(flags, expected);
  c.survival_min = 0.3;
  c.compliance = false;
  c.lifetime_min_days = 100;
  flags = success_flags(c, 0.9, r);
  EXPECT_EQ(flags.back(), (std::pair<std::string, std::string>{"success.all", "1"}));
  EXPECT_EQ(describe(c, 0.9), "stable_deployment tension_margin>=2 survival.accumulating>=0.3 lifetime_days>=100");
  const auto parsed = parse_success(nlohmann::json::parse(R"({"tension_margin_min": 3, "survival_min": null})"), "t.json");
  EXPECT_EQ(parsed.tension_margin_min, 3);
  EXPECT_TRUE(parsed.survival_off);
  try {
    parse_success(nlohmann::json::parse(R"({"tension_margin": 3})"), "t.json");
    FAIL();
  } catch (const dtes::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/success/tension_margin"), std::string::npos) << e.what();
  }
}

// The debris cut rate scales exactly with /debris/flux_scale (the dispersion's cut-rate factor).
TEST(Dispersion, FluxScaleMultipliesTheCutRate) {
  SweepSpec s;
  s.axes = {parse_axis("/debris/flux_scale=[1,2.5]")};
  s.analyses = {Analysis::debris};
  const SweepTable t = run_sweep(baseline(), kBaseline, kDir, s);
  const std::size_t c = column(t, "debris.cuts_per_day");
  EXPECT_NEAR(std::stod(t.rows[1][c]) / std::stod(t.rows[0][c]), 2.5, 1e-9);
  EXPECT_NEAR(std::stod(t.rows[0][c]), 19.997, 1e-3);  // the paper's Table 2 value is unchanged at scale 1
}

TEST(Dispersion, SameBytesForThreadsAndShardsAndTheSummaryRecounts) {
  SweepSpec s;
  s.vary_specs = {"/tether/knots=[4000,40000]"};
  s.axes = {parse_axis(s.vary_specs[0])};
  s.analyses = {Analysis::debris, Analysis::survivability};
  s.dispersion = design_of({"/tether/diameter_m=uniform:8e-5:1.5e-4", "/debris/flux_scale=lognormal:1:2"}, 30, 42,
                           SampleDesignKind::latin_hypercube);
  nlohmann::json base = baseline();
  base["survivability"]["monte_carlo"]["trials"] = 0;
  s.fingerprint = sweep_fingerprint(base, s, "test");
  s.context.threads = 1;
  const SweepTable single = run_sweep(base, kBaseline, kDir, s);
  const std::string csv = to_csv(single);
  s.context.threads = 2;
  EXPECT_EQ(to_csv(run_sweep(base, kBaseline, kDir, s)), csv);
  std::vector<SweepTable> shards;
  for (unsigned k = 1; k <= 4; ++k) {
    SweepSpec sh = s;
    sh.shard_index = k;
    sh.shard_count = 4;
    shards.push_back(parse_sweep_csv(to_csv(run_sweep(base, kBaseline, kDir, sh)), "s.csv"));
  }
  const SweepTable merged = merge(shards, {"s1", "s2", "s3", "s4"});
  EXPECT_EQ(to_csv(merged), csv);
  EXPECT_EQ(dispersion_summary(merged).dump(), dispersion_summary(single).dump());
  EXPECT_NE(csv.find("# sample /debris/flux_scale=lognormal:1:2\n# samples 30\n# design lhs\n# seed 42\n"),
            std::string::npos);
  EXPECT_EQ(single.rows.size(), 60u);

  // A plain recount of the CSV: grid point 1 (knots 40000) is rows 30..59.
  const nlohmann::json sum = dispersion_summary(parse_sweep_csv(csv, "x.csv"));
  const auto& g1 = sum["groups"][1];
  EXPECT_EQ(g1["grid"]["/tether/knots"], 40000);
  const std::size_t c = column(single, "debris.cuts_per_day");
  std::vector<double> v;
  for (std::size_t r = 30; r < 60; ++r) v.push_back(std::stod(single.rows[r][c]));
  std::sort(v.begin(), v.end());
  const double h = 29 * 0.95;  // type 7: h = (n − 1)p = 27.55
  const double q95 = v[27] + (h - 27) * (v[28] - v[27]);
  EXPECT_DOUBLE_EQ(g1["columns"]["debris.cuts_per_day"]["q95"]["value"].get<double>(), q95);
  // The cut rate is proportional to the flux scale (lognormal, factor 2) and depends on the diameter only weakly.
  EXPECT_GT(g1["sensitivity"]["debris.cuts_per_day"]["/debris/flux_scale"].get<double>(), 0.5);
  ASSERT_TRUE(g1["success"].contains("success.survival"));
  EXPECT_EQ(g1["success"]["success.survival"]["n"], 30);

  // An edited sampled value is refused, naming the column.
  std::string edited = to_csv(shards[0]);
  const auto row = edited.find("\n0,4000,0,");
  ASSERT_NE(row, std::string::npos);
  edited.insert(row + 10, "9");
  shards[0] = parse_sweep_csv(edited, "s.csv");
  try {
    merge(shards, {"s1", "s2", "s3", "s4"});
    FAIL();
  } catch (const dtes::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/tether/diameter_m"), std::string::npos) << e.what();
  }
}

TEST(Dispersion, ASampleThatIsAlsoAnAxisOrGivenTwiceIsRefused) {
  SweepSpec s;
  s.axes = {parse_axis("/tether/knots=[1000]")};
  s.dispersion = design_of({"/tether/knots=choice:[1,2]"}, 3, 1);
  EXPECT_THROW(run_sweep(baseline(), kBaseline, kDir, s), dtes::InputError);
  s.axes.clear();
  s.dispersion = design_of({"/tether/diameter_m=uniform:1e-4:2e-4", "/tether/diameter_m=uniform:1e-4:2e-4"}, 3, 1);
  EXPECT_THROW(run_sweep(baseline(), kBaseline, kDir, s), dtes::InputError);
}

// A survival of 1e-319 (subnormal) is a cell dtes writes: its shards must read back and merge.
TEST(Dispersion, SubnormalResultCellsReadBack) {
  std::string csv = "# dtes-sweep/1 fingerprint=0123456789abcdef shard=1/1 points=1\n# vary /x=[1]\n"
                    "point,/x,r\n0,1,1.063575116e-319\n";
  csv += "# end rows=1 fnv1a64=" + dtes::io::fnv1a64_hex(csv) + "\n";  // the checksum line of every sweep CSV
  const SweepTable t = parse_sweep_csv(csv, "x.csv");
  EXPECT_EQ(to_csv(merge({t}, {"x.csv"})), csv);
  EXPECT_THROW(parse_sweep_csv("# dtes-sweep/1 fingerprint=0123456789abcdef shard=1/1 points=1\n# vary /x=[1]\n"
                               "point,/x,r\n0,1,1e999\n", "x.csv"), dtes::InputError);
}

// ---- The command line ---------------------------------------------------------------------------------------------
namespace {
dtes::test::CliRun sweep_run(std::vector<std::string> extra) {
  std::vector<std::string> args{"sweep", kBaseline, "--analyses", "debris,survivability", "--quiet",
                                "--set", "/survivability/monte_carlo/trials=0"};
  args.insert(args.end(), extra.begin(), extra.end());
  return dtes::test::dtes_run(args);
}
}  // namespace

TEST(DispersionCli, BadUsageExitsTwoNamingTheOption) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--sample", "/tether/diameter_m=normal:1e-4"}, "--sample /tether/diameter_m=normal:1e-4"},
      {{"--sample", "/tether/diameter_m=uniform:8e-5:1e-4"}, "--samples N"},
      {{"--sample", "/tether/diameter_m=uniform:8e-5:1e-4", "--samples", "-3"}, "--samples -3"},
      {{"--sample", "/tether/diameter_m=uniform:8e-5:1e-4", "--samples", "3", "--design", "sobol"}, "--design sobol"},
      {{"--vary", "/tether/knots=[1,2]", "--seed", "4"}, "--seed"},
      // A normal that reaches below zero: the sample is named with the field and what was expected.
      {{"--sample", "/tether/diameter_m=normal:1e-4:1e-3", "--samples", "50"}, "/tether/diameter_m"},
  };
  for (const auto& [extra, needle] : cases) {
    const auto r = sweep_run(extra);
    EXPECT_EQ(r.code, 2) << needle << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
  }
  EXPECT_NE(sweep_run({"--sample", "/tether/diameter_m=normal:1e-4:1e-3", "--samples", "50"}).err.find("sweep point"),
            std::string::npos);
}

TEST(DispersionCli, SummaryBesideTheCsvAndFromTheMerge) {
  const auto dir = dtes::test::fresh_temp_dir("dispersion", "summary");
  const std::vector<std::string> d = {"--sample", "/tether/diameter_m=uniform:8e-5:1.2e-4", "--sample",
                                      "/debris/flux_scale=lognormal:1:2", "--samples", "12", "--seed", "9"};
  auto with = [&](std::vector<std::string> more) { more.insert(more.begin(), d.begin(), d.end()); return more; };
  ASSERT_EQ(sweep_run(with({"--out", (dir / "all.csv").string()})).code, 0);
  ASSERT_TRUE(std::filesystem::exists(dir / "all.summary.json"));
  std::vector<std::string> merge_args{"merge", (dir / "m.csv").string(), "--quiet"};
  for (int k = 1; k <= 3; ++k) {
    const auto shard = (dir / fmt::format("s{}.csv", k)).string();
    ASSERT_EQ(sweep_run(with({"--shard", fmt::format("{}/3", k), "--out", shard})).code, 0);
    merge_args.push_back(shard);
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "s1.summary.json"));  // a shard has no summary of its own
  // A device has no "beside": --out /dev/null runs and writes no summary (--summary FILE names one explicitly).
  EXPECT_EQ(sweep_run(with({"--out", "/dev/null"})).code, 0);
  ASSERT_EQ(sweep_run(with({"--out", "/dev/null", "--summary", (dir / "named.json").string()})).code, 0);
  EXPECT_EQ(dtes::io::read_file(dir / "named.json"), dtes::io::read_file(dir / "all.summary.json"));
  ASSERT_EQ(dtes::test::dtes_run(merge_args).code, 0);
  EXPECT_EQ(dtes::io::read_file(dir / "m.csv"), dtes::io::read_file(dir / "all.csv"));
  EXPECT_EQ(dtes::io::read_file(dir / "m.summary.json"), dtes::io::read_file(dir / "all.summary.json"));
  const auto s = nlohmann::json::parse(dtes::io::read_file(dir / "all.summary.json"));
  EXPECT_EQ(s["schema"], "dtes-dispersion-summary/1");
  EXPECT_EQ(s["groups"][0]["columns"]["/tether/diameter_m"]["role"], "input");
  // A different seed is a different sweep: its shards do not merge with these.
  ASSERT_EQ(sweep_run({"--sample", "/tether/diameter_m=uniform:8e-5:1.2e-4", "--sample",
                       "/debris/flux_scale=lognormal:1:2", "--samples", "12", "--seed", "10", "--shard", "1/3", "--out",
                       (dir / "s1.csv").string()}).code, 0);
  const auto r = dtes::test::dtes_run(merge_args);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("not a shard of the same sweep"), std::string::npos) << r.err;
}

TEST(DispersionCli, TradeFileEntriesAreBlamedOnTheFile) {
  const auto dir = dtes::test::fresh_temp_dir("dispersion", "trade");
  std::filesystem::copy(kBaseline, dir / "m.json");
  auto trade = nlohmann::json::parse(dtes::io::read_file(kDir + "/dispersion_baseline.json"));
  trade["mission"] = "m.json";
  trade["sample"][1] = "/debris/flux_scale=lognormal:1:0.5";
  dtes::io::write_file_atomic(dir / "t.json", trade.dump());
  auto r = dtes::test::dtes_run({"sweep", (dir / "t.json").string(), "--quiet"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("t.json: /sample/1"), std::string::npos) << r.err;
  trade = nlohmann::json::parse(dtes::io::read_file(kDir + "/dispersion_baseline.json"));
  trade["mission"] = "m.json";
  trade["success"]["tension_margin"] = 3;
  dtes::io::write_file_atomic(dir / "t.json", trade.dump());
  r = dtes::test::dtes_run({"sweep", (dir / "t.json").string(), "--quiet"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/success/tension_margin"), std::string::npos) << r.err;
}

// A grid of dispersed studies: the report plots each headline result's 5/50/95 % quantiles against the first axis.
TEST(DispersionCli, GridOfDispersionsReportsQuantilesAgainstTheAxis) {
  const auto dir = dtes::test::fresh_temp_dir("dispersion", "grid");
  const auto r = sweep_run({"--vary", "/tether/knots=[4000,40000,100000]", "--sample",
                            "/debris/flux_scale=lognormal:1:2", "--samples", "20", "--out", (dir / "g.csv").string(),
                            "--report", (dir / "rep").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto figures = nlohmann::json::parse(dtes::io::read_file(dir / "rep" / "dtes_baseline.json"))["figures"];
  const auto it = std::find_if(figures.begin(), figures.end(), [](const nlohmann::json& f) {
    // Named by the schema, not by the raw key (issue #25 item 7).
    return f["title"] == dtes::cli::sweep_column_label("survivability.per_period.mission_survival") + " (5, 50, 95 %)";
  });
  ASSERT_NE(it, figures.end()) << figures.dump().substr(0, 400);
  ASSERT_EQ((*it)["series"].size(), 3u);
  EXPECT_EQ((*it)["series"][1]["x"], nlohmann::json({4000, 40000, 100000}));
  // The lines are the summary's quantiles of each grid point (knots is the slow index: grid point g = point / 20).
  const auto summary = nlohmann::json::parse(dtes::io::read_file(dir / "g.summary.json"));
  for (std::size_t g = 0; g < 3; ++g) {
    const auto& q = summary["groups"][g]["columns"]["survivability.per_period.mission_survival"];
    EXPECT_EQ((*it)["series"][0]["y"][g], q["q05"]["value"]);
    EXPECT_EQ((*it)["series"][1]["y"][g], q["q50"]["value"]);
    EXPECT_EQ((*it)["series"][2]["y"][g], q["q95"]["value"]);
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "rep" / "figures" / "tornado_1.svg"));
  // The figures the section promises (issue #25 item 7): each headline result's CDF through its percentiles, the
  // success probabilities with their Wilson intervals, and tornados with the inputs named on the axis and the 95 %
  // band of independence, |rho| < 1.96/sqrt(n - 1).
  auto by_id = [&](const std::string& id) {
    const auto f = std::find_if(figures.begin(), figures.end(), [&](const nlohmann::json& x) { return x["id"] == id; });
    return f == figures.end() ? nlohmann::json() : *f;
  };
  const auto cdf = by_id("distribution_1");
  ASSERT_FALSE(cdf.is_null());
  const auto& pct = summary["groups"][0]["columns"][cdf["caption"].get<std::string>().substr(18, cdf["caption"].get<std::string>().find('`', 18) - 18)]["percentiles"];
  ASSERT_EQ(pct.size(), 101u);
  EXPECT_EQ(cdf["series"][0]["x"], pct);
  EXPECT_EQ(cdf["series"][0]["y"][50], 0.5);
  const auto success = by_id("success_1");
  ASSERT_FALSE(success.is_null());
  const auto& all = summary["groups"][0]["success"]["success.all"];  // the last row, "all criteria"
  ASSERT_TRUE(success.contains("y_names"));
  EXPECT_EQ(success["series"][1]["x"].back(), all["probability"]);
  EXPECT_EQ(success["series"][0]["x"][success["series"][0]["x"].size() - 3], all["wilson95_low"]);
  const auto tornado = by_id("tornado_1");
  ASSERT_TRUE(tornado.contains("y_names"));
  EXPECT_EQ(tornado["y_names"][0]["name"], dtes::cli::sweep_column_label("/debris/flux_scale"));
  bool named = false;  // "Sensitivity of <the result's name>", not of its raw key
  for (const auto& c : dtes::cli::headline_sweep_columns())
    named = named || tornado["title"] == "Sensitivity of " + dtes::cli::sweep_column_label(c);
  EXPECT_TRUE(named) << tornado["title"];
  ASSERT_EQ(tornado["bands"].size(), 1u);
  EXPECT_NEAR(tornado["bands"][0]["x"][1].get<double>(), 1.959963984540054 / std::sqrt(20.0 - 1), 1e-12);
}

// A file that claims a 10⁷-sample Latin hypercube but holds one row is refused (a point missing) before the merge
// draws 10⁷ strata per input.
TEST(Dispersion, MergeRefusesAMissingPointBeforeDrawingStrata) {
  std::string csv = "# dtes-sweep/1 fingerprint=0123456789abcdef shard=1/1 points=10000000\n";
  for (int k = 0; k < 40; ++k) csv += fmt::format("# sample /x{}=uniform:0:1\n", k);
  csv += "# samples 10000000\n# design lhs\n# seed 1\n# success none\npoint,sample";
  for (int k = 0; k < 40; ++k) csv += fmt::format(",/x{}", k);
  csv += "\n0,0" + std::string(40, ',') + "\n";
  const auto t0 = std::chrono::steady_clock::now();
  try {
    merge({parse_sweep_csv(csv, "big.csv")}, {"big.csv"});
    FAIL();
  } catch (const dtes::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("point 1 of shard 1/1 is missing"), std::string::npos) << e.what();
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 2.0);
}

// Closed form through the whole sweep: a uniform and a normal input that the analyses pass straight through to a
// result column (debris.tether_diameter_m, survivability.inputs.mission_days): the summary's quantiles of those
// results are the distributions' within 1.5 × their stated 95 % error (≈ 2.9 σ: six checks that a correct method
// fails together with probability ≈ 2 %, not the 26 % of 1 ×), the means within 3.5 standard errors.
TEST(Dispersion, SummaryOfPassedThroughInputsMatchesTheDistributions) {
  SweepSpec s;
  s.analyses = {Analysis::debris, Analysis::survivability};
  s.dispersion = design_of({"/tether/diameter_m=uniform:1e-4:2e-4", "/survivability/mission_days=normal:10:1"}, 1500, 2);
  nlohmann::json base = baseline();
  base["survivability"]["monte_carlo"]["trials"] = 0;
  const nlohmann::json sum = dispersion_summary(run_sweep(base, kBaseline, kDir, s));
  const auto& cols = sum["groups"][0]["columns"];
  for (const auto& [column, dist] : std::vector<std::pair<std::string, std::size_t>>{
           {"debris.tether_diameter_m", 0}, {"survivability.inputs.mission_days", 1}}) {
    const Distribution& d = s.dispersion.inputs[dist].distribution;
    const auto& st = cols[column];
    ASSERT_EQ(st["n"], 1500) << column;
    EXPECT_NEAR(st["mean"].get<double>(), d.mean(), 3.5 * st["mean_error"].get<double>()) << column;
    for (const auto& [key, p] : std::vector<std::pair<std::string, double>>{{"q05", 0.05}, {"q50", 0.5}, {"q95", 0.95}})
      EXPECT_NEAR(st[key]["value"].get<double>(), d.quantile(p), 1.5 * st[key]["error"].get<double>()) << column << key;
  }
}

// A criterion with nothing to test (no lifetime.compliance in the results yet) is named as not evaluated.
TEST(Dispersion, ReportNamesCriteriaNotEvaluated) {
  SweepSpec s;
  s.analyses = {Analysis::debris};
  s.dispersion = design_of({"/debris/flux_scale=lognormal:1:2"}, 5, 1);
  const auto sec = dispersion_section(dispersion_summary(run_sweep(baseline(), kBaseline, kDir, s)), {});
  std::string notes;
  for (const auto& b : sec.blocks)
    if (const auto* n = std::get_if<dtes::report::Note>(&b)) notes += n->text;
  EXPECT_NE(notes.find("Not evaluated (the results carry nothing to test it on): stable_deployment, "
                       "tension_margin>=2, survival.accumulating>=0.9, compliance"), std::string::npos) << notes;
}

// Issue #27: the environment drawn like any other input — sampling its percentile uniformly is inverse-CDF sampling
// of the rate factor K, so the sampled cut rates' 5/50/95 % are the model's rate × 3^(Φ⁻¹(p)) (stated ×/÷ 3).
TEST(Dispersion, EnvironmentPercentileDrawsTheEnvironment) {
  SweepSpec s;
  s.analyses = {Analysis::debris};
  s.dispersion = design_of({"/debris/environment/percentile=uniform:0:100"}, 400, 7, SampleDesignKind::latin_hypercube);
  nlohmann::json base = baseline();
  base["debris"]["environment"] = {{"basis", "lognormal_factor"}, {"factor", 3}};
  const nlohmann::json sum = dispersion_summary(run_sweep(base, kBaseline, kDir, s));
  const auto& st = sum["groups"][0]["columns"]["debris.cuts_per_day"];
  for (const auto& [key, z] : std::vector<std::pair<std::string, double>>{
           {"q05", -1.6448536269514722}, {"q50", 0.0}, {"q95", 1.6448536269514722}}) {
    const double expect = 19.997 * std::pow(3.0, z);  // the baseline's 19.997 cuts/day (paper Table 2 row 1)
    EXPECT_NEAR(st[key]["value"].get<double>(), expect, 2 * st[key]["error"].get<double>() + 1e-3 * expect) << key;
  }
}
