// Issue #28 items 7-9: the sweep's rows streamed through a spool (byte for byte to_csv's), the dispersion summary
// built a grid point at a time in bounded memory, and the refusal of a sweep the machine cannot finish.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "dtes/cli/dispersion.hpp"
#include "dtes/cli/sweep.hpp"
#include "dtes/error.hpp"
#include "dtes/progress.hpp"
#include "sweep_grid.hpp"
#include "sweep_stream.hpp"

namespace {

using dtes::cli::SweepRow;
using dtes::cli::SweepTable;

TEST(Streaming, SpoolWritesToCsvsBytesWithTheSameColumnUnion) {
  // Rows whose columns differ (a column first met in row 1, a row without one, a column given twice in a row: its
  // first cell counts) and a cell that needs quoting.
  const std::vector<SweepRow> rows = {{{"point", "0"}, {"a", "1"}},
                                      {{"point", "1"}, {"b", "2"}, {"a", "3"}},
                                      {{"point", "2"}, {"a", "4"}, {"a", "9"}, {"c", "x,y"}}};
  dtes::cli::detail::SweepSpool spool({"point"});
  for (const auto& r : rows) spool.add(r);
  SweepTable expected = dtes::cli::detail::assemble(rows, {"point"});
  expected.fingerprint = "0123456789abcdef";
  expected.grid_points = 3;
  expected.vary = {"/x=1,2,3"};
  SweepTable header = expected;
  header.columns.clear();
  header.rows.clear();
  std::string streamed;
  spool.write_csv(header, [&](std::string_view chunk) { streamed += chunk; });
  EXPECT_EQ(streamed, dtes::cli::to_csv(expected));
  EXPECT_EQ(spool.columns(), (std::vector<std::string>{"point", "a", "b", "c"}));
  // Read back, it is the same table (the merge's reader accepts it: checksum and all, once the cell is a number).
  EXPECT_EQ(spool.table(header).rows, expected.rows);
}

TEST(Streaming, SummaryBeyondTheExactRowsKeepsEverySampleInItsMomentsAndCounts) {
  // x_j = j for j = 0..N-1, N = 1.5 × 10^5 > kSummaryExactRows; r = x² (monotone in x: ρ = 1); success on even j.
  const std::size_t n = dtes::cli::kSummaryExactRows * 3 / 2;
  SweepTable t;
  t.samples = n;
  t.sample = {"/x=uniform:0:1"};
  t.design = "mc";
  t.success = "none";
  t.columns = {"point", "sample", "/x", "r", "success.all"};
  t.rows.reserve(n);
  for (std::size_t j = 0; j < n; ++j) {
    const double x = static_cast<double>(j);
    t.rows.push_back({std::to_string(j), std::to_string(j), fmt::format("{}", x), fmt::format("{}", x * x),
                      j % 2 == 0 ? "1" : "0"});
  }
  const auto s = dtes::cli::dispersion_summary(t);
  const auto& g = s["groups"][0];
  const auto& x = g["columns"]["/x"];
  const double N = static_cast<double>(n);
  EXPECT_EQ(x["n"].get<std::size_t>(), n);
  EXPECT_DOUBLE_EQ(x["mean"].get<double>(), (N - 1) / 2);                   // of all N
  EXPECT_NEAR(x["sd"].get<double>(), std::sqrt(N * (N + 1) / 12), 1e-9 * N);  // sd of 0..N-1
  EXPECT_EQ(x["max"].get<double>(), N - 1);
  EXPECT_EQ(x["quantile_rows"].get<std::size_t>(), dtes::cli::kSummaryExactRows);
  // The median of the first 10^5 samples (0..99999), not of all: the stated subsample.
  EXPECT_DOUBLE_EQ(x["q50"]["value"].get<double>(), (dtes::cli::kSummaryExactRows - 1) / 2.0);
  EXPECT_NEAR(g["sensitivity"]["r"]["/x"].get<double>(), 1.0, 1e-12);
  EXPECT_EQ(g["success"]["success.all"]["successes"].get<std::size_t>(), n / 2);
  EXPECT_EQ(g["success"]["success.all"]["n"].get<std::size_t>(), n);
  EXPECT_TRUE(s["methods"].contains("large_samples"));
}

TEST(Streaming, RunTimeRefusalStatesTheEstimateAndTheLimit) {
  // 10^7 samples at 50 ms over 2 threads: 2.5 × 10^5 s = 2 d 21 h, beyond a day.
  try {
    dtes::refuse_beyond_run_time("sweep", 1e7, 0.05, 2, dtes::kDefaultRunLimit_s, "lift it with --max-hours H");
    FAIL() << "not refused";
  } catch (const dtes::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("1e+07 × 50 ms over 2 threads ≈ 2 d 21 h"), std::string::npos) << m;
    EXPECT_NE(m.find("more than the 1 d 0 h limit; lift it with --max-hours H"), std::string::npos) << m;
  }
  EXPECT_NO_THROW(dtes::refuse_beyond_run_time("sweep", 1e5, 0.05, 2, dtes::kDefaultRunLimit_s, ""));  // 42 min
  EXPECT_NO_THROW(dtes::refuse_beyond_run_time("sweep", 1e12, 1.0, 1, 0, ""));                       // no limit
}

TEST(Streaming, SweepBeyondItsTimeLimitIsRefusedBeforeTheOtherPoints) {
  const dtes::test::CliRun r = dtes::test::dtes_run(
      {"sweep", std::string(DTES_SOURCE_DIR) + "/mission_configs/dtes_baseline.json", "--vary",
       "/tether/knots=1000:2000:3", "--analyses", "survivability", "--max-hours", "1e-12"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("sweep: 3 points, the first took"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--max-hours"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());  // nothing written
}

}  // namespace
