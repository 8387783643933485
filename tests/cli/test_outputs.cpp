// Outputs you can trust (issue #14), through the command line: I/O failures exit 3, a report is replaced as a unit,
// sweep's CSV and report are all-or-nothing, outputs never replace a symlink or a device, and `dtes merge` accepts
// only a complete, consistent set of shards (each refusal names the shard, exit 2).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_run.hpp"
#include "dtes/cli/app.hpp"
#include "dtes/io.hpp"

namespace fs = std::filesystem;

namespace {

using dtes::test::CliRun;
using dtes::test::dtes_run;
const std::string& kBaseline = dtes::test::kBaselineMission;

fs::path temp_dir(const std::string& name) { return dtes::test::fresh_temp_dir("outputs", name); }

std::string slurp(const fs::path& p) { return dtes::io::read_file(p); }
void spit(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

// A 6-point debris-only sweep (fast), as a single run or shard K/N.
std::vector<std::string> sweep_args(const fs::path& out, const std::string& shard = "",
                                    const std::vector<std::string>& extra = {}) {
  std::vector<std::string> a{"sweep", kBaseline, "--vary", "/tether/diameter_m=1e-4:3e-4:3", "--vary",
                             "/debris/lethal_ratio=[0.3,0.5]", "--analyses", "debris", "--quiet",
                             "--out", out.string()};
  if (!shard.empty()) { a.push_back("--shard"); a.push_back(shard); }
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

// Shards 1..n of the sweep in `d`; returns their paths.
std::vector<std::string> make_shards(const fs::path& d, unsigned n) {
  std::vector<std::string> files;
  for (unsigned k = 1; k <= n; ++k) {
    const fs::path f = d / ("shard_" + std::to_string(k) + ".csv");
    const CliRun r = dtes_run(sweep_args(f, std::to_string(k) + "/" + std::to_string(n)));
    EXPECT_EQ(r.code, 0) << r.err;
    files.push_back(f.string());
  }
  return files;
}

CliRun merge_run(const fs::path& out, const std::vector<std::string>& shards) {
  std::vector<std::string> a{"merge", out.string()};
  a.insert(a.end(), shards.begin(), shards.end());
  a.push_back("--quiet");
  return dtes_run(a);
}

void expect_refused(const CliRun& r, const fs::path& out, const std::string& names, const std::string& says) {
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(names), std::string::npos) << "should name " << names << ": " << r.err;
  EXPECT_NE(r.err.find(says), std::string::npos) << "should say " << says << ": " << r.err;
  EXPECT_FALSE(fs::exists(out)) << "a refused merge writes nothing";
}

}  // namespace

TEST(Outputs, DiskFullIsExitCode3) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  const CliRun r = dtes_run(sweep_args("/dev/full"));
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("I/O error"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("/dev/full"), std::string::npos) << r.err;
}

TEST(Outputs, ReportOnlyIntoAnExistingReportLeavesNoStaleFigures) {
  const auto d = temp_dir("only");
  const fs::path rep = d / "R";
  ASSERT_EQ(dtes_run({"report", kBaseline, "--out", rep.string(), "--only", "debris,survivability", "--quiet"}).code, 0);
  std::size_t before = 0;
  for (const auto& e : fs::directory_iterator(rep / "figures")) before += e.path().extension() == ".svg";
  ASSERT_GT(before, 1u);
  spit(rep / "figures" / "stale_from_last_time.svg", "<svg/>");
  ASSERT_EQ(dtes_run({"report", kBaseline, "--out", rep.string(), "--only", "survivability", "--quiet"}).code, 0);
  EXPECT_FALSE(fs::exists(rep / "figures" / "stale_from_last_time.svg"));
  for (const auto& e : fs::directory_iterator(rep / "figures"))
    EXPECT_EQ(e.path().filename().string().rfind("debris", 0), std::string::npos) << "stale: " << e.path();
  for (const auto& e : fs::directory_iterator(d))  // no staging directory left beside it
    EXPECT_EQ(e.path().filename().string().find("staging"), std::string::npos) << e.path();
}

TEST(Outputs, ReportIntoAHomeLikeDirectoryIsRefused) {
  const auto d = temp_dir("home");
  spit(d / "thesis.tex", "precious");
  const CliRun r = dtes_run({"report", kBaseline, "--out", d.string(), "--only", "survivability", "--quiet"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(slurp(d / "thesis.tex"), "precious");
}

TEST(Outputs, SweepReportWithABadOutWritesNothing) {
  const auto d = temp_dir("badout");
  const fs::path rep = d / "R";
  spit(d / "notes.txt", "a file, so notes.txt/t.csv cannot be written");
  const CliRun r = dtes_run(sweep_args(d / "notes.txt" / "t.csv", "", {"--report", rep.string()}));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_FALSE(fs::exists(rep));
  std::size_t left = 0;
  for (const auto& e : fs::directory_iterator(d))
    if (e.path().filename() != "notes.txt") { ++left; ADD_FAILURE() << "left behind: " << e.path(); }
  EXPECT_EQ(left, 0u);
  // And with an existing report: it stays as it was.
  ASSERT_EQ(dtes_run(sweep_args(d / "t.csv", "", {"--report", rep.string()})).code, 0);
  const std::string md = slurp(rep / "dtes_baseline.md");
  EXPECT_EQ(dtes_run(sweep_args(d, "", {"--report", rep.string()})).code, 2);  // --out is a directory
  EXPECT_EQ(slurp(rep / "dtes_baseline.md"), md);
}

TEST(Outputs, SweepOutIntoTheReportDirectoryLandsWithIt) {
  const auto d = temp_dir("inside");
  const fs::path rep = d / "R";
  ASSERT_EQ(dtes_run(sweep_args(rep / "trade.csv", "", {"--report", rep.string()})).code, 0);
  EXPECT_TRUE(fs::exists(rep / "trade.csv"));
  EXPECT_TRUE(fs::exists(rep / "dtes_baseline.md"));
}

TEST(Outputs, CsvThroughASymlinkKeepsTheLink) {
  const auto d = temp_dir("symlink");
  spit(d / "real.csv", "old");
  fs::create_symlink("real.csv", d / "link.csv");
  ASSERT_EQ(dtes_run(sweep_args(d / "link.csv")).code, 0);
  EXPECT_TRUE(fs::is_symlink(d / "link.csv"));
  EXPECT_EQ(slurp(d / "real.csv").rfind("# dtes-sweep/1 ", 0), 0u);
}

TEST(Merge, ShardsJoinToTheSingleRunByteForByte) {
  const auto d = temp_dir("merge_ok");
  ASSERT_EQ(dtes_run(sweep_args(d / "single.csv")).code, 0);
  const std::string single = slurp(d / "single.csv");
  EXPECT_EQ(single.rfind("# dtes-sweep/1 fingerprint=", 0), 0u) << single;
  EXPECT_NE(single.find(" shard=1/1 points=6\n# vary /tether/diameter_m=1e-4:3e-4:3\n# vary "
                        "/debris/lethal_ratio=[0.3,0.5]\npoint,"), std::string::npos) << single;
  auto shards = make_shards(d, 3);
  std::reverse(shards.begin(), shards.end());  // any order
  ASSERT_EQ(merge_run(d / "merged.csv", shards).code, 0);
  EXPECT_EQ(slurp(d / "merged.csv"), single);
}

TEST(Merge, EmptyShardsAreValidFilesAndMerge) {
  const auto d = temp_dir("merge_empty");
  ASSERT_EQ(dtes_run(sweep_args(d / "single.csv")).code, 0);
  const auto shards = make_shards(d, 8);  // 6 points: shards 7 and 8 have none
  const std::string empty = slurp(shards[7]);
  EXPECT_NE(empty.find("shard=8/8 points=6\n"), std::string::npos) << empty;
  EXPECT_NE(empty.find("\npoint,/tether/diameter_m,/debris/lethal_ratio\n"), std::string::npos) << empty;
  ASSERT_EQ(merge_run(d / "merged.csv", shards).code, 0);
  EXPECT_EQ(slurp(d / "merged.csv"), slurp(d / "single.csv"));
}

TEST(Merge, RefusesAMissingShardTheLastOneToo) {
  const auto d = temp_dir("merge_missing");
  auto shards = make_shards(d, 3);
  shards.pop_back();  // shard 3/3 (points 2 and 5) left out
  expect_refused(merge_run(d / "m.csv", shards), d / "m.csv", "3/3", "missing");
  const auto d8 = temp_dir("merge_missing_last");
  auto eight = make_shards(d8, 8);
  eight.pop_back();  // shard 8/8 holds no point: only the fingerprint's N shows it is missing
  expect_refused(merge_run(d8 / "m.csv", eight), d8 / "m.csv", "8/8", "missing");
}

TEST(Merge, RefusesShardsOfADifferentSweep) {
  const auto d = temp_dir("merge_mismatch");
  auto shards = make_shards(d, 2);
  const fs::path other = d / "other_2.csv";
  ASSERT_EQ(dtes_run(sweep_args(other, "2/2", {"--set", "/debris/uncertainty_factor=5"})).code, 0);
  expect_refused(merge_run(d / "m.csv", {shards[0], other.string()}), d / "m.csv", "other_2.csv", "not a shard of the same sweep");
}

TEST(Merge, RefusesAShardGivenTwiceAndADuplicatedPoint) {
  const auto d = temp_dir("merge_dup");
  auto shards = make_shards(d, 2);
  expect_refused(merge_run(d / "m.csv", {shards[0], shards[1], shards[1]}), d / "m.csv", "shard_2.csv", "given twice");
  std::string text = slurp(shards[1]);
  const auto end_line = text.rfind("# end ");  // the checksum line stays last
  const auto last_row = text.rfind('\n', end_line - 2) + 1;
  spit(shards[1], text.substr(0, end_line) + text.substr(last_row, end_line - last_row) + text.substr(end_line));
  expect_refused(merge_run(d / "m.csv", shards), d / "m.csv", "shard_2.csv:", "appears twice");
}

TEST(Merge, RefusesAnEditedSweptValue) {
  const auto d = temp_dir("merge_edit");
  auto shards = make_shards(d, 2);
  std::string text = slurp(shards[0]);
  const auto pos = text.find("\n0,0.0001,");
  ASSERT_NE(pos, std::string::npos) << text;
  text.replace(pos, 10, "\n0,0.0002,");
  spit(shards[0], text);
  expect_refused(merge_run(d / "m.csv", shards), d / "m.csv", "shard_1.csv:", "edited");
}

TEST(Merge, RefusesANonNumericResultCell) {
  const auto d = temp_dir("merge_text");
  auto shards = make_shards(d, 2);
  std::string text = slurp(shards[0]);
  text.insert(text.rfind("# end ") - 1, "x");  // the last cell of the last row: "1.25x"
  spit(shards[0], text);
  expect_refused(merge_run(d / "m.csv", shards), d / "m.csv", "shard_1.csv:", "expected a number");
}

TEST(Merge, RefusesCrlfDamage) {
  const auto d = temp_dir("merge_crlf");
  auto shards = make_shards(d, 2);
  std::string text = slurp(shards[1]), crlf;
  for (char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  spit(shards[1], crlf);
  expect_refused(merge_run(d / "m.csv", shards), d / "m.csv", "shard_2.csv:1", "CRLF");
}

TEST(Merge, RefusesATruncatedShard) {
  const auto d = temp_dir("merge_cut");
  auto shards = make_shards(d, 2);
  std::string text = slurp(shards[0]);
  spit(shards[0], text.substr(0, text.rfind('\n', text.size() - 2) + 1));  // the last line (the checksum) lost
  expect_refused(merge_run(d / "m.csv", shards), d / "m.csv", "shard_1.csv", "cut short");
  const auto end_line = text.rfind("# end ");
  spit(shards[0], text.substr(0, text.rfind('\n', end_line - 2) + 1));  // the last row lost too
  expect_refused(merge_run(d / "m.csv", shards), d / "m.csv", "shard_1.csv", "missing");
}

// An integer field (knots) drawn from a continuous distribution: refused, exit 2, naming that --sample and saying how
// an integer field is sampled (choice:[a,b,c]); nothing written.
TEST(DispersionCli, AnIntegerFieldDrawnFromAContinuousDistributionSaysHowToSampleIt) {
  const fs::path out = fs::temp_directory_path() / ("dtes_int_sample_" + std::to_string(::getpid()) + ".csv");
  const CliRun r = dtes_run({"sweep", kBaseline, "--analyses", "survivability", "--quiet", "--sample",
                             "/tether/knots=uniform:1:100", "--samples", "5", "--out", out.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--sample /tether/knots=uniform:1:100: /tether/knots: sweep point 0"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("sample an integer field with choice:[a,b,c]"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

// Every output creates its missing parents (as --report always did), and a command that fails after creating them
// leaves none behind: --out new/t.csv made new/, then the summary could not be written, so new/ goes again.
TEST(Outputs, OutputsCreateMissingParentsAndAFailureRemovesThem) {
  const auto d = temp_dir("parents");
  const std::string mission = dtes::test::kBaselineMission;
  ASSERT_EQ(dtes_run({"deploy", mission, "--csv", (d / "a" / "b" / "d.csv").string(), "--quiet"}).code, 0);
  EXPECT_TRUE(fs::is_regular_file(d / "a" / "b" / "d.csv"));
  ASSERT_EQ(dtes_run({"sweep", mission, "--vary", "/tether/knots=[1000,2000]", "--analyses", "debris", "--quiet",
                      "--out", (d / "c" / "t.csv").string(), "--report", (d / "e" / "R").string()}).code, 0);
  EXPECT_TRUE(fs::is_regular_file(d / "c" / "t.csv"));
  EXPECT_TRUE(fs::is_regular_file(d / "e" / "R" / "dtes_baseline.md"));
  spit(d / "blocker", "a file, not a directory");
  const CliRun r = dtes_run({"sweep", mission, "--sample", "/debris/flux_scale=lognormal:1:2", "--samples", "2",
                             "--analyses", "debris", "--quiet", "--out", (d / "new" / "deeper" / "t.csv").string(),
                             "--summary", (d / "blocker" / "s.json").string()});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find((d / "blocker" / "s.json").string()), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "new")) << "the parents --out created stay behind";
}

// A scaled flux is stated in the debris report beside the rates it scales (and only then).
TEST(Outputs, DebrisReportStatesTheFluxScale) {
  const auto scaled = dtes::test::dtes_run({"debris", kBaseline, "--set", "/debris/flux_scale=2.5"});
  ASSERT_EQ(scaled.code, 0) << scaled.err;
  EXPECT_NE(scaled.out.find("/debris/flux_scale = 2.5"), std::string::npos) << scaled.out.substr(0, 2000);
  EXPECT_EQ(dtes::test::dtes_run({"debris", kBaseline}).out.find("flux_scale"), std::string::npos);
  EXPECT_EQ(dtes::test::dtes_run({"debris", kBaseline, "--set", "/debris/flux_scale=0"}).code, 2);
}
