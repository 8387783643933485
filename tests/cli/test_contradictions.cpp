// Inputs an adversarial pass found accepted with exit 0 although they said something else than what ran (session 14):
// each is now exit 2 with its option or file named, or a note says what was not written.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>

#include "cli_run.hpp"
#include "dtes/io.hpp"

namespace {

using dtes::test::CliRun;
using dtes::test::dtes_run;

const std::string kSeds2 = std::string(DTES_SOURCE_DIR) + "/mission_configs/seds2.json";

void expect_refused(const CliRun& r, const std::string& says) {
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
}

}  // namespace

// A field both set and swept would take the axis's value at every point; N = 1 would drop TO; FROM = TO repeats one
// point; NaN hours passed CLI11's range check.
TEST(Contradictions, SweepAxesThatSayTwoThingsAreRefused) {
  const std::vector<std::string> sweep = {"sweep", kSeds2, "--analyses", "debris", "--quiet"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = sweep;
    a.insert(a.end(), extra.begin(), extra.end());
    return dtes_run(a);
  };
  expect_refused(with({"--vary", "/tether/diameter_m=[7e-4,8e-4]", "--set", "/tether/diameter_m=3e-4"}),
                 "--set /tether/diameter_m: the field is also swept or dispersed");
  expect_refused(with({"--vary", "/tether/diameter_m=7e-4:8e-4:1"}), "N = 1 gives FROM alone");
  expect_refused(with({"--vary", "/tether/diameter_m=7e-4:7e-4:3"}), "FROM = TO gives 3 identical points");
  // A list with a value twice ran that point twice (exit 0), as FROM = TO did; hexadecimal was read as a number.
  expect_refused(with({"--vary", "/tether/diameter_m=[7e-4,8e-4,7e-4]"}), "7e-4 is listed twice");
  expect_refused(with({"--vary", "/tether/diameter_m=7e-4,0.0007"}), "0.0007 is listed twice");
  expect_refused(with({"--vary", "/tether/knots=0x10:0x20:2"}), "\"0x10\" is not a number");
  expect_refused(with({"--vary", "/tether/diameter_m=[7e-4,8e-4]", "--max-hours", "nan"}),
                 "--max-hours: expected a number of hours in [0, 1000000], got nan");
  EXPECT_EQ(with({"--vary", "/tether/diameter_m=7e-4:7e-4:1"}).code, 0);
  EXPECT_EQ(with({"--vary", "/tether/diameter_m=7e-4:8e-4:2", "--max-hours", "0"}).code, 0);
}

// A dispersion printed to standard output has nowhere to put its summary: said, not skipped silently.
TEST(Contradictions, ADispersionWithoutOutSaysItWroteNoSummary) {
  const CliRun r = dtes_run({"sweep", kSeds2, "--analyses", "debris", "--sample", "/debris/lethal_ratio=uniform:0.2:0.4",
                             "--samples", "3"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("no summary written"), std::string::npos) << r.err;
}

// A trade-study file where a mission is due (given to validate, or named by another trade file's /mission) is refused
// at its /schema, not by a --set that finds "no section".
TEST(Contradictions, ATradeFileIsNotAMission) {
  const auto dir = dtes::test::fresh_temp_dir("contradictions", "trade");
  std::ofstream(dir / "t.json") << R"({"schema": "dtes-sweep/1", "mission": "t.json", "vary": ["/tether/diameter_m=[1e-4,2e-4]"]})";
  const std::string t = (dir / "t.json").string();
  expect_refused(dtes_run({"sweep", t, "--quiet"}), "/schema: expected \"dtes-mission/1\" (a mission), got \"dtes-sweep/1\"");
  expect_refused(dtes_run({"validate", t}), "a trade-study file, for dtes sweep");
  // A success criterion in a grid's trade file (it belongs to a dispersion's success fraction) was ignored.
  std::ofstream(dir / "g.json") << R"({"schema": "dtes-sweep/1", "mission": ")" << kSeds2
                                << R"(", "vary": ["/tether/diameter_m=[7e-4,8e-4]"], "analyses": ["debris"],
                                       "success": {"survival_min": 0.5}})";
  expect_refused(dtes_run({"sweep", (dir / "g.json").string(), "--quiet"}),
                 "g.json: /success: a success criterion belongs to a dispersion");
}

// `help` with a topic it does not have is a usage error (it printed the usage with exit 0); density's
// Harris-Priester exponent with another model is refused like --level; an exponential whose band overflows is
// refused at its scale height (it wrote -nan with exit 0).
TEST(Contradictions, HelpTopicsAndDensityOptionsAreChecked) {
  expect_refused(dtes_run({"help", "bogus"}), "help bogus: expected help, help COMMAND");
  expect_refused(dtes_run({"help", "materials", "extra"}), "help materials extra");
  EXPECT_EQ(dtes_run({"help", "materials"}).code, 0);
  expect_refused(dtes_run({"--version", "extra"}), "--version takes nothing after it, got \"extra\"");
  expect_refused(dtes_run({"--help", "deploy"}), "--help takes nothing after it, got \"deploy\"");
  expect_refused(dtes_run({"-h", "x"}), "-h takes nothing after it");
  EXPECT_EQ(dtes_run({"--version"}).code, 0);
  EXPECT_EQ(dtes_run({"--help"}).code, 0);
  const auto dir = dtes::test::fresh_temp_dir("contradictions", "density");
  std::ofstream(dir / "p.csv") << "altitude_km\n200\n";
  const std::string points = (dir / "p.csv").string();
  expect_refused(dtes_run({"density", "--model", "vallado", "--points", points, "--harris-priester-exponent", "4"}),
                 "dtes density: --harris-priester-exponent: only used with");
  expect_refused(dtes_run({"density", "--model", "exponential", "--points", points, "--reference-altitude-km", "400",
                           "--reference-density-kg-m3", "1e-12", "--scale-height-km", "1e-3"}),
                 "dtes density: --scale-height-km: ρ₀ exp((h₀ − h)/H) is inf kg/m³ at 0 km");
  const CliRun ok = dtes_run({"density", "--model", "exponential", "--points", points, "--reference-altitude-km", "400",
                              "--reference-density-kg-m3", "1e-12", "--scale-height-km", "60"});
  ASSERT_EQ(ok.code, 0) << ok.err;
  EXPECT_NE(ok.out.find("200,2.803162489e-11"), std::string::npos) << ok.out;  // 1e-12 · e^(200/60)
}

// Knots take tether: more than fit end to end are refused at /tether/knots (1e9 knots on 20 km were 20 µm apart,
// twice the tether's length of knots, and ran).
TEST(Contradictions, KnotsThatDoNotFitOnTheTetherAreRefused) {
  expect_refused(dtes_run({"validate", dtes::test::kBaselineMission, "--set", "/tether/knots=20000000"}),
                 "/tether/knots: 20000000 knots of 0.001 m (/tether/knot_length_m) take 20000 m, more than the 20000 m");
  EXPECT_EQ(dtes_run({"validate", dtes::test::kBaselineMission, "--set", "/tether/knots=19999999", "--quiet"}).code, 0);
  EXPECT_EQ(dtes_run({"validate", dtes::test::kBaselineMission, "--set", "/tether/knots=1000000000", "--set",
                      "/tether/knot_length_m=0", "--quiet"}).code, 0) << "the paper's knots take no length";
}

// CLI11's own words replaced: an option given twice, arguments a command does not take (in the order given), an
// empty output name, a malformed pointer to `help schema`.
TEST(Contradictions, UsageMistakesAreSaidInTheToolsWords) {
  expect_refused(dtes_run({"deploy", kSeds2, "--csv", "a.csv", "--csv", "b.csv", "--quiet"}),
                 "dtes deploy: --csv: given more than once (it takes one value)");
  const auto dir = dtes::test::fresh_temp_dir("contradictions", "usage");
  std::ofstream(dir / "p.csv") << "altitude_km\n200\n";
  expect_refused(dtes_run({"density", "--model", "vallado", "--points", (dir / "p.csv").string(), "--quiet",
                           "--threads", "2"}),
                 "dtes density: not an argument this command takes: --quiet --threads 2");
  expect_refused(dtes_run({"report", kSeds2, "--out", "", "--quiet"}), "the report directory: the name is empty");
  expect_refused(dtes_run({"help", "schema", "/~2"}), "help schema: /~2 is not a JSON pointer");
  // Every pointer a user writes is checked the same way (RFC 6901: "~" only as "~0" or "~1"); before, a band's sample
  // "/a~2" aborted inside nlohmann's json_pointer (found by fuzz_mission).
  const std::string m = dtes::test::kBaselineMission;
  expect_refused(dtes_run({"validate", m, "--set", "/tether/a~2=1"}), "--set /tether/a~2=1: /tether/a~2 is not a JSON pointer");
  expect_refused(dtes_run({"sweep", m, "--vary", "/tether/a~=1,2", "--quiet"}),
                 "--vary /tether/a~=1,2: /tether/a~ is not a JSON pointer");
  expect_refused(dtes_run({"sweep", m, "--sample", "/tether/~3=uniform:1:2", "--samples", "4", "--quiet"}),
                 "--sample /tether/~3=uniform:1:2: /tether/~3 is not a JSON pointer");
}

// --csv onto the file standard output goes to would interleave the printed JSON and the CSV (an invalid file, exit 0):
// refused before the run, nothing written. The real process, since the check reads its standard output.
TEST(Contradictions, AnOutputThatIsStandardOutputIsRefused) {
  const auto dir = dtes::test::fresh_temp_dir("contradictions", "stdout");
  const std::string yes2 = std::string(DTES_SOURCE_DIR) + "/mission_configs/yes2.json";
  const std::string out = (dir / "run.txt").string(), err = (dir / "err.txt").string();
  const int s = std::system((std::string(DTES_BINARY) + " deploy " + yes2 + " --quiet --json --csv /dev/stdout > " + out +
                             " 2> " + err).c_str());
  ASSERT_TRUE(WIFEXITED(s));
  EXPECT_EQ(WEXITSTATUS(s), 2);
  EXPECT_NE(dtes::io::read_file(err).find("/dev/stdout (--csv): is the file standard output goes to"), std::string::npos)
      << dtes::io::read_file(err);
  EXPECT_EQ(dtes::io::read_file(out), "");
}
