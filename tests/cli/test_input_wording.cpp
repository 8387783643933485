// The two wordings of a refused input (dtes/input_wording.hpp): the command line's options, byte for byte the
// messages the CLI always printed, and the Python module's arguments, which the extension switches its process to.
#include <gtest/gtest.h>

#include "dtes_test.hpp"

#include "dtes/cli/dispersion.hpp"
#include "dtes/cli/sweep.hpp"
#include "dtes/input_wording.hpp"
#include "dtes/json_reader.hpp"

using dtes::test::error_of;
namespace wording = dtes::wording;

namespace {
// The Python module's wording for one test, the command line's again after it (the process default).
struct PythonWording {
  PythonWording() { wording::set_caller(wording::Caller::python); }
  ~PythonWording() { wording::set_caller(wording::Caller::command_line); }
};

std::string set_error(const std::string& assignment) {
  nlohmann::json doc = nlohmann::json::parse(R"({"tether": {"diameter_m": 1e-4}, "l": [1]})");
  return error_of([&] { dtes::apply_override(doc, assignment); });
}
std::string axis_error(const std::string& spec) { return error_of([&] { (void)dtes::cli::parse_axis(spec); }); }
std::string sample_error(const std::string& spec) {
  return error_of([&] { (void)dtes::cli::parse_dispersed_input(spec); });
}
}  // namespace

TEST(InputWording, CommandLineNamesTheOptions) {
  ASSERT_FALSE(wording::python());
  EXPECT_EQ(set_error("tether=1"), "--set tether=1: expected /json/pointer=VALUE");
  EXPECT_EQ(set_error("/nosuch/x=1"), "--set /nosuch/x: the mission has no section /nosuch (--set fills in objects "
                                      "inside a section; add the section to the mission file)");
  EXPECT_EQ(set_error("/tether/nosuch=null"), "--set /tether/nosuch=null: the mission has no field /tether/nosuch to "
                                              "remove");
  EXPECT_EQ(axis_error("/t=1:2"), "--vary /t=1:2: expected FROM:TO:N");
  EXPECT_EQ(axis_error("/t=1:2:1"), "--vary /t=1:2:1: N = 1 gives FROM alone (TO would be dropped): write "
                                    "/pointer=FROM, or N ≥ 2");
  EXPECT_EQ(sample_error("/t=uniform:1"), "--sample /t=uniform:1: expected uniform:A:B");
  EXPECT_EQ(error_of([] { (void)dtes::cli::parse_design("sobol"); }),
            "--design sobol: expected mc (plain Monte Carlo) or lhs (Latin hypercube)");
  EXPECT_EQ(error_of([] { (void)dtes::cli::analyses_of_columns({"debris.cuts_per_day", "nosuch.x"}); })
                .rfind("--columns nosuch.x: not a result column", 0),
            0u);
}

TEST(InputWording, PythonNamesTheArguments) {
  const PythonWording python;
  EXPECT_EQ(set_error("tether=1"), "set[\"tether\"] = 1: expected a JSON pointer as the key (\"/section/field\", e.g. "
                                   "\"/tether/diameter_m\")");
  EXPECT_EQ(set_error("/nosuch/x=1"), "set[\"/nosuch/x\"]: the mission has no section /nosuch (set fills in objects "
                                      "inside a section; add the section to the mission file)");
  EXPECT_EQ(set_error("/tether/nosuch=null"), "set[\"/tether/nosuch\"] = None: the mission has no field "
                                              "/tether/nosuch to remove");
  EXPECT_EQ(set_error("/l/3=true"), "set[\"/l/3\"]: \"3\" is not an index of the 1-element array /l");
  EXPECT_EQ(axis_error("/t=1:2"), "vary[\"/t\"] = \"1:2\": expected FROM:TO:N");
  EXPECT_EQ(axis_error("/t=[1,1]"), "vary[\"/t\"]: 1 is listed twice (each value is one point of the axis)");
  EXPECT_EQ(axis_error("/t=1:2:1"), "vary[\"/t\"] = \"1:2:1\": N = 1 gives FROM alone (TO would be dropped): write "
                                    "[FROM], or N ≥ 2");
  EXPECT_EQ(sample_error("/t=uniform:1"), "sample[\"/t\"] = \"uniform:1\": expected uniform:A:B");
  EXPECT_EQ(error_of([] { (void)dtes::cli::parse_design("sobol"); }),
            "design \"sobol\": expected \"mc\" (plain Monte Carlo) or \"lhs\" (Latin hypercube)");
  EXPECT_EQ(error_of([] { (void)dtes::cli::analyses_of_columns({"debris.cuts_per_day", "nosuch.x"}); })
                .rfind("columns[1] \"nosuch.x\": not a result column", 0),
            0u);
  // The subject is the error's source, so a caller that blames a file's entry can drop it (wording::in_file_entry).
  try {
    (void)dtes::cli::parse_dispersed_input("/t=gamma:1");
    FAIL();
  } catch (const dtes::InputError& e) {
    EXPECT_EQ(e.source(), "sample[\"/t\"] = \"gamma:1\"");
    EXPECT_EQ(wording::in_file_entry(e), "unknown distribution \"gamma\" (expected normal, lognormal, uniform, "
                                         "triangular or choice)");
  }
}
