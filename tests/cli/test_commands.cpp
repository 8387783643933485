// Per-command argument parsing (CLI11): each command takes only its own options, an option it does not take is a
// usage error naming that option (exit code 2, nothing run or written), and every command has its own --help.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <algorithm>
#include <regex>
#include <set>
#include <sstream>

#include "dtes/cli/app.hpp"
#include "dtes/cli/registry.hpp"
#include "dtes/io.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kSource = DTES_SOURCE_DIR;
const std::string kBaseline = kSource + "/mission_configs/dtes_baseline.json";

struct Run {
  int code;
  std::string out, err;
};

Run dtes_run(std::vector<std::string> args) {
  std::ostringstream out, err;
  int code = dtes::cli::run_app(args, out, err);
  return {code, out.str(), err.str()};
}

void expect_usage_error(const Run& r, const std::string& needle) {
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << "stderr was: " << r.err;
  EXPECT_TRUE(r.out.empty()) << "stdout was: " << r.out;
}

const std::vector<std::string> kCommands = {"validate", "deploy",  "stability", "flight-band", "debris", "survive",
                                            "lifetime", "report", "sweep",     "merge"};

}  // namespace

TEST(CliCommands, SurviveRejectsCsvNamingTheOption) {
  // The issue's case: this used to exit 0 and write nothing.
  const fs::path csv = fs::temp_directory_path() / "dtes_cli_survive_x.csv";
  fs::remove(csv);
  auto r = dtes_run({"survive", kBaseline, "--csv", csv.string()});
  expect_usage_error(r, "--csv");
  EXPECT_NE(r.err.find("dtes survive"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(csv));
  expect_usage_error(dtes_run({"survive", kBaseline, "--flux-out", "d"}), "--flux-out");
}

TEST(CliCommands, EachCommandRejectsAnOptionItDoesNotTake) {
  // One option per command that another command takes, and a made-up one.
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"validate", kBaseline, "--json"}, "--json"},
      {{"deploy", kBaseline, "--flux-out", "d"}, "--flux-out d"},
      {{"stability", kBaseline, "--csv", "x.csv"}, "--csv x.csv"},
      {{"debris", kBaseline, "--csv", "x.csv"}, "--csv x.csv"},
      {{"lifetime", kBaseline, "--out", "d"}, "--out d"},
      {{"report", kBaseline, "--vary", "/tether/knots=1:2:2"}, "--vary"},
      {{"sweep", kBaseline, "--only", "debris"}, "--only debris"},
      {{"merge", "out.csv", "a.csv", "--set", "/name=x"}, "--set"},
      {{"deploy", kBaseline, "--frobnicate"}, "--frobnicate"}};
  for (const auto& [args, named] : cases) {
    SCOPED_TRACE(args[0] + " " + named);
    expect_usage_error(dtes_run(args), "this command takes: " + named);
  }
}

TEST(CliCommands, MissingAndExtraArguments) {
  expect_usage_error(dtes_run({"deploy"}), "MISSION");
  expect_usage_error(dtes_run({"validate", kBaseline, kBaseline}), kBaseline);
  expect_usage_error(dtes_run({"merge", "out.csv"}), "SHARD");
  expect_usage_error(dtes_run({"deploy", kBaseline, "--csv"}), "--csv");
  expect_usage_error(dtes_run({"lifetime", kBaseline, "--threads", "0"}), "--threads 0: expected an integer in [1, 1024]");
}

TEST(CliCommands, UnknownCommand) {
  expect_usage_error(dtes_run({"frobnicate", kBaseline}), "unknown command \"frobnicate\"");
  expect_usage_error(dtes_run({}), "no command given");
  expect_usage_error(dtes_run({"--json", "deploy", kBaseline}), "expected a command first");
}

TEST(CliCommands, EachCommandHasItsOwnHelp) {
  std::vector<std::string> texts;
  for (const auto& c : kCommands) {
    auto r = dtes_run({c, "--help"});
    ASSERT_EQ(r.code, 0) << c << ": " << r.err;
    EXPECT_NE(r.out.find("dtes " + c), std::string::npos) << r.out;
    EXPECT_EQ(dtes_run({"help", c}).out, r.out);
    for (const auto& other : texts) EXPECT_NE(other, r.out) << c;
    texts.push_back(r.out);
  }
  const auto deploy = dtes_run({"deploy", "--help"}).out, survive = dtes_run({"survive", "--help"}).out;
  EXPECT_NE(deploy.find("--csv"), std::string::npos);
  EXPECT_EQ(survive.find("--csv"), std::string::npos);
  EXPECT_NE(dtes_run({"debris", kBaseline, "--help"}).out.find("--flux-out"), std::string::npos);
  // sweep's help spells out the three --vary forms.
  const auto sweep = dtes_run({"sweep", "--help"}).out;
  for (const char* form : {"PTR=FROM:TO:N", "PTR=log:FROM:TO:N", "PTR=[a,b,c]"})
    EXPECT_NE(sweep.find(form), std::string::npos) << form;
  // The top-level usage is not any command's help.
  EXPECT_EQ(std::find(texts.begin(), texts.end(), dtes_run({"--help"}).out), texts.end());
}

TEST(CliCommands, RegistryNamesEveryAnalysisOnce) {
  const auto& all = dtes::cli::analysis_registry();
  ASSERT_EQ(all.size(), 6u);
  for (const auto& d : all) {
    EXPECT_EQ(dtes::cli::descriptor_by_name(d.name), &d);
    EXPECT_EQ(&dtes::cli::descriptor(d.id), &d);
    EXPECT_EQ(d.section.rfind('/', 0), 0u) << d.section;
    // Every analysis has a command whose help exists.
    EXPECT_EQ(dtes_run({d.command, "--help"}).code, 0) << d.command;
  }
  EXPECT_EQ(dtes::cli::analysis_names(), "deployment, stability, flight_band, debris, survivability or lifetime");
}

namespace {
// The README's shell lines that run build/dtes (after "parallel ..." too), as argument lists.
std::vector<std::vector<std::string>> readme_command_lines(const std::string& readme) {
  std::vector<std::vector<std::string>> out;
  std::istringstream in(readme);
  std::string line, joined;
  bool in_sh = false;
  while (std::getline(in, line)) {
    if (line.rfind("```", 0) == 0) { in_sh = line == "```sh"; continue; }
    if (!in_sh) continue;
    joined += line;
    if (!joined.empty() && joined.back() == '\\') { joined.pop_back(); continue; }
    std::string cmd;
    std::swap(cmd, joined);
    if (auto hash = cmd.find(" #"); hash != std::string::npos) cmd.erase(hash);
    if (auto tail = cmd.find(" :::"); tail != std::string::npos) cmd.erase(tail);  // GNU parallel's arguments
    const auto at = cmd.find("build/dtes ");
    if (at == std::string::npos || (at != 0 && cmd.rfind("parallel", 0) != 0)) continue;
    std::istringstream words(cmd.substr(at + 11));
    std::vector<std::string> args;
    for (std::string w; words >> w;) args.push_back(w);
    out.push_back(args);
  }
  return out;
}
}  // namespace

TEST(CliCommands, EveryReadmeCommandLineParses) {
  const std::string readme = dtes::io::read_file(kSource + "/README.md");
  const auto lines = readme_command_lines(readme);
  EXPECT_GE(lines.size(), 12u);
  for (const auto& args : lines) {
    std::string text;
    for (const auto& a : args) text += a + " ";
    std::ostringstream err;
    EXPECT_EQ(dtes::cli::check_command_line(args, err), 0) << text << "\n" << err.str();
  }
  // The synopsis block of "Using the CLI": each command's options are in that command's help.
  const auto start = readme.find("## Using the CLI");
  ASSERT_NE(start, std::string::npos);
  std::istringstream block(readme.substr(start, readme.find("exit codes:", start) - start));
  std::set<std::string> seen;
  const std::regex option("--[a-z-]+");
  for (std::string line; std::getline(block, line);) {
    if (line.rfind("dtes ", 0) != 0) continue;
    std::istringstream w(line.substr(5));
    std::string command;
    w >> command;
    seen.insert(command);
    const std::string help = dtes_run({command, "--help"}).out;
    for (std::sregex_iterator it(line.begin(), line.end(), option), end; it != end; ++it)
      EXPECT_NE(help.find(it->str()), std::string::npos) << command << " --help lacks " << it->str();
    // And the synopsis with a concrete mission parses.
    std::ostringstream err;
    const std::vector<std::string> minimal =
        command == "merge" ? std::vector<std::string>{command, "out.csv", "a.csv"}
        : command == "sweep" ? std::vector<std::string>{command, kBaseline, "--vary", "/tether/knots=1:2:2"}
                             : std::vector<std::string>{command, kBaseline};
    EXPECT_EQ(dtes::cli::check_command_line(minimal, err), 0) << line << "\n" << err.str();
  }
  std::set<std::string> want(kCommands.begin(), kCommands.end());
  want.insert("density");  // no MISSION.json: its own parser (density_command.cpp, tests/cli/test_density.cpp)
  want.insert("optimize");  // an optimization file, its own parser (optimize_command.cpp, tests/optimize)
  EXPECT_EQ(seen, want);
}

TEST(CliCommands, ThreadsStillWorks) {
  // Rows come in grid order whatever the thread count: one and two threads write the same CSV.
  auto sweep = [](const char* threads) {
    return dtes_run({"sweep", kBaseline, "--vary", "/tether/knots=1000:41000:3", "--analyses", "survivability", "--set",
                     "/survivability/monte_carlo/trials=2000", "--threads", threads, "--quiet"});
  };
  const auto one = sweep("1"), two = sweep("2");
  ASSERT_EQ(one.code, 0) << one.err;
  ASSERT_EQ(two.code, 0) << two.err;
  EXPECT_EQ(one.out, two.out);
  EXPECT_EQ(std::count(one.out.begin(), one.out.end(), '\n'), 7);  // fingerprint, vary, header, three points, end
  // The count travels in the run context, not through the process environment (issue #10: no hidden globals).
  EXPECT_EQ(std::getenv("DTES_THREADS"), nullptr);
}

// validate computes nothing, yet took --threads N and did nothing with it (this file pinned that it was accepted): now
// refused as any option the command does not take, a usage error.
TEST(CliCommands, ValidateTakesNoThreads) {
  const auto r = dtes_run({"validate", kBaseline, "--threads", "1", "--quiet"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err, "dtes validate: not an argument this command takes: --threads 1\n(run dtes validate --help for its "
                   "options)\n");
  EXPECT_EQ(dtes_run({"validate", "--help"}).out.find("--threads"), std::string::npos);
  EXPECT_EQ(dtes_run({"validate", kBaseline, "--quiet"}).code, 0);
}

// Stability maps asked for on a mission with no /deployment/stability section (so validation had not checked the
// law's kind for them) and a closed-loop law: refused mid-run as "/deployment/law/kind: ..." with no mission file
// named (an adversarial pass). Now said with the file, as validation says it, for the command and the report alike.
TEST(CliCommands, StabilityOfAClosedLoopLawNamesTheMissionFile) {
  const std::string seds2 = kSource + "/mission_configs/seds2.json";
  const fs::path out = fs::temp_directory_path() / ("dtes_stability_closed_loop_" + std::to_string(::getpid()));
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"stability", seds2},
        std::vector<std::string>{"report", seds2, "--only", "stability", "--out", out.string(), "--quiet"}}) {
    const auto r = dtes_run(args);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("seds2.json: /deployment/law/kind: the stability maps (/deployment/stability) vary the exit "
                         "velocity and brake length of a \"constant_then_brake\" law, this mission has \"a "
                         "closed-loop law\""), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(out));
}

// A bad --only or --analyses list was said without its option ("dtes: unknown analysis \" survivability\" ...");
// the message now starts with the option, as every other usage error does.
TEST(CliCommands, AnUnknownOrRepeatedAnalysisNamesItsOption) {
  expect_usage_error(dtes_run({"report", kBaseline, "--only", "debris, survivability"}),
                     "--only: unknown analysis \" survivability\" (expected deployment");
  expect_usage_error(dtes_run({"report", kBaseline, "--only", "debris,debris"}),
                     "--only: analysis \"debris\" is named twice in \"debris,debris\"");
  expect_usage_error(dtes_run({"sweep", kBaseline, "--vary", "/tether/knots=[1,2]", "--analyses", "debri"}),
                     "--analyses: unknown analysis \"debri\"");
}
