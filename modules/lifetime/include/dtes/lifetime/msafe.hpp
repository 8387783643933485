#pragma once
// NASA MSFC's monthly solar-activity forecast tables ("MSAFE", the layout Orekit's
// MarshallSolarActivityFutureEstimation and GMAT read; MODEL.md §15): a title block, then one row per month,
//   decimal-year  MON  F10.7(95 %)  F10.7(50 %)  F10.7(5 %)  Ap(95 %)  Ap(50 %)  Ap(5 %)
// e.g. "2026.9170   DEC   135.1 117.3 105.8 21.7 15.7 11.7" — 13-month smoothed values. Rows may come unsorted
// (the decimal year orders them). No MSAFE file ships with DTES: the current one is published monthly by NASA MSFC
// (modules/lifetime/README.md says where).
#include <string>
#include <vector>

namespace dtes::lifetime {

// z of the 5 % and 95 % columns: Φ⁻¹(0.95) (the standard normal quantile).
inline constexpr double kMsafeZ95 = 1.6448536269514722;

struct MsafeTable {
  std::string file;
  struct Row {
    long long day = 0;           // days since 1970 of the 1st of the month
    std::string month;           // YYYY-MM
    std::size_t line = 0;        // in the file
    double f107_sfu[3] = {};     // 95 %, 50 %, 5 %
    double ap[3] = {};           // 95 %, 50 %, 5 %
  };
  std::vector<Row> rows;         // sorted by date, one per month, consecutive
  // F10.7 and Ap on a day inside [first month, last month], linear in time between the months' 1st days, at the
  // quantile position z: the 50 % column at z = 0, the 95 % / 5 % columns at z = ±kMsafeZ95, between and beyond
  // them linear in z on each side (a two-piece normal through the three quantiles). false outside the table.
  bool at(long long day_since_1970, double z, double& f107_sfu, double& ap) const;
  long long first_day() const { return rows.front().day; }
  long long last_day() const { return rows.back().day; }
};

// InputError "FILE:LINE: ..." on a malformed row (field count, number, month name not matching the decimal year,
// percentiles out of order F10.7(95) ≥ F10.7(50) ≥ F10.7(5), a repeated or missing month), or a file with no rows.
MsafeTable parse_msafe(const std::string& text, const std::string& file_name);

}  // namespace dtes::lifetime
