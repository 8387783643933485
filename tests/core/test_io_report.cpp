// The report writer through io::StagedDirectory, exactly as the CLI is to use it (issue #14): a report is replaced
// as a unit, `--only` leaves no stale figure, and `sweep --report R --out BAD` writes nothing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dtes/error.hpp"
#include "dtes/io.hpp"
#include "scratch_dir.hpp"
#include "dtes/report.hpp"
#include "dtes/report_svg.hpp"  // write_report(doc, dir, stem): the PLplot renderer moved to dtes::render

namespace fs = std::filesystem;
using dtes::test::names_in;
using dtes::test::scratch_dir;
using namespace dtes;

namespace {

const std::vector<std::string> kReportExtensions = {".md", ".txt", ".html", ".json", ".svg", ".csv"};

report::Document with_figures(const std::vector<std::string>& ids) {
  report::Document d;
  d.title = "T";
  auto& s = d.add_section("S");
  for (const auto& id : ids)
    s.figure(report::Figure{id, id, "x [s]", "y [N]", {report::Series{"one", {1, 2, 3}, {1, 4, 9}}}, false, false,
                            false, "", {}});
  return d;
}

// The CLI's report step: stage, write, (prepare the CSV), commit.
void write_report_and_csv(const report::Document& doc, const fs::path& dir, const std::optional<fs::path>& csv) {
  io::StagedDirectory stage(dir, kReportExtensions);
  report::write_report(doc, stage.path(), "m");
  std::optional<io::PendingFile> csv_file;
  if (csv) csv_file.emplace(stage.staged(*csv), "point,x\n1,2\n");  // a bad --out throws here: nothing committed
  if (csv_file) csv_file->commit();  // inside the staging directory, or beside the report
  stage.commit();
}

}  // namespace

TEST(IoReport, OnlyIntoAnExistingReportLeavesNoStaleFigure) {
  const auto d = scratch_dir("io_report_only");
  write_report_and_csv(with_figures({"deployment_tension", "debris_flux"}), d / "R", d / "R" / "m.csv");
  EXPECT_EQ(names_in(d / "R" / "figures"), (std::vector<std::string>{"debris_flux.svg", "deployment_tension.svg"}));
  EXPECT_EQ(names_in(d / "R"), (std::vector<std::string>{"figures", "m.csv", "m.html", "m.json", "m.md", "m.txt"}));
  write_report_and_csv(with_figures({"debris_flux"}), d / "R", std::nullopt);
  EXPECT_EQ(names_in(d / "R" / "figures"), std::vector<std::string>{"debris_flux.svg"});
  EXPECT_EQ(names_in(d), std::vector<std::string>{"R"});
}

TEST(IoReport, SweepWithABadOutWritesNothing) {
  const auto d = scratch_dir("io_report_bad_out");
  write_report_and_csv(with_figures({"old"}), d / "R", std::nullopt);
  const std::string before = io::read_file(d / "R" / "m.md");
  EXPECT_THROW(write_report_and_csv(with_figures({"new"}), d / "R", d), InputError);  // --out is a directory
  io::write_file_atomic(d / "blocker", "");  // a file: blocker/t.csv cannot be written (a missing parent is made)
  EXPECT_THROW(write_report_and_csv(with_figures({"new"}), d / "R", d / "blocker" / "t.csv"), InputError);
  fs::remove(d / "blocker");
  EXPECT_EQ(io::read_file(d / "R" / "m.md"), before);
  EXPECT_EQ(names_in(d / "R" / "figures"), std::vector<std::string>{"old.svg"});
  EXPECT_EQ(names_in(d), std::vector<std::string>{"R"});
  EXPECT_THROW(write_report_and_csv(with_figures({"new"}), d / "fresh", d), InputError);
  EXPECT_EQ(names_in(d), std::vector<std::string>{"R"});  // a new report directory is not even created
}
