// A study's inputs as the adversarial review found them: one sample (no spread, so no sd and no interval), too few
// samples for a quantile's 95 % interval, an empty trade-file axis list, and a trade file's errors named as if they
// were command-line options.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "cli_run.hpp"
#include "dtes/cli/dispersion.hpp"
#include "dtes/cli/sweep.hpp"
#include "dtes/io.hpp"
#include "dtes/json_reader.hpp"
#include "dtes/report.hpp"

namespace fs = std::filesystem;
using dtes::test::CliRun;
using dtes::test::dtes_run;

namespace {

const std::string kBaseline = dtes::test::kBaselineMission;
fs::path temp_dir(const std::string& name) { return dtes::test::fresh_temp_dir("study_inputs", name); }

// A trade-study file beside the scratch directory's nothing, naming the baseline by its absolute path.
fs::path trade_file(const fs::path& dir, nlohmann::json members) {
  nlohmann::json t = {{"schema", "dtes-sweep/1"}, {"mission", kBaseline}, {"analyses", {"debris"}}};
  t.update(members);
  const fs::path f = dir / "t.json";
  std::ofstream(f) << t.dump(1);
  return f;
}

void expect_refusal(const CliRun& r, const std::string& said, const std::string& not_said = "") {
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(said), std::string::npos) << r.err;
  if (!not_said.empty()) {
    EXPECT_EQ(r.err.find(not_said), std::string::npos) << r.err;
  }
}

// P(lo ≤ B ≤ hi), B ~ Binomial(n, p): the coverage of [x_(lo), x_(hi + 1)], computed here on its own.
double coverage(int n, double p, int lo, int hi) {
  double c = 0;
  for (int k = lo; k <= hi; ++k) c += std::exp(std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0)) *
                                      std::pow(p, k) * std::pow(1 - p, n - k);
  return c;
}

}  // namespace

TEST(Dispersion, OneSampleIsRefusedWhereverItIsGiven) {
  const auto d = temp_dir("one_sample");
  for (const char* n : {"0", "1"}) {
    const CliRun r = dtes_run({"sweep", kBaseline, "--sample", "/debris/flux_scale=lognormal:1:2", "--samples", n,
                               "--analyses", "debris", "--quiet", "--out", (d / "s.csv").string()});
    expect_refusal(r, std::string("--samples ") + n + ": a dispersion needs at least 2 samples: one sample has no "
                      "spread");
    EXPECT_FALSE(fs::exists(d / "s.csv"));
  }
  const fs::path t = trade_file(d, {{"sample", {"/debris/flux_scale=lognormal:1:2"}}, {"samples", 1}});
  expect_refusal(dtes_run({"sweep", t.string(), "--quiet", "--out", (d / "s.csv").string()}),
                 t.string() + ": /samples: 1: a dispersion needs at least 2 samples", "--samples");
  // Two samples run; a CSV that says one sample (an older dtes's) is refused by merge at its line.
  ASSERT_EQ(dtes_run({"sweep", kBaseline, "--sample", "/debris/flux_scale=lognormal:1:2", "--samples", "2",
                      "--analyses", "debris", "--quiet", "--out", (d / "two.csv").string()}).code, 0);
  std::string csv = dtes::io::read_file(d / "two.csv");
  csv.replace(csv.find("# samples 2"), 11, "# samples 1");
  std::ofstream(d / "one.csv") << csv;
  expect_refusal(dtes_run({"merge", (d / "m.csv").string(), (d / "one.csv").string()}),
                 (d / "one.csv").string() + ":3: # samples 1: a dispersion needs at least 2 samples");
  EXPECT_FALSE(fs::exists(d / "m.csv"));
}

// Too few samples for a 95 % interval: the side that cannot be bounded is NaN (null in the summary), never the
// zero-width or too-narrow interval the normal approximation gave (3 samples: [x_(1), x_(2)] for the 5 % quantile,
// which holds it 14 % of the time).
TEST(Dispersion, FewSamplesLeaveAQuantileIntervalSideUnbounded) {
  const std::vector<double> three = {1, 2, 3};
  const auto q05 = dtes::cli::quantile_estimate(three, 0.05), q50 = dtes::cli::quantile_estimate(three, 0.5),
             q95 = dtes::cli::quantile_estimate(three, 0.95);
  EXPECT_TRUE(std::isnan(q05.low));
  EXPECT_EQ(q05.high, 3);
  EXPECT_TRUE(std::isnan(q50.low) && std::isnan(q50.high));
  EXPECT_EQ(q95.low, 1);
  EXPECT_TRUE(std::isnan(q95.high));
  // Every interval, for every n, holds the quantile with probability ≥ 95 % (values = ranks, so the bounds are the
  // ranks); the documented thresholds: 5/95 % bounded on both sides from n = 59, the median from n = 6.
  for (int n = 2; n <= 130; ++n) {
    std::vector<double> x(n);
    for (int i = 0; i < n; ++i) x[i] = i + 1;
    for (double p : {0.05, 0.5, 0.95}) {
      const auto q = dtes::cli::quantile_estimate(x, p);
      const int lo = std::isnan(q.low) ? 0 : static_cast<int>(q.low), hi = std::isnan(q.high) ? n : static_cast<int>(q.high) - 1;
      EXPECT_GE(coverage(n, p, lo, hi), 0.95) << "n " << n << " p " << p;
      const bool bounded = !std::isnan(q.low) && !std::isnan(q.high);
      EXPECT_EQ(bounded, n >= (p == 0.5 ? 6 : 59)) << "n " << n << " p " << p;
    }
  }
  // Where the normal approximation holds (n ≥ 70) the ranks are Conover's, unchanged: 400 samples, 5 %: 11 and 30.
  std::vector<double> x(400);
  for (int i = 0; i < 400; ++i) x[i] = i + 1;
  const auto q = dtes::cli::quantile_estimate(x, 0.05);
  EXPECT_EQ(q.low, 11);
  EXPECT_EQ(q.high, 30);
}

// A result present in one sample of the grid point has no sd: null in the summary, "n/a" in the report with the
// reason, never 0.
TEST(Dispersion, AColumnWithOneValueHasNoSd) {
  dtes::cli::SweepTable t;
  t.columns = {"point", "sample", "/debris/flux_scale", "debris.cuts_per_day", "debris.lethal_diameter_m"};
  t.sample = {"/debris/flux_scale=lognormal:1:2"};
  t.samples = 3;
  t.design = "mc";
  t.success = "none";
  t.rows = {{"0", "0", "1.1", "2.5", "3e-05"}, {"1", "1", "0.9", "", "3e-05"}, {"2", "2", "1.3", "", "3e-05"}};
  const nlohmann::json s = dtes::cli::dispersion_summary(t);
  const auto& cuts = s["groups"][0]["columns"]["debris.cuts_per_day"];
  EXPECT_EQ(cuts["n"], 1);
  EXPECT_TRUE(cuts["sd"].is_null()) << cuts.dump();
  EXPECT_TRUE(cuts["mean_error"].is_null());
  EXPECT_TRUE(cuts["q50"]["low"].is_null() && cuts["q50"]["error"].is_null());
  const auto& flux = s["groups"][0]["columns"]["/debris/flux_scale"];
  EXPECT_NEAR(flux["sd"].get<double>(), 0.2, 1e-12);  // 0.9, 1.1, 1.3
  const dtes::report::Section sec = dtes::cli::dispersion_section(s, {"debris.cuts_per_day"}, {});
  const dtes::report::Table* stats = nullptr;
  bool reason_given = false;
  for (const auto& b : sec.blocks) {
    if (const auto* tab = std::get_if<dtes::report::Table>(&b); tab && !stats) stats = tab;
    if (const auto* note = std::get_if<dtes::report::Note>(&b))
      reason_given = reason_given || note->text.rfind("n/a: too few values for the number (one value has no sd", 0) == 0;
  }
  EXPECT_TRUE(reason_given);
  ASSERT_NE(stats, nullptr);
  const auto& rows = stats->rows;
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1][2], "n/a");                   // the sd of one value
  EXPECT_EQ(rows[1][1], "2.5 ± n/a");             // its mean's error
  EXPECT_EQ(rows[0][2], "0.2");                   // the input's sd, three values
}

TEST(Sweep, AnEmptyVaryInATradeFileIsNamedWithWhatIsExpected) {
  const auto d = temp_dir("empty_vary");
  for (const nlohmann::json& members :
       {nlohmann::json{{"vary", nlohmann::json::array()}},
        nlohmann::json{{"vary", nlohmann::json::array()}, {"sample", {"/debris/flux_scale=lognormal:1:2"}},
                       {"samples", 4}}}) {
    const fs::path t = trade_file(d, members);
    expect_refusal(dtes_run({"sweep", t.string(), "--quiet", "--out", (d / "s.csv").string()}),
                   t.string() + ": /vary: an empty list has no grid axis: give at least one \"/pointer=FROM:TO:N\"");
    EXPECT_FALSE(fs::exists(d / "s.csv"));
  }
}

// A trade file's columns, samples, sample and axes are blamed on the file and its JSON path; the option's name only
// when the value came from the option.
TEST(Sweep, TradeFileErrorsNameTheFileNotAnOption) {
  const auto d = temp_dir("trade_names");
  const std::string out = (d / "s.csv").string();
  const nlohmann::json axis = {"/tether/knots=[1000,40000]"};
  fs::path t = trade_file(d, {{"vary", axis}, {"columns", {"debris.cuts_per_day", "nope.x"}}});
  expect_refusal(dtes_run({"sweep", t.string(), "--quiet", "--out", out}),
                 t.string() + ": /columns/1: \"nope.x\": not a result column", "--columns");
  t = trade_file(d, {{"vary", axis}, {"columns", {"debris.cuts_per_day"}}});
  expect_refusal(dtes_run({"sweep", t.string(), "--columns", "nope.y", "--quiet", "--out", out}),
                 "--columns nope.y: not a result column");
  t = trade_file(d, {{"vary", axis}, {"columns", {"debris.no_such_result"}}});
  expect_refusal(dtes_run({"sweep", t.string(), "--quiet", "--out", out}),
                 t.string() + ": /columns/0: \"debris.no_such_result\": no such result column", "--columns");
  t = trade_file(d, {{"vary", axis}, {"samples", 5}});
  expect_refusal(dtes_run({"sweep", t.string(), "--quiet", "--out", out}),
                 t.string() + ": /samples: a number of samples needs the inputs to draw", "--samples:");
  t = trade_file(d, {{"sample", {"/debris/flux_scale=lognormal:1:2"}}});
  expect_refusal(dtes_run({"sweep", t.string(), "--quiet", "--out", out}),
                 t.string() + ": /sample: dispersed inputs need the number of samples", "--sample:");
  t = trade_file(d, {{"vary", {"/tether/knots=[1000,40000]", "/tether/knots=[5,6]"}}});
  expect_refusal(dtes_run({"sweep", t.string(), "--quiet", "--out", out}),
                 t.string() + ": /vary/1: /tether/knots is also /vary/0", "--vary");
  t = trade_file(d, {{"vary", axis}});
  expect_refusal(dtes_run({"sweep", t.string(), "--vary", "/tether/knots=[7,8]", "--quiet", "--out", out}),
                 "--vary /tether/knots: the trade-study file " + t.string() + " already gives it (/vary/0)");
  EXPECT_FALSE(fs::exists(out));
}

// --columns replaces the file's columns, but a wrong file is still a wrong file (as for its analyses): each of the
// file's columns is checked by name (misspelt analysis, renamed result, empty) and blamed on its /columns/i.
TEST(Sweep, ATradeFilesColumnsAreCheckedWhenTheOptionReplacesThem) {
  const auto d = temp_dir("trade_columns");
  const std::string out = (d / "s.csv").string();
  const nlohmann::json axis = {"/tether/knots=[1000,40000]"};
  const std::vector<std::string> replaced = {"sweep", "", "--columns", "debris.cuts_per_day", "--quiet", "--out", out};
  auto run = [&](const fs::path& t) {
    std::vector<std::string> args = replaced;
    args[1] = t.string();
    return dtes_run(args);
  };
  fs::path t = trade_file(d, {{"vary", axis}, {"columns", {"debris.cuts_per_day", "debriss.cuts_per_day"}}});
  expect_refusal(run(t), t.string() + ": /columns/1: \"debriss.cuts_per_day\": not a result column (it starts with "
                                      "an analysis name: ", "--columns");
  t = trade_file(d, {{"vary", axis}, {"columns", {"survivability.paper.mission_survival"}}});
  expect_refusal(run(t), t.string() + ": /columns/0: \"survivability.paper.mission_survival\": ", "--columns");
  expect_refusal(run(t), "did you mean survivability.per_period.mission_survival");
  t = trade_file(d, {{"vary", axis}, {"columns", {""}}});
  expect_refusal(run(t), t.string() + ": /columns/0: \"\": an empty column name");
  EXPECT_FALSE(fs::exists(out));
  // A right file's columns, replaced: the option's are run (the file's static check passes; only one column kept).
  t = trade_file(d, {{"vary", axis}, {"columns", {"lifetime.lifetime_days"}}});
  const CliRun r = run(t);
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream csv(out);
  const std::string text((std::istreambuf_iterator<char>(csv)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("debris.cuts_per_day"), std::string::npos);
  EXPECT_EQ(text.find("lifetime."), std::string::npos);
}

TEST(Sweep, ATradeFilesUnknownAnalysisIsBlamedOnItsJsonPath) {
  const auto d = temp_dir("trade_analyses");
  const fs::path t = trade_file(d, {{"vary", {"/tether/knots=[1000,40000]"}}, {"analyses", {"debris", "debriss"}}});
  expect_refusal(dtes_run({"sweep", t.string(), "--quiet", "--out", (d / "s.csv").string()}),
                 t.string() + ": /analyses/1: \"debriss\": unknown analysis (expected deployment");
  // --analyses replaces the file's list, but a wrong file is still a wrong file.
  expect_refusal(dtes_run({"sweep", t.string(), "--analyses", "debris", "--quiet", "--out", (d / "s.csv").string()}),
                 t.string() + ": /analyses/1: \"debriss\"");
  EXPECT_FALSE(fs::exists(d / "s.csv"));
}

// A dispersion shard's summary or report would give the statistics of every N-th sample under the study's sample
// count: refused before anything runs (the merge writes the summary); a grid shard's report stays (carpets only).
TEST(Dispersion, AShardsSummaryOrReportIsRefused) {
  const auto d = temp_dir("shard_summary");
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{"--summary", (d / "s.json").string()},
        std::vector<std::string>{"--report", (d / "R").string()}}) {
    std::vector<std::string> args = {"sweep", kBaseline, "--sample", "/debris/flux_scale=lognormal:1:2", "--samples",
                                     "4", "--analyses", "debris", "--quiet", "--shard", "1/2", "--out",
                                     (d / "s.csv").string()};
    args.insert(args.end(), extra.begin(), extra.end());
    expect_refusal(dtes_run(args), extra[0] + " with --shard 1/2: a shard of a dispersion holds part of each grid "
                                              "point's samples");
    EXPECT_FALSE(fs::exists(d / "s.csv"));
    EXPECT_FALSE(fs::exists(extra[1]));
  }
  EXPECT_EQ(dtes_run({"sweep", kBaseline, "--vary", "/tether/knots=[1000,2000,3000]", "--analyses", "debris",
                      "--quiet", "--shard", "1/2", "--out", (d / "g.csv").string(), "--report", (d / "G").string()})
                .code,
            0);
}

// Lists given empty or with a name twice: said, not read as "every column" or run as if named once.
TEST(Sweep, EmptyColumnNamesAndRepeatedAnalysesAreRefused) {
  const auto d = temp_dir("lists");
  const std::string out = (d / "s.csv").string();
  const std::vector<std::string> grid = {"sweep", kBaseline, "--vary", "/tether/knots=[1000,2000]", "--quiet",
                                         "--out", out};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = grid;
    a.insert(a.end(), extra.begin(), extra.end());
    return dtes_run(a);
  };
  expect_refusal(with({"--analyses", "debris", "--columns", ""}), "--columns: empty (give result column names");
  expect_refusal(with({"--analyses", "debris", "--columns", "debris.cuts_per_day,,"}),
                 "--columns : an empty column name (names are comma-separated");
  expect_refusal(with({"--analyses", "debris,debris"}), "analysis \"debris\" is named twice in \"debris,debris\"");
  expect_refusal(dtes_run({"report", kBaseline, "--only", "debris,survivability,debris", "--out", (d / "R").string()}),
                 "analysis \"debris\" is named twice");
  const fs::path t = trade_file(d, {{"vary", {"/tether/knots=[1000,2000]"}}, {"analyses", {"debris", "debris"}}});
  expect_refusal(dtes_run({"sweep", t.string(), "--quiet", "--out", out}),
                 t.string() + ": /analyses/1: \"debris\" is also /analyses/0");
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(d / "R"));
}

// The file given to dtes sweep is a mission or a trade study by its /schema. A trade file of another version (or
// none) was read as a mission: "give at least one --vary", or with --vary "sweep point 0: --set /tether/...: the
// mission has no section". Said at /schema; nothing written.
TEST(Sweep, AFileOfAnotherSchemaIsSaidAtSchema) {
  const auto d = temp_dir("schema");
  const std::string out = (d / "s.csv").string();
  const nlohmann::json axis = {"/tether/knots=[1000,40000]"};
  for (const nlohmann::json& schema : {nlohmann::json("dtes-sweep/2"), nlohmann::json(nullptr)}) {
    nlohmann::json t = {{"mission", kBaseline}, {"vary", axis}};
    if (!schema.is_null()) t["schema"] = schema;
    std::ofstream(d / "t.json") << t.dump();
    for (const bool with_axis : {false, true}) {
      std::vector<std::string> args = {"sweep", (d / "t.json").string(), "--quiet", "--out", out};
      if (with_axis) args.insert(args.end(), {"--vary", "/tether/diameter_m=1e-4:2e-4:2"});
      expect_refusal(dtes_run(args), (d / "t.json").string() + ": /schema: expected \"dtes-mission/1\" (a mission) "
                                     "or \"dtes-sweep/1\" (a trade-study file), got " +
                                     (schema.is_null() ? std::string("none") : "\"dtes-sweep/2\""),
                     "--set");
    }
  }
  std::ofstream(d / "a.json") << "[1]";
  expect_refusal(dtes_run({"sweep", (d / "a.json").string(), "--vary", "/tether/knots=[1,2]", "--quiet"}),
                 (d / "a.json").string() + ": /: expected an object (a mission or a trade-study file), got a JSON "
                                           "array");
  EXPECT_FALSE(fs::exists(out));
}

// A trade file's /seed or /design in a grid (no samples) was blamed on "--seed, --design and --summary", options the
// command line did not give; the options keep their message.
TEST(Sweep, ATradeFilesSeedOrDesignWithoutSamplesIsBlamedOnItsKey) {
  const auto d = temp_dir("seed");
  const std::string out = (d / "s.csv").string();
  const nlohmann::json axis = {"/tether/knots=[1000,40000]"};
  for (const auto& [key, value] : {std::pair<std::string, nlohmann::json>{"seed", 5}, {"design", "lhs"}}) {
    const fs::path t = trade_file(d, {{"vary", axis}, {key, value}});
    expect_refusal(dtes_run({"sweep", t.string(), "--quiet", "--out", out}),
                   t.string() + ": /" + key + ": belongs to a dispersion (it shapes the draws)", "--seed");
  }
  expect_refusal(dtes_run({"sweep", trade_file(d, {{"vary", axis}}).string(), "--seed", "3", "--quiet", "--out", out}),
                 "--seed, --design and --summary belong to a dispersion");
  // The file's dispersion without its count is still said as such, not as a seed without samples.
  const fs::path t = trade_file(d, {{"sample", {"/debris/flux_scale=lognormal:1:2"}}, {"seed", 5}});
  expect_refusal(dtes_run({"sweep", t.string(), "--quiet", "--out", out}),
                 t.string() + ": /sample: dispersed inputs need the number of samples");
  EXPECT_FALSE(fs::exists(out));
}

// A column named twice was written once, silently (--analyses and --only refuse a repeat); an axis that writes into
// a section the mission lacks is named as the --vary it is, not as a --set.
TEST(Sweep, ARepeatedColumnAndAnAxisIntoAMissingSectionAreNamed) {
  const auto d = temp_dir("column_twice");
  const std::string out = (d / "s.csv").string();
  expect_refusal(dtes_run({"sweep", kBaseline, "--vary", "/tether/knots=[1000,2000]", "--analyses", "debris",
                           "--columns", "debris.cuts_per_day,debris.cuts_per_day", "--quiet", "--out", out}),
                 "--columns debris.cuts_per_day: named twice (each column once)");
  const fs::path t = trade_file(d, {{"vary", {"/tether/knots=[1000,2000]"}},
                                    {"columns", {"debris.cuts_per_day", "debris.cuts_per_day"}}});
  expect_refusal(dtes_run({"sweep", t.string(), "--quiet", "--out", out}),
                 t.string() + ": /columns/1: \"debris.cuts_per_day\": named twice");
  nlohmann::json m = nlohmann::json::parse(dtes::io::read_file(kBaseline));
  m.erase("survivability");
  std::ofstream(d / "m.json") << m.dump();
  expect_refusal(dtes_run({"sweep", (d / "m.json").string(), "--vary", "/survivability/target=0.5:0.9:3", "--quiet",
                           "--out", out}),
                 "--vary /survivability/target: sweep point 0: the mission has no section /survivability", "--set /");
  EXPECT_FALSE(fs::exists(out));
}

// An empty "mission" named the trade file's own directory and was said as "input file name is empty", with neither
// the trade file nor the key (an adversarial pass); optimize's /mission said the same.
TEST(Sweep, ATradeFilesEmptyMissionIsSaidAtItsKey) {
  const auto d = temp_dir("empty_mission");
  expect_refusal(dtes_run({"sweep", trade_file(d, {{"mission", ""}, {"vary", {"/tether/knots=[1,2]"}}}).string(),
                           "--quiet", "--out", (d / "s.csv").string()}),
                 (d / "t.json").string() + ": /mission: expected a mission file name, got \"\"");
  EXPECT_FALSE(fs::exists(d / "s.csv"));
}
