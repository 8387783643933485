// Issue #15: what a design review needs from a report. Legends never on the data (here for the mission written from
// scratch, every figure of its report; test_reports.cpp checks every figure it regenerates of the committed
// reports); a mission written from scratch carries no paper text and has its Warnings; the HTML report is
// self-contained.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "dtes/cli/mission.hpp"
#include "dtes/error.hpp"
#include "dtes/io.hpp"
#include "dtes/report_svg.hpp"
#include "figure_geometry.hpp"

namespace fs = std::filesystem;
using dtes::report::Box;
using dtes::report::Figure;

namespace {

const fs::path kSource = DTES_SOURCE_DIR;

void expect_legend_clear(const Figure& f, const std::string& where) {
  for (const auto& p : dtes::test::legend_problems(f, where)) ADD_FAILURE() << p;
}

}  // namespace

TEST(ReportContent, MissionWrittenFromScratchHasNoPaperTextAndItsWarnings) {
  auto m = dtes::cli::load_mission((kSource / "mission_configs" / "two_cubesats.json").string(), {});
  EXPECT_FALSE(m.common.is_paper_case());
  const auto doc = dtes::cli::mission_report(m, dtes::cli::run_analyses(m, dtes::cli::available_analyses(m)));
  const std::string md = dtes::report::to_markdown(doc);
  for (const char* paper_text : {"AAS 97-406", "700 km", "reconstruction", "Fig. 6", "Fig. 7", "450 d",
                                 "paper values", "38 998", "Table 3 rows"})
    EXPECT_EQ(md.find(paper_text), std::string::npos) << "paper text in a mission of its own: " << paper_text;
  // Kessler is asked for 2027, decades past its growth fit: warned about at the top, and in the JSON.
  ASSERT_FALSE(doc.warnings.empty());
  EXPECT_LT(md.find("## Warnings"), md.find("## Mission summary"));
  const bool kessler = std::any_of(doc.warnings.begin(), doc.warnings.end(),
                                   [](const auto& w) { return w.code == "debris_model_outside_fit"; });
  EXPECT_TRUE(kessler);
  const auto j = dtes::cli::results_json(m, dtes::cli::run_analyses(m, {dtes::cli::Analysis::debris}));
  ASSERT_TRUE(j.contains("warnings"));
  EXPECT_EQ(j["warnings"][0]["path"], "/debris/flux");
  for (const auto& sec : doc.sections)
    for (const auto& b : sec.blocks)
      if (auto* f = std::get_if<Figure>(&b)) expect_legend_clear(*f, "two_cubesats " + f->id);
}

TEST(ReportContent, KnotsOnASingleStrandAndADebrisAltitudeElsewhereAreWarned) {
  auto m = dtes::cli::load_mission((kSource / "mission_configs" / "two_cubesats.json").string(),
                                   {"/tether/knots=100", "/debris/altitude_km=800"});
  const auto w = dtes::cli::mission_warnings(m, dtes::cli::run_analyses(m, {dtes::cli::Analysis::debris}));
  auto has = [&](const std::string& code, const std::string& path) {
    return std::any_of(w.begin(), w.end(), [&](const auto& x) { return x.code == code && x.path == path; });
  };
  EXPECT_TRUE(has("knots_on_single_strand", "/tether/knots"));
  EXPECT_TRUE(has("debris_altitude_differs", "/debris/altitude_km"));
}

TEST(ReportContent, ReferenceCaseIsThePapersOrAnError) {
  auto m = dtes::cli::load_mission((kSource / "mission_configs" / "dtes_baseline.json").string(), {});
  EXPECT_TRUE(m.common.is_paper_case());
  try {
    dtes::cli::load_mission((kSource / "mission_configs" / "dtes_baseline.json").string(),
                            {"/reference_case=\"my paper\""});
    FAIL() << "an unknown reference case was accepted";
  } catch (const dtes::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/reference_case"), std::string::npos) << e.what();
  }
}

TEST(ReportContent, HtmlReportInlinesEveryFigure) {
  auto m = dtes::cli::load_mission((kSource / "mission_configs" / "two_cubesats.json").string(), {});
  const fs::path dir = fs::temp_directory_path() / ("dtes_html_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const auto doc = dtes::cli::mission_report(m, dtes::cli::run_analyses(m, {dtes::cli::Analysis::deployment,
                                                                            dtes::cli::Analysis::debris}));
  dtes::report::write_report(doc, dir, "two");
  const std::string html = dtes::io::read_file(dir / "two.html");
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir / "figures")) {
    ++n;
    EXPECT_NE(html.find("<figure id=\"fig-" + e.path().stem().string() + "\">\n<svg"), std::string::npos)
        << e.path().stem();
  }
  EXPECT_GT(n, 3);
  EXPECT_EQ(html.find("<img"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  fs::remove_all(dir);
}

// A verdict whose limit lies inside its percentile's 95 % interval is warned about and its matrix row says so; the
// warning names the field that sets the draws (MODEL.md §15). And slack too shallow to resolve is warned about with
// the tolerance's path (MODEL.md §6.1): the two CubeSats at the default 1e-8 chatter at the start.
TEST(ReportContent, UnsettledVerdictsAndUnresolvedSlackAreWarned) {
  auto m = dtes::cli::load_mission((kSource / "mission_configs" / "two_cubesats.json").string(),
                                   {"/deployment/relative_tolerance=1e-8", "/deployment/absolute_tolerance=1e-8"});
  const auto r = dtes::cli::run_analyses(m, {dtes::cli::Analysis::deployment, dtes::cli::Analysis::survivability,
                                             dtes::cli::Analysis::debris, dtes::cli::Analysis::lifetime});
  const auto w = dtes::cli::mission_warnings(m, r);
  auto count = [&](const std::string& code, const std::string& path) {
    return std::count_if(w.begin(), w.end(), [&](const auto& x) { return x.code == code && x.path == path; });
  };
  EXPECT_EQ(count("slack_unresolved", "/deployment/relative_tolerance"), 1);
  ASSERT_TRUE(r.deployment.has_value());
  EXPECT_EQ(r.deployment->slack_events, 0);
  ASSERT_TRUE(r.lifetime.has_value());
  int unsettled = 0, with_interval = 0;
  auto check = [&](const dtes::lifetime::ComplianceEntry& e) {
    if (std::isnan(e.interval_low_years)) return;
    ++with_interval;
    EXPECT_EQ(e.settled(), !(e.interval_low_years <= e.limit_years && e.limit_years <= e.interval_high_years));
    unsettled += !e.settled();
  };
  for (const auto& e : r.lifetime->compliance) check(e);
  for (const auto& b : r.lifetime->severed.bodies)
    for (const auto& e : b.compliance) check(e);
  EXPECT_EQ(with_interval, 6) << "intact and both pieces, two rules each";
  EXPECT_GT(unsettled, 0) << "two_cubesats' pieces pass the 5-year rule by less than their intervals' width";
  int straddling = 0;  // disposal probabilities whose Wilson interval straddles 0.9 (here the 5-year one)
  for (const auto& d : r.lifetime->severed.reliability) straddling += d.ci_low < 0.9 && d.ci_high > 0.9;
  EXPECT_EQ(straddling, 1) << "two_cubesats: 0.929 (0.885–0.957) against the 5-year limit";
  // two_cubesats' epoch lies in the space-weather file: the verdicts stand on the forecast's 200 draws, which
  // /lifetime/compliance/cases sets; its own Monte Carlo's 100 cases (/lifetime/monte_carlo/cases) are not theirs
  // (the warnings and the rows named that field, and raising it changed nothing: an adversarial pass).
  EXPECT_EQ(count("verdict_unsettled", "/lifetime/compliance/cases"), unsettled + straddling);
  EXPECT_EQ(count("verdict_unsettled", "/lifetime/monte_carlo/cases"), 0);
  EXPECT_STREQ(dtes::lifetime::compliance_draws_field(*r.lifetime), "/lifetime/compliance/cases");
  const std::string note = std::string(dtes::lifetime::kUnsettledNote) + " (/lifetime/compliance/cases)";
  int noted = 0;
  for (const auto& row : r.lifetime->compliance_matrix) noted += row.basis.find(note) != std::string::npos;
  EXPECT_EQ(noted, 2 * unsettled) << "each unsettled verdict's rows: FCC/ESA share the 5-year, ISO/NASA the 25-year";
}

// Every committed report: each probability of successful disposal whose interval straddles 0.9 and each verdict not
// settled by its draws is a Warning (dtes_50km has both kinds), one per verdict (the matrix repeats a 5-year verdict
// for FCC and ESA and a 25-year one for ISO and NASA 4.6-1).
TEST(ReportContent, EveryCommittedUndecidedVerdictIsWarned) {
  int straddling_total = 0;
  for (const auto& dir : fs::directory_iterator(kSource / "reports")) {
    const fs::path md = dir.path() / (dir.path().filename().string() + ".md");
    if (!fs::exists(md)) continue;
    const std::string text = dtes::io::read_file(md);
    auto count = [&](const std::string& needle) {
      int n = 0;
      for (auto at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
      return n;
    };
    // Matrix rows whose interval straddles 0.9: a 5-year one is ESA's row alone, a 25-year one ISO's and NASA's.
    int straddling = 0, rows5 = 0, rows25 = 0;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
      if (line.find("the interval straddles 0.9: more draws to decide") == std::string::npos) continue;
      ++straddling;
      if (line.find("| 25-year limit") != std::string::npos) ++rows25;
      else if (line.find("| 5-year limit") != std::string::npos) ++rows5;
    }
    EXPECT_EQ(rows5 + rows25, straddling) << md;
    EXPECT_EQ(rows25 % 2, 0) << md;
    EXPECT_EQ(count("probability of successful disposal against the"), rows5 + rows25 / 2) << md;
    straddling_total += straddling;
    const int percentile_warnings = count("is not settled by the draws: the percentile's 95 % interval");
    const int noted_rows = count("the limit lies within the percentile's 95 % interval");
    // Each unsettled verdict: its matrix rows (two per rule) and its row of the verdicts table.
    EXPECT_EQ(noted_rows, 3 * percentile_warnings) << md;
  }
  EXPECT_GT(straddling_total, 0) << "dtes_50km's 25-year disposal probability (0.91, 0.862–0.942) straddles 0.9";
}
