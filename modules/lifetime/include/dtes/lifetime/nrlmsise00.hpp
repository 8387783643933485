#pragma once
// NRLMSISE-00 empirical model of the neutral atmosphere, surface to exosphere (Picone, Hedin, Drob & Aikin,
// J. Geophys. Res. 107(A12), 1468, 2002): temperature and the number densities of He, O, N₂, O₂, Ar, H, N and
// "anomalous oxygen" (hot O and O⁺ that matter for drag above ~500 km), and the total mass density.
//
// Written from the published algorithm (the reference release's GTD7 / GTD7D / GTS7); it reproduces the release's
// 17 check cases (tests/lifetime/test_nrlmsise00.cpp). Outputs are SI (m⁻³, kg/m³, K) whatever switch 0 says.
// The coefficients are the reference release's block data, shipped in data/nrlmsise00/ and embedded in the
// library at build time, so evaluation needs no file at run time.
//
// Deliberate differences from the reference, none of which changes a result with the standard switches:
// switch 0 (cgs/SI output) is ignored; switch 9 = 2 (ill-defined there) is rejected; the fully mixed N₂ density
// that anchors the atmosphere below 72.5 km is computed even with switch 15 off (the reference leaves it stale);
// thread safety: no state is kept between calls.
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dtes::lifetime::nrlmsise00 {

// Every coefficient array of the reference release (block data GTD7BK), row-major as in the data file.
// Read-only after construction: share one instance between threads freely.
struct Coefficients {
  using Row150 = std::array<double, 150>;
  using Row100 = std::array<double, 100>;
  Row150 pt{};                                 // exospheric temperature T∞
  std::array<Row150, 9> pd{};                  // He, O, N₂, lower-boundary temperature, O₂, Ar, H, N, anomalous O
  Row150 ps{};                                 // temperature-gradient parameter S at the lower boundary
  std::array<std::array<double, 25>, 2> pdl{};  // turbopause and chemistry corrections
  std::array<double, 50> ptm{};                // lower-boundary constants (the model uses the first 10)
  std::array<std::array<double, 10>, 8> pdm{};  // per-species lower-boundary densities, turbopause, corrections
  std::array<Row100, 4> ptl{};                 // lower-thermosphere node temperatures (110, 100, 90, 72.5 km)
  std::array<Row100, 10> pma{};                // middle-atmosphere node temperatures and gradients
  std::array<double, 100> sam{};               // semiannual (carried by the release, unused by NRLMSISE-00)
  std::array<double, 10> pavgm{};              // middle-atmosphere node averages
  std::string source;                          // where the numbers came from, for messages

  // The shipped coefficients (data/nrlmsise00/coefficients.txt as embedded at build time), parsed once on first
  // use (thread-safe) and shared.
  static const Coefficients& shipped();
  // Parse text in the data file's format. InputError "SOURCE:LINE: what was expected" on a malformed file, and
  // "SOURCE: ..." for a missing array.
  static Coefficients parse(std::string_view text, const std::string& source);
  // Read and parse a file (InputError "PATH: cannot read" if it cannot be opened).
  static Coefficients read_file(const std::string& path);
};

// Highest altitude the input check accepts [km]. The model's thermosphere is a diffusive-equilibrium extrapolation
// above ~1000 km (the fitted data reach about that high); 2500 km covers every orbit the lifetime module meets
// (issue 12), where the density is dominated by He and H and drag lifetimes are many centuries anyway.
inline constexpr double kMaxAltitudeKm = 2500.0;

// The reference release's 24 switches: 0 off, 1 on, 2 main effect off but cross terms on. Index: 1 F10.7 effect on
// the mean, 2 time independent, 3 symmetric annual, 4 symmetric semiannual, 5 asymmetric annual, 6 asymmetric
// semiannual, 7 diurnal, 8 semidiurnal, 9 daily Ap (−1: use the 3-hourly ap history), 10 all UT/longitude effects,
// 11 longitudinal, 12 UT and mixed UT/longitude, 13 mixed Ap/UT/longitude, 14 terdiurnal, 15 departures from
// diffusive equilibrium, 16 all T∞ variations, 17 all TLB variations, 18 all TN1 variations, 19 all S variations,
// 20 all TN2 variations, 21 all NLB variations, 22 all TN3 variations, 23 turbopause scale height variations.
// Switch 0 (units) is ignored: outputs are always SI. Switch 9 takes −1, 0 or 1; the others 0, 1 or 2.
using Switches = std::array<int, 24>;
// All variations on (the reference's standard setting). Switch 9 is 1; it acts as −1 when Inputs::ap_history is
// given (unless set to 0).
Switches default_switches();

// One evaluation point.
struct Inputs {
  int day_of_year = 1;         // 1–366 (the year is ignored, as in the model)
  double ut_s = 0;             // universal time, seconds of the day, [0, 86400]
  double altitude_km = 0;      // geodetic altitude, [0, kMaxAltitudeKm] = [0, 2500]
  double latitude_deg = 0;     // geodetic latitude, [−90, 90]
  double longitude_deg = 0;    // geodetic longitude, [−360, 360]
  // Local apparent solar time [h], [0, 24]. Absent: local_solar_time_h(ut_s, longitude_deg). The model uses UT,
  // longitude and local time independently (the check cases set them inconsistently on purpose).
  std::optional<double> local_solar_time_h;
  double f107_sfu = 150;       // daily F10.7 of the previous day, (0, 1000]
  double f107a_sfu = 150;      // 81-day mean of F10.7 centred on the day, (0, 1000]
  double ap_daily = 4;         // daily Ap, [0, 400]
  // Optional 3-hourly history (selects switch 9 = −1): [0] daily Ap, [1] 3-h ap now, [2] 3 h before, [3] 6 h
  // before, [4] 9 h before, [5] mean of the eight 3-h ap 12–33 h before, [6] mean of the eight 36–57 h before.
  std::optional<std::array<double, 7>> ap_history;
};

// Number densities [m⁻³], mass densities [kg/m³], temperatures [K]. O, H, N and anomalous O are zero below
// 72.5 km; the exospheric temperature is the global mean below 120 km.
struct Output {
  double he_m3 = 0, o_m3 = 0, n2_m3 = 0, o2_m3 = 0, ar_m3 = 0, h_m3 = 0, n_m3 = 0, anomalous_o_m3 = 0;
  double mass_density_kg_m3 = 0;       // He+O+N₂+O₂+Ar+H+N, without anomalous O (the reference's GTD7)
  double drag_mass_density_kg_m3 = 0;  // the same plus anomalous O: the effective density for drag (GTD7D)
  double exospheric_temperature_K = 0;
  double temperature_K = 0;            // at the altitude
  // The published formulation breaks down at these inputs (storm-time lower thermosphere: its 1/T spline crosses
  // zero below za, where the reference release returns NaN with "dnet log error"); every value above is then
  // interpolated in altitude between the nearest altitudes where the model is defined (MODEL.md §11).
  bool formulation_breakdown = false;
};

// Evaluate the model. A non-finite result is an internal error (std::runtime_error naming the model and every
// input), never a silent NaN. InputError naming the input field ("NRLMSISE-00 input latitude_deg: expected a number in
// [-90, 90], got 95") for a value outside its range, a bad switch, or switch 9 = −1 without an ap history.
Output evaluate(const Inputs& in, const Switches& switches = default_switches(),
                const Coefficients& coefficients = Coefficients::shipped());

// One time, place and weather (Inputs without its altitude) at many altitudes: the model's expansions G(L) depend
// on everything but the altitude and are most of an evaluation's cost above 72.5 km, so they are computed once here
// (all of them, whatever the altitude's regime) and each at() evaluates only the vertical profiles. at(z) equals
// evaluate() with altitude_km = z, to the last bit (tested on the check cases). Cheap to copy (shared, immutable).
class Place;
class Day;
class Weather;
class Column {
 public:
  explicit Column(const Inputs& in, const Switches& switches = default_switches(),
                  const Coefficients& coefficients = Coefficients::shipped());
  // From parts shared by many columns (below): equals Column(Inputs) with the same values to the last bit.
  Column(const Place& place, const Day& day, const Weather& weather);
  Output at(double altitude_km) const;  // InputError outside [0, kMaxAltitudeKm]
  struct Impl;

 private:
  std::shared_ptr<const Impl> impl_;
};

// Many columns at the same places, days and weathers (the lifetime atmosphere's orbit average, issue #24). Each
// expansion G(L) is a combination of cosines that depend on the place alone (local time, UT, longitude, with the
// Legendre functions of latitude), on the day of year alone (the annual and semiannual phases), and of a daily-Ap
// response that depends on the weather alone; these are most of a column's cost. A Place, a Day and a Weather each
// compute their part once, and Column(place, day, weather) does the rest, in the reference's order of operations.
// Standard switches, shipped coefficients and the daily Ap only (no 3-hourly history). Same input checks as
// evaluate(), each for its own fields. Cheap to copy (shared, immutable).
class Place {
 public:
  explicit Place(const Inputs& in);  // uses ut_s, latitude_deg, longitude_deg and local_solar_time_h only
  struct Impl;

 private:
  friend class Column;
  friend class OrbitParts;
  friend class OrbitColumns;
  friend class OrbitLevels;
  std::shared_ptr<const Impl> impl_;
};
class Day {
 public:
  explicit Day(int day_of_year);
  struct Impl;

 private:
  friend class Column;
  friend class OrbitParts;
  friend class OrbitColumns;
  std::shared_ptr<const Impl> impl_;
};
class Weather {
 public:
  Weather(double f107_sfu, double f107a_sfu, double ap_daily);  // as Inputs' fields of these names
  struct Impl;

 private:
  friend class Column;
  friend class OrbitParts;
  friend class OrbitColumns;
  std::shared_ptr<const Impl> impl_;
};

// The orbit average's batches (issue #24): the columns at many places on one day with one weather, stored together.
// OrbitParts is their share that does not depend on the solar activity — every expansion's parts at each place on
// the day with the daily Ap (G(L) before its F10.7 factors; most of a column's cost): the lifetime Monte Carlo's
// solar-cycle cases fly the same orbit on the same dates with the same Ap and differ only in F10.7, so one
// OrbitParts serves every case. OrbitColumns(places, day, weather, parts) then costs only the F10.7 factors and the
// drivers; its densities equal the separate Columns' to the last bit (tested). Immutable; share between threads.
class OrbitParts {
 public:
  // `like`: the parts of the same places on another day or Ap, if at hand: what of these equals its parts to the
  // bit (what depends on the place alone) is shared with it, not stored again (the batches then read fewer bytes).
  OrbitParts(const std::vector<Place>& places, const Day& day, double ap_daily, const OrbitParts* like = nullptr);
  std::size_t size() const;
  struct Impl;

 private:
  friend class OrbitColumns;
  std::shared_ptr<const Impl> impl_;
};
// The places' heights at one altitude node, with what of the thermosphere there depends on neither the day nor the
// weather (O₂'s chemistry transition, anomalous O's removal factor): an orbit average keeps one per altitude node
// and uses it on every time node. Immutable; share between threads. InputError outside [0, kMaxAltitudeKm].
class OrbitLevels {
 public:
  OrbitLevels(const std::vector<Place>& places, std::vector<double> z_km);  // z_km[i]: place i's height
  std::size_t size() const;
  struct Impl;

 private:
  friend class OrbitColumns;
  std::shared_ptr<const Impl> impl_;
};
class OrbitColumns {
 public:
  // std::invalid_argument unless `parts` are of these places (as many, the same day, the weather's daily Ap).
  OrbitColumns(const std::vector<Place>& places, const Day& day, const Weather& weather, const OrbitParts& parts);
  std::size_t size() const;
  // Σ over the places in order of place i's drag mass density at its height in `levels` (of the same places)
  // [kg/m³]: the bits of Σ Column(places[i], day, weather).at(z_km[i]).drag_mass_density_kg_m3.
  double drag_density_sum_kg_m3(const OrbitLevels& levels) const;
  struct Impl;

 private:
  std::shared_ptr<const Impl> impl_;
};

// Local solar time [h] in [0, 24) from UT and longitude, ignoring the equation of time (the model's own advice:
// LST = UT/3600 + longitude/15).
double local_solar_time_h(double ut_s, double longitude_deg);

// Adapter for drag (lifetime decay): the total mass density including anomalous oxygen [kg/m³], the one to use
// for drag, with all variations on and the shipped coefficients. Same errors as evaluate().
double density_kg_m3(const Inputs& in);

}  // namespace dtes::lifetime::nrlmsise00
