// Date axes (issue #25 item 1): a decay figure dated in decimal years must be labelled with calendar dates, month
// ticks under two years and years above, never with decimal years rounded to "2027 2027 2027 2028", and never with
// labels run together.
#include <gtest/gtest.h>

#include <set>

#include "dtes/mission_common.hpp"
#include "dtes/report_svg.hpp"
#include "figure_geometry.hpp"
#include "svg_figure_check.hpp"

using dtes::report::date_ticks;

namespace {
// The figures' convention, computed independently of the renderer: 1970 + days since the Unix epoch / 365.25.
double decimal_year(const std::string& iso) { return 1970.0 + *dtes::parse_utc(iso) / 86400.0 / 365.25; }

// The lifetime's decay-by-date figure from `from` to `to`: the centre of mass from 500 km to 120 km.
dtes::report::Figure decay_by_date(const std::string& from, const std::string& to) {
  dtes::report::Figure f;
  f.id = "decay_by_date";
  f.title = "Decay against the date";
  f.x_label = "date (UTC)";
  f.y_label = "altitude [km]";
  f.x_dates = true;
  f.series.push_back({"centre of mass", {decimal_year(from), decimal_year(to)}, {500, 120}, false});
  return f;
}
}  // namespace

TEST(DateAxis, AFiveMonthDecayIsLabelledByMonth) {
  // The CubeSat pair: epoch 2027-03-01, re-entry 2027-08-20.
  const auto t = date_ticks(decimal_year("2027-03-01"), decimal_year("2027-08-20"));
  ASSERT_EQ(t.size(), 6u);  // Mar … Aug, every month: the year on the first label only
  const char* want[] = {"Mar 2027", "Apr", "May", "Jun", "Jul", "Aug"};
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_EQ(t[i].label, want[i]);
  EXPECT_NEAR(t[5].x, decimal_year("2027-08-01"), 1e-12);  // on the month's first day, 00:00 UTC
  // The re-entry date lies after the last tick and before September: the curve visibly ends in August.
  EXPECT_LT(t.back().x, decimal_year("2027-08-20"));
  EXPECT_LT(decimal_year("2027-08-20"), decimal_year("2027-09-01"));
}

// The labels read as dates without ambiguity: each month label takes the year last written to its left, and the
// dates so read increase strictly (no "2027 2027 2028", no "May … May" without a year between).
TEST(DateAxis, LongerSpansStepMonthsThenYearsAndReadAsIncreasingDates) {
  struct Case { const char* from; const char* to; std::size_t n; const char* first; };
  const Case cases[] = {
      {"2027-01-15", "2028-06-30", 5, "Apr 2027"},  // 17.5 months: quarterly (every 2 months' labels would touch)
      {"1997-01-01", "1997-12-10", 6, "Jan 1997"},  // the baseline's decay: every 2 months (monthly would touch)
      {"2026-05-01", "2028-11-01", 2, "2027"},      // 2.5 years: every year
      {"1997-01-01", "2024-09-08", 5, "2000"},      // 27.7 years: every 5 years (14 two-yearly ticks are too many)
      {"2026-05-01", "2136-01-01", 5, "2040"},      // 110 years: every 20 years
  };
  for (const auto& c : cases) {
    const auto t = date_ticks(decimal_year(c.from), decimal_year(c.to));
    ASSERT_EQ(t.size(), c.n) << c.from << " → " << c.to;
    EXPECT_EQ(t.front().label, c.first) << c.from;
    int year = 0, previous = -1;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const std::string& l = t[i].label;
      int month = 0;  // 1–12 for a month label, 0 for a year label
      static const char* names[] = {"Jan", "Feb", "Mar", "Apr", "May", "Jun", "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"};
      for (int m = 0; m < 12; ++m)
        if (l.rfind(names[m], 0) == 0) month = m + 1;
      if (month == 0) year = std::stoi(l);
      else if (l.size() > 3) year = std::stoi(l.substr(4));
      ASSERT_GT(year, 0) << "the first label must carry its year: " << l;
      const int date = year * 12 + std::max(month, 1);
      EXPECT_GT(date, previous) << c.from << ": " << l << " does not follow the label before it";
      previous = date;
      if (i) {
        EXPECT_GT(t[i].x, t[i - 1].x);
      }
      EXPECT_GE(t[i].x, decimal_year(c.from));
      EXPECT_LE(t[i].x, decimal_year(c.to));
    }
  }
}

// Drawn on a figure, neighbouring labels do not touch, measured with DejaVu Sans's advance widths (the figure
// checker's, not the renderer's own estimate): the baseline's 11-month decay read "Jan 1997Mar 1997May 1997".
TEST(DateAxis, DrawnLabelsStandApart) {
  for (const auto& [from, to] : {std::pair{"1997-01-01", "1997-12-10"}, std::pair{"2027-03-01", "2027-08-20"},
                                 std::pair{"2027-01-15", "2028-06-30"}, std::pair{"1997-01-01", "2069-03-01"}}) {
    dtes::report::Figure f = decay_by_date(from, to);
    f.series.push_back({"lower end", {decimal_year(from), decimal_year(to)}, {490, 110}, false});
    std::string svg;
    const auto g = dtes::report::figure_geometry(f, &svg);
    ASSERT_GE(g.x_date_ticks.size(), 2u) << from;
    EXPECT_EQ(dtes::test::figure_problems(dtes::test::parse_svg_figure(svg), from), std::vector<std::string>{});
  }
}

TEST(DateAxis, DegenerateOrAbsurdSpansGiveNoTicks) {
  EXPECT_TRUE(date_ticks(2027.5, 2027.5).empty());
  EXPECT_TRUE(date_ticks(2028, 2027).empty());
  EXPECT_TRUE(date_ticks(-1e300, 1e300).empty());
  EXPECT_TRUE(date_ticks(NAN, 2027).empty());
}

TEST(DateAxis, AFigureWithDatesDrawsTheCalendarTicksNotNumbers) {
  const dtes::report::Figure f = decay_by_date("2027-03-01", "2027-08-20");
  std::string svg;
  const auto g = dtes::report::figure_geometry(f, &svg);
  ASSERT_GE(g.x_date_ticks.size(), 5u);
  const auto texts = dtes::test::svg_texts(svg);
  auto drawn = [&](const std::string& s) { return std::find(texts.begin(), texts.end(), s) != texts.end(); };
  for (const auto& [x, label] : g.x_date_ticks) EXPECT_TRUE(drawn(label)) << label << " not drawn";
  // No numeric label of a decimal year on the x axis (PLplot's would read 2027.2, 2027.4 … or 2027, 2027 …).
  for (const auto& t : texts) EXPECT_EQ(t.rfind("2027", 0), std::string::npos) << "numeric year label " << t;
  EXPECT_TRUE(drawn("date (UTC)"));
}
