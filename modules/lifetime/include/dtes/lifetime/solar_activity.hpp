#pragma once
// Solar activity as F10.7 (10.7 cm solar radio flux, sfu = 1e-22 W m⁻² Hz⁻¹) versus time since the start of the
// decay: constant, a repeating 11-year cycle, or a daily series read from a space-weather file in CelesTrak's
// SW-All.csv layout. Kept apart from the atmosphere models that consume it (MODEL.md §10).
#include <memory>
#include <string>
#include <vector>

namespace dtes::lifetime {

class SolarFlux {
 public:
  virtual ~SolarFlux() = default;
  virtual double f107_sfu(double time_s) const = 0;
  virtual std::string describe() const = 0;
};

class ConstantFlux final : public SolarFlux {
 public:
  explicit ConstantFlux(double f107_sfu) : f_(f107_sfu) {}
  double f107_sfu(double) const override { return f_; }
  std::string describe() const override;

 private:
  double f_;
};

struct SolarRecord;  // below: the long-range model built from the observed cycles (MODEL.md §15)

// A long-range solar cycle, periodic in t with start phase φ₀ (the fraction of a period at t = 0, in [0, 1)):
// * `record` set (the default, record_cycle()): F follows the observed-record model of SolarRecord (the shape of
//   observed cycle 24, the amplitudes of cycles 23, 24 and 25 in turn, cycle 24's length); min_sfu, max_sfu and
//   period_years are then the model's (for names and range checks);
// * `record` empty, the named basis "sinusoid": F(t) = F_min + (F_max − F_min)·(1 − cos 2π(t/P + φ₀))/2, solar
//   minimum at phase 0, maximum at 0.5 — a simplification of real cycles (which rise in ~4 years and decay in ~7),
//   with no source for its 70–200 sfu default (kept as a named alternative only).
struct SolarCycle {
  double min_sfu = 70.0;
  double max_sfu = 200.0;
  double period_years = 11.0;
  double start_phase = 0.0;
  std::shared_ptr<const SolarRecord> record;
};

// The observed solar record of a CelesTrak SW-All.csv file and the long-range model built from it (MODEL.md §15,
// the ISO 27852 approach: future activity drawn from the observed cycles). Monthly means of the observed daily
// F10.7 (F10.7_OBS, rows OBS and INT), smoothed over 13 months as SILSO smooths sunspot numbers (weights ½ on the
// months ±6, 1 on the 11 between, /12). Minima and maxima of that curve date the cycles. The model: the complete
// observed cycle (minimum to minimum) gives the shape g(x) ∈ [0, 1] over x ∈ [0, 1] (its smoothed F10.7 less the
// straight line between its two minima, over its amplitude) and the length; each model cycle k is
// F = F_min + (F_max,k − F_min)·g(x), F_min the mean of the observed minima, F_max,k the observed maxima in turn.
struct SolarRecord {
  struct Extremum {
    std::string month;  // YYYY-MM
    double sfu = 0;     // 13-month smoothed F10.7
  };
  std::string file, first_observed_date, last_observed_date;
  std::vector<std::string> month;           // YYYY-MM of each smoothed value
  std::vector<double> smoothed_sfu;         // 13-month smoothed monthly mean F10.7
  std::vector<Extremum> minima, maxima;     // in date order
  double cycle_length_years = 0;            // the complete cycle's (minimum to minimum)
  double model_min_sfu = 0;                 // mean of the observed minima
  std::vector<double> model_max_sfu;        // the observed maxima, the model's cycles in turn
  std::vector<double> profile_sfu;          // the model at monthly nodes over one period (periodic: node n = node 0)
  double period_years = 0;                  // model_max_sfu.size() cycles
  double model_p05_sfu = 0, model_p50_sfu = 0, model_p95_sfu = 0;  // of the model over its period (uniform in time)
  double daily_p05_sfu = 0, daily_p50_sfu = 0, daily_p95_sfu = 0, daily_mean_sfu = 0;  // of the observed days
  double f107_sfu(double phase) const;      // the model at a phase of its period (any real: wrapped)
  std::string describe() const;             // one sentence: source, cycles, levels
};
// Build the record from SW-All.csv text: InputError "FILE:LINE" on a malformed row, or if the observed months do not
// hold two minima with a maximum between and a maximum on each side (a complete cycle and two amplitudes more).
SolarRecord parse_solar_record(const std::string& text, const std::string& file_name);
// The record of the shipped SW-All.csv (read once per process and shared), and the default long-range cycle on it.
std::shared_ptr<const SolarRecord> shipped_solar_record();
SolarCycle record_cycle(double start_phase = 0);

class CycleFlux final : public SolarFlux {
 public:
  explicit CycleFlux(const SolarCycle& c) : c_(c) {}
  double f107_sfu(double time_s) const override;
  std::string describe() const override;

 private:
  SolarCycle c_;
};

// Daily F10.7 read from a CelesTrak SW-All.csv file: column DATE (YYYY-MM-DD) and the chosen F10.7 column.
struct FluxSeries {
  std::string file;
  std::string column;          // e.g. "F10.7_OBS_CENTER81"
  std::string start_date;      // t = 0 (00:00 UT of this date)
  std::string first_date, last_date;
  std::vector<double> time_s;  // days of the file relative to start_date, in seconds (strictly increasing)
  std::vector<double> f107_sfu;
};

// Parse SW-All.csv text. Rows whose chosen column is empty (CelesTrak leaves some predicted fields blank) are
// skipped; anything else malformed (column count, date, number, order) is an InputError "FILE:LINE: ...".
// The start date must lie within the file's dates.
FluxSeries parse_space_weather(const std::string& text, const std::string& file_name, const std::string& column,
                               const std::string& start_date);

// Linear in time between the file's days. Beyond the file's last date: InputError naming the file and date
// (the decay outlived the data; use a longer file or the solar cycle).
class SeriesFlux final : public SolarFlux {
 public:
  explicit SeriesFlux(std::shared_ptr<const FluxSeries> s) : s_(std::move(s)) {}
  double f107_sfu(double time_s) const override;
  const std::shared_ptr<const FluxSeries>& series() const { return s_; }
  std::string describe() const override;

 private:
  std::shared_ptr<const FluxSeries> s_;
};

// The forecast basis's F10.7 (MODEL.md §15): the file's series from its start date to its last date (history, then
// its predictions), then the long-range cycle counted from that last date (its start phase there).
class ForecastFlux final : public SolarFlux {
 public:
  ForecastFlux(std::shared_ptr<const FluxSeries> s, const SolarCycle& after) : series_(std::move(s)), after_(after) {}
  double f107_sfu(double time_s) const override;
  std::string describe() const override;

 private:
  SeriesFlux series_;
  std::shared_ptr<const FluxSeries> s_ = series_.series();
  CycleFlux after_;
};

// Days from 1970-01-01 of a YYYY-MM-DD date; false if not a valid date.
bool parse_date(const std::string& text, long long& days_since_1970);
// "YYYY-MM-DD" of a day number (inverse of parse_date).
std::string format_date(long long days_since_1970);
// Day of the civil year of a day number: 1 on 1 January (what NRLMSISE-00 takes as its date).
int day_of_year(long long days_since_1970);

// What NRLMSISE-00 takes for one day (Picone et al. 2002): F10.7 of the previous day, the 81-day mean centred on
// the day, and the daily Ap.
struct MsisSpaceWeather {
  double f107_previous_day_sfu = 150;
  double f107a_sfu = 150;
  double ap_daily = 4;
};

// Ap assumed where the file gives none (CelesTrak's monthly predictions leave the Kp/Ap columns blank) and for the
// synthetic cycle: 15, the long-term mean geomagnetic activity (ISO 14222 uses Ap 15 for mean conditions).
inline constexpr double kAssumedMeanAp = 15.0;

// Every day of a CelesTrak SW-All.csv file with the three NRLMSISE-00 inputs: F10.7_OBS (observed, as MSIS was
// fitted), F10.7_OBS_CENTER81 and AP_AVG; a blank AP_AVG is kAssumedMeanAp (counted in ap_assumed_rows). The monthly
// predictions (PRM, the first of each month) are linear in time between their rows.
struct SpaceWeatherTable {
  std::string file, first_date, last_date;
  std::vector<long long> day;  // days since 1970, strictly increasing
  std::vector<double> f107_obs_sfu, f107a_sfu, ap_daily;
  std::size_t ap_assumed_rows = 0;
  // The inputs for a day: true if the file covers it (the previous day's F10.7 as well), else false.
  bool lookup(long long day_since_1970, MsisSpaceWeather& out) const;
};
// InputError "FILE:LINE: ..." for a malformed row (column count, date, number, order), as parse_space_weather.
SpaceWeatherTable parse_space_weather_table(const std::string& text, const std::string& file_name);

}  // namespace dtes::lifetime
