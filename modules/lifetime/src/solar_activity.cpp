#include "dtes/lifetime/solar_activity.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "dtes/constants.hpp"
#include "dtes/error.hpp"
#include "dtes/io.hpp"
#include "space_weather_walk.hpp"

namespace dtes::lifetime {

std::string ConstantFlux::describe() const { return fmt::format("constant F10.7 = {:g} sfu", f_); }

double CycleFlux::f107_sfu(double t) const {
  const double phase = t / (c_.period_years * constants::seconds_per_year) + c_.start_phase;
  if (c_.record) return c_.record->f107_sfu(phase);
  return c_.min_sfu + (c_.max_sfu - c_.min_sfu) * 0.5 * (1 - std::cos(2 * constants::pi * phase));
}

std::string CycleFlux::describe() const {
  if (c_.record) return fmt::format("{}, start phase {:.3f}", c_.record->describe(), c_.start_phase);
  return fmt::format("sinusoidal {:g}-year solar cycle, F10.7 {:g}–{:g} sfu, start phase {:.3f}", c_.period_years,
                     c_.min_sfu, c_.max_sfu, c_.start_phase);
}

bool parse_date(const std::string& s, long long& days) {
  if (s.size() != 10 || s[4] != '-' || s[7] != '-') return false;
  for (int i : {0, 1, 2, 3, 5, 6, 8, 9})
    if (s[i] < '0' || s[i] > '9') return false;
  const int y = std::stoi(s.substr(0, 4));
  const unsigned m = static_cast<unsigned>(std::stoi(s.substr(5, 2))), d = static_cast<unsigned>(std::stoi(s.substr(8, 2)));
  // <chrono>'s civil calendar checks the date (month lengths, leap years) and counts the days from the Unix epoch.
  const std::chrono::year_month_day date{std::chrono::year{y}, std::chrono::month{m}, std::chrono::day{d}};
  if (!date.ok()) return false;
  days = std::chrono::sys_days{date}.time_since_epoch().count();
  return true;
}


FluxSeries parse_space_weather(const std::string& text, const std::string& file, const std::string& column,
                               const std::string& start_date) {
  FluxSeries s;
  s.file = file;
  s.column = column;
  s.start_date = start_date;
  long long start_day = 0;
  if (!parse_date(start_date, start_day))
    throw InputError(fmt::format("start date \"{}\": expected YYYY-MM-DD", start_date));

  const std::size_t lineno = walk_space_weather(
      text, file, {column}, [&](const auto& cells, const std::string& date, long long day, std::size_t line,
                                const auto& col) {
    const std::string& cell = cells[col[0]];
    if (cell.empty()) return;  // CelesTrak leaves some predicted fields blank
    double f;
    if (!io::parse_number(cell, f))
      throw_file_error(file, line, fmt::format("{}: expected a number, got \"{}\"", column, cell));
    if (!(f > 0)) throw_file_error(file, line, fmt::format("{}: F10.7 must be > 0, got {}", column, cell));
    if (s.time_s.empty()) s.first_date = date;
    s.last_date = date;
    s.time_s.push_back(static_cast<double>(day - start_day) * constants::seconds_per_day);
    s.f107_sfu.push_back(f);
  });
  if (s.time_s.size() < 2) throw_file_error(file, lineno, fmt::format("fewer than two rows with {}", column));
  if (s.time_s.front() > 0 || s.time_s.back() < 0)
    throw InputError(fmt::format("{}: start date {} is outside the file's dates {} to {}", file, start_date,
                                 s.first_date, s.last_date));
  return s;
}

double SeriesFlux::f107_sfu(double t) const {
  const auto& ts = s_->time_s;
  if (t > ts.back())
    throw InputError(fmt::format("{}: the decay outlives the space-weather data (last date {}, {:.0f} days after "
                                 "the start {}); give a longer file or use the solar cycle",
                                 s_->file, s_->last_date, ts.back() / constants::seconds_per_day, s_->start_date));
  auto it = std::upper_bound(ts.begin(), ts.end(), t);
  if (it == ts.begin()) return s_->f107_sfu.front();
  if (it == ts.end()) return s_->f107_sfu.back();
  const std::size_t i = static_cast<std::size_t>(it - ts.begin());
  const double w = (t - ts[i - 1]) / (ts[i] - ts[i - 1]);
  return (1 - w) * s_->f107_sfu[i - 1] + w * s_->f107_sfu[i];
}

double ForecastFlux::f107_sfu(double t) const {
  const double end = s_->time_s.back();
  if (t <= end) return series_.f107_sfu(t);
  // A cycle drawn at a random phase rarely starts at the file's last value: the step between them relaxes over the
  // 81-day averaging time of the F10.7 mean (e-folding), so the density stays continuous in time for the decay's
  // adaptive step.
  constexpr double kRelax_s = 81 * constants::seconds_per_day;
  const double step = s_->f107_sfu.back() - after_.f107_sfu(0);
  return after_.f107_sfu(t - end) + step * std::exp(-(t - end) / kRelax_s);
}

std::string ForecastFlux::describe() const {
  return fmt::format("{}; after {} the {}", series_.describe(), s_->last_date, after_.describe());
}

std::string SeriesFlux::describe() const {
  return fmt::format("F10.7 ({}) from {} ({} to {}), starting {}", s_->column, s_->file, s_->first_date,
                     s_->last_date, s_->start_date);
}

}  // namespace dtes::lifetime

namespace dtes::lifetime {

std::string format_date(long long days) {
  const std::chrono::year_month_day d{std::chrono::sys_days{std::chrono::days{days}}};
  return fmt::format("{:04d}-{:02d}-{:02d}", static_cast<int>(d.year()), static_cast<unsigned>(d.month()),
                     static_cast<unsigned>(d.day()));
}

int day_of_year(long long days) {
  const std::chrono::sys_days day{std::chrono::days{days}};
  const std::chrono::year_month_day d{day};
  return static_cast<int>((day - std::chrono::sys_days{d.year() / std::chrono::January / 1}).count()) + 1;
}

SpaceWeatherTable parse_space_weather_table(const std::string& text, const std::string& file) {
  SpaceWeatherTable t;
  t.file = file;
  const std::size_t lineno = walk_space_weather(
      text, file, {"F10.7_OBS", "F10.7_OBS_CENTER81", "AP_AVG"},
      [&](const auto& cells, const std::string& date, long long day, std::size_t line, const auto& col) {
    auto number = [&](std::size_t c, const char* name, double lo, double hi, double blank) {
      if (cells[c].empty()) {
        if (blank >= 0) return blank;
        throw_file_error(file, line, fmt::format("{}: expected a number, the cell is empty", name));
      }
      double v;
      if (!io::parse_number(cells[c], v) || !(v >= lo && v <= hi))
        throw_file_error(file, line, fmt::format("{}: expected a number in [{:g}, {:g}], got \"{}\"", name, lo, hi,
                                                   cells[c]));
      return v;
    };
    // F10.7 blank rows carry nothing NRLMSISE-00 can use: skip them, as parse_space_weather does.
    if (cells[col[0]].empty() || cells[col[1]].empty()) return;
    t.day.push_back(day);
    t.f107_obs_sfu.push_back(number(col[0], "F10.7_OBS", 1e-9, 1000, -1));
    t.f107a_sfu.push_back(number(col[1], "F10.7_OBS_CENTER81", 1e-9, 1000, -1));
    if (cells[col[2]].empty()) ++t.ap_assumed_rows;
    t.ap_daily.push_back(number(col[2], "AP_AVG", 0, 400, kAssumedMeanAp));
    if (t.day.size() == 1) t.first_date = date;
    t.last_date = date;
      });
  if (t.day.size() < 2) throw_file_error(file, lineno, "fewer than two rows with F10.7");
  return t;
}

bool SpaceWeatherTable::lookup(long long d, MsisSpaceWeather& out) const {
  if (d - 1 < day.front() || d > day.back()) return false;
  // Linear between rows (daily rows: exact; monthly predictions: interpolated), at day d for F10.7a and Ap and
  // at d − 1 for F10.7.
  auto at = [&](const std::vector<double>& v, long long when) {
    const auto it = std::lower_bound(day.begin(), day.end(), when);
    const std::size_t i = static_cast<std::size_t>(it - day.begin());
    if (*it == when) return v[i];
    const double w = static_cast<double>(when - day[i - 1]) / static_cast<double>(day[i] - day[i - 1]);
    return (1 - w) * v[i - 1] + w * v[i];
  };
  out.f107_previous_day_sfu = at(f107_obs_sfu, d - 1);
  out.f107a_sfu = at(f107a_sfu, d);
  out.ap_daily = at(ap_daily, d);
  return true;
}

}  // namespace dtes::lifetime
