// Calendar-date x axes (Figure::x_dates, issue #25 item 1): PLplot's numeric labels on decimal years read
// "2027 2027 2027 2028" on a six-month decay, so a date axis is drawn here with ticks on month or year starts.
#include <plplot.h>

#include <array>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "dtes/report_svg.hpp"
#include "plplot_page.hpp"

namespace dtes::report {

namespace {

constexpr double kDaysPerJulianYear = 365.25;
constexpr int kMaxLabels = 8;
constexpr std::array<const char*, 12> kMonth = {"Jan", "Feb", "Mar", "Apr", "May", "Jun",
                                                "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"};

// Decimal year (the figures' convention: 1970 + days since the Unix epoch / 365.25) of a month's first day.
double decimal_year_of(int year, int month) {
  using namespace std::chrono;
  const sys_days d = std::chrono::year{year} / std::chrono::month{static_cast<unsigned>(month)} / 1;
  return 1970.0 + static_cast<double>(d.time_since_epoch().count()) / kDaysPerJulianYear;
}

// Calendar year and month (1–12) containing the decimal year x.
std::pair<int, int> year_month_of(double x) {
  using namespace std::chrono;
  const auto days = static_cast<long long>(std::floor((x - 1970.0) * kDaysPerJulianYear));
  const year_month_day d{sys_days{std::chrono::days{days}}};
  return {static_cast<int>(d.year()), static_cast<int>(static_cast<unsigned>(d.month()))};
}

// Month starts every `step` months (counted from January, so a 3-month step lands on quarters) within [lo, hi],
// labelled concisely: "Mar 2027" on the first tick and on each January, "May" elsewhere (the year is the last one
// written to its left), so that monthly ticks fit where eight "Mon YYYY" did not.
std::vector<DateTick> month_ticks(double lo, double hi, int step) {
  std::vector<DateTick> out;
  auto [y, m] = year_month_of(lo);
  int index = y * 12 + (m - 1);
  index -= ((index % step) + step) % step;  // back to a multiple of the step
  for (;; index += step) {
    const int year = index / 12, month = index % 12 + 1;
    const double x = decimal_year_of(year, month);
    if (x > hi) break;
    if (x < lo) continue;
    std::string label = kMonth[month - 1];
    if (out.empty() || month == 1) label += " " + std::to_string(year);
    out.push_back({x, std::move(label)});
  }
  return out;
}

std::vector<DateTick> year_ticks(double lo, double hi, int step) {
  std::vector<DateTick> out;
  int y = year_month_of(lo).first;
  y -= ((y % step) + step) % step;
  for (;; y += step) {
    const double x = decimal_year_of(y, 1);
    if (x > hi) break;
    if (x >= lo) out.push_back({x, std::to_string(y)});
  }
  return out;
}

// Each pair of neighbouring labels, centred on its tick, leaves half an em between them on a frame `frame_width`
// page units wide, labels font_units high (text_width: the renderer's estimate, plplot_page.hpp).
bool labels_fit(const std::vector<DateTick>& t, double lo, double hi, double frame_width, double font_units) {
  if (static_cast<int>(t.size()) > kMaxLabels) return false;
  for (std::size_t i = 1; i < t.size(); ++i) {
    const double gap = (t[i].x - t[i - 1].x) / (hi - lo) * frame_width;
    const double need =
        0.5 * (detail::text_width(t[i - 1].label, font_units) + detail::text_width(t[i].label, font_units)) +
        0.5 * font_units;
    if (gap < need) return false;
  }
  return true;
}

}  // namespace

std::vector<DateTick> date_ticks(double lo, double hi, double frame_width, double font_units) {
  // Beyond ±100 000 years a calendar is meaningless (and the day count would overflow): no ticks.
  if (!(hi > lo) || !(lo > -1e5) || !(hi < 1e5)) return {};
  if (hi - lo < 2.0) {
    for (int step : {1, 2, 3, 6, 12}) {
      auto t = month_ticks(lo, hi, step);
      if (labels_fit(t, lo, hi, frame_width, font_units)) return t;
    }
  }
  for (int decade = 1;; decade *= 10)
    for (int k : {1, 2, 5}) {
      auto t = year_ticks(lo, hi, k * decade);
      if (labels_fit(t, lo, hi, frame_width, font_units)) return t;
    }
}

namespace detail {

// Draws the grid lines, the ticks on both frame edges and the labels below the frame for a date axis spanning the
// window [lo, hi] (PLplot world coordinates = decimal years) with y from ylo to yhi, on a frame `frame_width` page
// units wide, labels `font_units` high. Returns what it labelled.
std::vector<std::pair<double, std::string>> draw_date_axis(double lo, double hi, double ylo, double yhi,
                                                           double frame_width, double font_units) {
  std::vector<std::pair<double, std::string>> drawn;
  const double tick = 0.015 * (yhi - ylo);
  for (const auto& t : date_ticks(lo, hi, frame_width, font_units)) {
    plcol0(10);
    plwidth(0.5);
    pljoin(t.x, ylo, t.x, yhi);
    plcol0(1);
    plwidth(1.0);
    pljoin(t.x, ylo, t.x, ylo + tick);
    pljoin(t.x, yhi, t.x, yhi - tick);
    plmtex("b", 1.6, (t.x - lo) / (hi - lo), 0.5, t.label.c_str());
    drawn.emplace_back(t.x, t.label);
  }
  return drawn;
}

}  // namespace detail

}  // namespace dtes::report
