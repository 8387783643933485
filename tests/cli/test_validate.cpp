// `validate` and the loaders blame the right input (issue #14): duplicate JSON keys and number overflows with their
// line:column, a bad --set value on that --set, a trade file's bad entry on the trade file and its JSON path, a
// directory given as a mission said to be one.
#include <gtest/gtest.h>
#include <unistd.h>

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

fs::path temp_dir(const std::string& name) { return dtes::test::fresh_temp_dir("validate", name); }

void expect_input_error(const CliRun& r, const std::string& needle) {
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << "stderr was: " << r.err;
}

// The baseline with the first `from` replaced by `to`, in a directory of its own (its tables are absolute names
// or shipped ones: the copy validates as the original).
std::string variant(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = dtes::io::read_file(kBaseline);
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  const auto p = temp_dir(name) / "m.json";
  std::ofstream(p) << text;
  return p.string();
}

std::pair<std::size_t, std::size_t> line_col_of(const std::string& file, const std::string& needle, std::size_t nth) {
  const std::string text = dtes::io::read_file(file);
  std::size_t at = 0;
  for (std::size_t k = 0; k < nth; ++k) at = text.find(needle, k ? at + 1 : 0);
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < at; ++i) { if (text[i] == '\n') { ++line; col = 1; } else { ++col; } }
  return {line, col};
}

std::string fmt_line(const std::string& file, std::size_t line, std::size_t col) {
  return file + ":" + std::to_string(line) + ":" + std::to_string(col) + ": /tether/strands: duplicate key \"strands\"";
}

}  // namespace

TEST(Validate, DuplicateKeyIsAnErrorWithItsLineAndColumn) {
  // Today the second "strands" silently won. The error points at the second one.
  const auto m = variant("dup", "\"tether\": {", "\"tether\": {\"strands\": 1, \"strands\": 2, ");
  const auto [line, col] = line_col_of(m, "\"strands\"", 2);
  expect_input_error(dtes_run({"validate", m}), fmt_line(m, line, col));
}

TEST(Validate, NumberOverflowHasItsLineAndColumn) {
  const auto m = variant("overflow", "\"tether\": {", "\"tether\": {\"youngs_modulus_Pa\": 5e1001, ");
  const auto [line, col] = line_col_of(m, "5e1001", 1);
  expect_input_error(dtes_run({"validate", m}), m + ":" + std::to_string(line) + ":" + std::to_string(col) +
                                                    ": malformed JSON");
}

TEST(Validate, ABadSetValueIsBlamedOnTheSet) {
  const CliRun r = dtes_run({"validate", kBaseline, "--set", "/tether/diameter_m=-1"});
  expect_input_error(r, "--set /tether/diameter_m=-1: /tether/diameter_m:");
  EXPECT_EQ(r.err.find(kBaseline), std::string::npos) << "the mission file is not at fault: " << r.err;
  // A --set below an object blames the --set too; a field no --set wrote still names the file.
  expect_input_error(dtes_run({"validate", kBaseline, "--set", "/tether={\"diameter_m\": 1e-4}"}),
                     "--set /tether={\"diameter_m\": 1e-4}: /tether");
  const auto m = variant("not_set", "\"diameter_m\": 1.0e-4", "\"diameter_m\": -1");
  expect_input_error(dtes_run({"validate", m, "--set", "/tether/knots=10"}), m + ": /tether/diameter_m:");
}

// An object a --set creates on its way to its field (a mistyped sub-object) is that --set's: the error at it names
// the --set, not the file that does not have it; an error at a parent the file has stays the file's.
TEST(Validate, AnObjectASetCreatedIsBlamedOnTheSet) {
  const CliRun r = dtes_run({"validate", kBaseline, "--set", "/tether/nosuch/x=1"});
  expect_input_error(r, "--set /tether/nosuch/x=1: /tether/nosuch: unknown key");
  EXPECT_EQ(r.err.find(kBaseline), std::string::npos) << "the mission file has no /tether/nosuch: " << r.err;
  const auto m = variant("typo_in_file", "\"diameter_m\": 1.0e-4", "\"diameter_m\": 1.0e-4, \"typo\": {}");
  expect_input_error(dtes_run({"validate", m, "--set", "/tether/typo/x=1"}), m + ": /tether/typo: unknown key");
}

// A section a --set removed, asked for by --only (or its own command), was said missing from the mission file, which
// has it ("dtes_baseline.json: /lifetime: missing ..."). Blamed on the --set now, as a field a --set wrote is.
TEST(Validate, ASectionASetRemovedIsBlamedOnTheSet) {
  const fs::path out = temp_dir("removed_section") / "report";
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"report", kBaseline, "--only", "lifetime", "--set", "/lifetime=null", "--out",
                                 out.string(), "--quiet"},
        std::vector<std::string>{"lifetime", kBaseline, "--set", "/lifetime=null"}}) {
    const CliRun r = dtes_run(args);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_EQ(r.err, "dtes: error: --set /lifetime=null: /lifetime: missing (this analysis needs that section)\n");
  }
  EXPECT_FALSE(fs::exists(out));
  // A mission file without the section is still blamed itself, whatever else a --set changed.
  const std::string seds2 = std::string(DTES_SOURCE_DIR) + "/mission_configs/seds2.json";
  EXPECT_EQ(dtes_run({"lifetime", seds2, "--set", "/name=\"x\""}).err,
            "dtes: error: " + seds2 + ": /lifetime: missing (this analysis needs that section)\n");
}

TEST(Validate, ATradeFilesBadEntryNamesTheTradeFile) {
  const auto d = temp_dir("trade");
  fs::copy_file(kBaseline, d / "dtes_baseline.json");
  std::ofstream(d / "t.json") << R"({"schema": "dtes-sweep/1", "mission": "dtes_baseline.json",
    "vary": ["/tether/knots=[1000,2000]", "/tether/diameter_m=1:2"], "analyses": ["debris"]})";
  expect_input_error(dtes_run({"sweep", (d / "t.json").string(), "--quiet"}), (d / "t.json").string() + ": /vary/1:");
  std::ofstream(d / "s.json") << R"({"schema": "dtes-sweep/1", "mission": "dtes_baseline.json",
    "vary": ["/tether/knots=[1000,2000]"], "set": ["/nosuch/x=1"], "analyses": ["debris"]})";
  expect_input_error(dtes_run({"sweep", (d / "s.json").string(), "--quiet"}), (d / "s.json").string() + ": /set/0:");
  // A value the trade file's --set writes that the mission refuses (not a bad pointer): still the trade file's.
  std::ofstream(d / "v.json") << R"({"schema": "dtes-sweep/1", "mission": "dtes_baseline.json",
    "vary": ["/tether/knots=[1000,2000]"], "set": ["/bodies/sub/mass_kg=15", "/tether/diameter_m=-1"],
    "analyses": ["debris"]})";
  const CliRun v = dtes_run({"sweep", (d / "v.json").string(), "--quiet"});
  expect_input_error(v, (d / "v.json").string() + ": /set/1:");
  EXPECT_NE(v.err.find("/tether/diameter_m"), std::string::npos) << v.err;
  EXPECT_EQ(v.err.find("--set"), std::string::npos) << "no --set was given on the command line: " << v.err;
  // The same value on the command line is the command line's --set.
  std::ofstream(d / "w.json") << R"({"schema": "dtes-sweep/1", "mission": "dtes_baseline.json",
    "vary": ["/tether/knots=[1000,2000]"], "set": ["/bodies/sub/mass_kg=15"], "analyses": ["debris"]})";
  expect_input_error(dtes_run({"sweep", (d / "w.json").string(), "--quiet", "--set", "/tether/diameter_m=-1"}),
                     "--set /tether/diameter_m=-1: /tether/diameter_m:");
}

TEST(Validate, ADirectoryGivenAsAMissionSaysSo) {
  const auto d = temp_dir("dir");
  expect_input_error(dtes_run({"validate", d.string()}), "is a directory");
}

// A flight observation's precision that cannot be read (/deployment/observed, MODEL.md §6.1): exit 2 naming the
// JSON path, from `validate` and from `deploy`, which writes nothing.
TEST(Validate, FlightPrecisionErrorExits2) {
  const std::string yes2 = std::string(DTES_SOURCE_DIR) + "/mission_configs/yes2.json";
  expect_input_error(dtes_run({"validate", yes2, "--set",
                               "/deployment/observed/swing_deg={\"value\":10,\"upper_bound\":12}"}),
                     "/deployment/observed/swing_deg/upper_bound");
  const fs::path out = temp_dir("flight_precision") / "d.csv";
  expect_input_error(dtes_run({"deploy", yes2, "--csv", out.string(), "--set",
                               "/deployment/observed/final_length_m={\"value\":3400,\"tolerance\":-20}"}),
                     "/deployment/observed/final_length_m/tolerance");
  EXPECT_FALSE(fs::exists(out));
}

// A Monte Carlo of one trial or one case has no spread (the survivability table said "0 % ± 0 %", the lifetime's
// 5 / 50 / 95 % were one lifetime): refused at its path, as a dispersion of one sample is; 2 and 0 (off) still run.
TEST(Validate, AOneDrawMonteCarloIsRefused) {
  expect_input_error(dtes_run({"validate", kBaseline, "--set", "/survivability/monte_carlo/trials=1"}),
                     "/survivability/monte_carlo/trials: 1 trial has no spread (its standard error is 0");
  expect_input_error(dtes_run({"validate", kBaseline, "--set", "/lifetime/monte_carlo/cases=1"}),
                     "/lifetime/monte_carlo/cases: expected an integer in [2, 1000000], got 1");
  for (const char* ok : {"/survivability/monte_carlo/trials=0", "/survivability/monte_carlo/trials=2",
                         "/lifetime/monte_carlo/cases=2"})
    EXPECT_EQ(dtes_run({"validate", kBaseline, "--set", ok, "--quiet"}).code, 0) << ok;
}
