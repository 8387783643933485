// `dtes optimize` on optimization files that contradict themselves or their outputs (a second adversarial pass):
// each is exit 2 naming the file and the JSON path (or the file itself), before any design runs, nothing written.
#include <gtest/gtest.h>

#include <fstream>

#include "../cli/cli_run.hpp"
#include "dtes_test.hpp"
#include "dtes/io.hpp"

namespace dtes::cli {
namespace {

nlohmann::json knots_problem() {
  return {{"schema", "dtes-optimize/1"},
          {"mission", test::kBaselineMission},
          {"set", {"/survivability/monte_carlo/trials=0"}},
          {"analyses", {"survivability"}},
          {"variables", {{{"pointer", "/tether/knots"}, {"kind", "integer"}, {"min", 1000}, {"max", 200000}}}},
          {"objectives", {{{"maximize", "survivability.accumulating.mission_survival"}}}},
          {"solver", {{"algorithm", "LN_SBPLX"}, {"max_evaluations", 4}}}};
}

test::CliRun run(const std::filesystem::path& dir, const std::string& name, const nlohmann::json& doc) {
  std::ofstream(dir / name) << doc.dump(2);
  return test::dtes_run({"optimize", (dir / name).string(), "-o", (dir / "out").string(), "-q"});
}

// The report is named after the optimization file, so a file called optimization.json, best.json or
// best.results.json had the report's figure data (STEM.json) written over the summary, the answer's mission or its
// results, exit 0 (the lost file found by an adversarial pass). Now refused, naming the file, before any design runs.
TEST(FileInputs, AFileNamedAfterAnOutputIsRefusedBeforeItRuns) {
  const auto dir = test::fresh_temp_dir("optimize", "stem");
  for (const std::string stem : {"optimization", "best", "best.results"}) {
    const auto r = run(dir, stem + ".json", knots_problem());
    EXPECT_EQ(r.code, 2) << stem << ": " << r.err;
    EXPECT_NE(r.err.find(stem + ".json: the report is named after this file (" + stem + ".md, .txt, .html, .json), "
                         "and " + stem + ".json is"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out")) << stem;
  }
  // Any other name is the report's own: evaluations.json beside evaluations.csv is no clash.
  const auto r = run(dir, "evaluations.json", knots_problem());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "evaluations.md"));
  EXPECT_EQ(read_json_file((dir / "out" / "best.json").string()).value("schema", ""), "dtes-mission/1");
}

// A pointer that cannot be written into the mission (through a number) was blamed on the first variable's bound, in
// the words of a --set the user never typed ("/variables/0/min: ... --set /tether/knots/: ..."). Now its variable.
TEST(FileInputs, APointerThatCannotBeWrittenIsBlamedOnItsVariable) {
  const auto dir = test::fresh_temp_dir("optimize", "pointer");
  nlohmann::json doc = knots_problem();
  doc["variables"].push_back({{"pointer", "/tether/strands/x"}, {"kind", "continuous"}, {"min", 1}, {"max", 2}});
  const auto r = run(dir, "opt.json", doc);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("opt.json: /variables/1/pointer: /tether/strands/x cannot be set in the mission: "
                       "/tether/strands is 2 in the mission, not an object or array"), std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("--set"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

// "set" and a variable on one field: the variable replaced the set value at every design, so the set was silently
// ignored (exit 0). As a sweep refuses a field both --set and swept, this is refused at the set.
TEST(FileInputs, AFieldBothSetAndVariedIsRefusedAtTheSet) {
  const auto dir = test::fresh_temp_dir("optimize", "set_varied");
  nlohmann::json doc = knots_problem();
  doc["set"].push_back("/tether/knots=5000");
  const auto r = run(dir, "opt.json", doc);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("opt.json: /set/1: /tether/knots is also a variable (/variables/0), which would replace the "
                       "set value at every design"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

// `--out ""` (a shell variable left unset) wrote the default optimize/STEM directory without a word; it is a name
// left empty, refused as sweep's and report's are, before any design runs.
TEST(FileInputs, AnEmptyOutNameIsRefused) {
  const auto dir = test::fresh_temp_dir("optimize", "empty_out");
  std::ofstream(dir / "opt.json") << knots_problem().dump(2);
  const auto r = test::dtes_run({"optimize", (dir / "opt.json").string(), "--out", "", "-q"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--out: the name is empty (expected a path)"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists("optimize/opt"));
}

// The output directory is replaced whole, and nothing checked that it held none of the inputs: an optimization of
// an earlier run's best.json into that run's directory replaced its mission, and with no feasible design deleted it
// (exit 0; an adversarial pass). Refused as report --out is, naming both, before any design runs.
TEST(FileInputs, AnOutputDirectoryHoldingTheMissionIsRefusedBeforeItRuns) {
  const auto dir = test::fresh_temp_dir("optimize", "holds_input");
  ASSERT_EQ(run(dir, "first.json", knots_problem()).code, 0);
  const std::string mission = io::read_file((dir / "out" / "best.json").string());
  nlohmann::json doc = knots_problem();
  doc["mission"] = (dir / "out" / "best.json").string();
  doc["set"] = nlohmann::json::array();
  doc["constraints"] = {{{"result", "survivability.accumulating.mission_survival"}, {"at_least", 2}}};  // never met
  const auto r = run(dir, "second.json", doc);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("holds the input"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("best.json"), std::string::npos) << r.err;
  EXPECT_EQ(io::read_file((dir / "out" / "best.json").string()), mission);
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "first.md"));
}

// --out DIR onto an existing directory that is not an earlier optimization's (notes of the user's) was refused only
// when the output was written, after the whole run (hours of designs, then exit 2). Now refused before any design
// runs: the objective below names a result no design gives, which the first design would say.
TEST(FileInputs, AnOutputDirectoryThatIsNotAReportIsRefusedBeforeAnyDesignRuns) {
  const auto dir = test::fresh_temp_dir("optimize", "not_a_report");
  std::filesystem::create_directories(dir / "out");
  std::ofstream(dir / "out" / "notes.txt") << "mine\n";
  nlohmann::json doc = knots_problem();
  doc["objectives"] = {{{"maximize", "survivability.nosuch"}}};
  const auto r = run(dir, "opt.json", doc);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err, "dtes: error: " + (dir / "out").string() + ": exists and holds notes.txt, and no report (no .md "
                   "file) (a report replaces the whole directory); move it away or name another directory\n");
  EXPECT_EQ(io::read_file((dir / "out" / "notes.txt").string()), "mine\n");
  // A file where the directory would be is refused so too.
  std::ofstream(dir / "file") << "x";
  std::ofstream(dir / "opt.json") << doc.dump(2);
  const auto f = test::dtes_run({"optimize", (dir / "opt.json").string(), "-o", (dir / "file").string(), "-q"});
  EXPECT_EQ(f.code, 2) << f.err;
  EXPECT_EQ(f.err, "dtes: error: " + (dir / "file").string() + ": exists and is not a directory\n");
}

}  // namespace
}  // namespace dtes::cli
