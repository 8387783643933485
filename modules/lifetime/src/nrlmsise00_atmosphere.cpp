// NRLMSISE-00 orbit-averaged for the decay: the per-day, per-altitude-node cache and its interpolation
// (nrlmsise00_atmosphere.hpp says why each choice).
#include "dtes/lifetime/nrlmsise00_atmosphere.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cmath>
#include <limits>
#include <optional>

#include "dtes/constants.hpp"
#include "dtes/geodesy.hpp"
#include "dtes/error.hpp"
#include "dtes/lifetime/nrlmsise00.hpp"

namespace dtes::lifetime {

namespace {
constexpr double kNodeSpacing_m = 10e3;
constexpr double kInverseGolden = 0.6180339887498949;
constexpr std::size_t kPointDaysKept = 32;
std::atomic<std::uint64_t> g_next_instance{1};
// std::floor(x), for 0 ≤ x < 2⁵³ (every height and day here) without its library call where the baseline
// instruction set has no rounding instruction (a few per right-hand side): the conversion truncates, which for x ≥ 0
// is the floor, exactly.
inline double floor_fast(double x) {
  return x >= 0 && x < 0x1p53 ? static_cast<double>(static_cast<long long>(x)) : std::floor(x);
}

// The F10.7-free parts of the orbit's columns (nrlmsise00::OrbitParts), shared by every NRLMSISE-00 atmosphere in
// the process: the solar-cycle Monte Carlo's cases fly the same orbit on the same dates with the same Ap and differ
// only in F10.7. Keyed by all they depend on, compared bitwise: the sample points (inclination, node local time,
// sampling), the day of year and the daily Ap. At most kSharedColumnsKept columns are kept (≈ 2.2 kB each, so
// ≈ 80 MB: a year of days of year at the default 96 points, what a decade-long case visits); beyond, a time node's
// parts are computed for it alone, with the same values.
constexpr std::size_t kSharedColumnsKept = 384 * 96;
struct PartsKey {
  std::uint64_t inclination, ltan;
  int u_samples, node_time_samples, day_of_year;
  bool fixed_node;
  std::uint64_t ap;
  bool operator==(const PartsKey&) const = default;
};
struct PartsKeyHash {
  std::size_t operator()(const PartsKey& k) const {
    std::size_t h = std::hash<std::uint64_t>{}(k.inclination);
    for (const std::uint64_t v :
         {k.ltan, k.ap, static_cast<std::uint64_t>(k.u_samples), static_cast<std::uint64_t>(k.node_time_samples),
          static_cast<std::uint64_t>(k.day_of_year), static_cast<std::uint64_t>(k.fixed_node)})
      h = h * 0x9E3779B97F4A7C15ull ^ std::hash<std::uint64_t>{}(v);
    return h;
  }
};
struct SharedParts {
  std::mutex mutex;
  std::unordered_map<PartsKey, std::shared_ptr<const nrlmsise00::OrbitParts>, PartsKeyHash> parts;
  // Per orbit (the key without its day and Ap): the first parts built, which the others share their place-only
  // fields with (nrlmsise00::OrbitParts' `like`).
  std::unordered_map<PartsKey, std::shared_ptr<const nrlmsise00::OrbitParts>, PartsKeyHash> first_of_orbit;
  std::size_t columns = 0;
  std::array<std::optional<nrlmsise00::Day>, 367> days;  // by day of year: its seasonal cosines, once per process
};
SharedParts& shared_parts_cache() {
  static SharedParts cache;  // never destroyed before the atmospheres that use it (function-local static)
  return cache;
}
// The day of year's seasonal part (nrlmsise00::Day: ≈ 150 cosines), computed once per process.
nrlmsise00::Day day_phases(int day_of_year) {
  SharedParts& cache = shared_parts_cache();
  {
    const std::lock_guard<std::mutex> lock(cache.mutex);
    if (const auto& d = cache.days.at(static_cast<std::size_t>(day_of_year))) return *d;
  }
  const nrlmsise00::Day day(day_of_year);
  const std::lock_guard<std::mutex> lock(cache.mutex);
  auto& slot = cache.days[static_cast<std::size_t>(day_of_year)];
  if (!slot) slot = day;
  return *slot;
}
}  // namespace

MsisSpaceWeather msis_space_weather(const Nrlmsise00Settings& s, long long day) {
  if (s.source == MsisWeatherSource::constant) return s.constant;
  MsisSpaceWeather w;
  if (s.source == MsisWeatherSource::file && s.msafe) {
    double f_prev = 0, ap = 0;
    if (s.msafe->at(day - 1, s.msafe_z, f_prev, ap) && s.msafe->at(day, s.msafe_z, w.f107a_sfu, w.ap_daily)) {
      w.f107_previous_day_sfu = f_prev;
      return w;
    }
  }
  if (s.source == MsisWeatherSource::file && s.table->lookup(day, w)) return w;
  if (s.source == MsisWeatherSource::file && day - 1 < s.table->day.front() && !s.cycle_given)
    throw InputError(fmt::format("{}: the space-weather file starts on {}, after the day {} the decay needs (epoch "
                                 "{}); give /lifetime/atmosphere/solar_cycle for the days before the file, or "
                                 "another file",
                                 s.table->file, s.table->first_date, format_date(day - 1), s.epoch_text));
  // The synthetic cycle. Given: phase counted from the epoch. After the file without one: the default cycle with
  // its minimum at the file's last date (the shipped file's predictions end at the minimum of cycle 25–26, 2041).
  SolarCycle c = s.cycle ? *s.cycle : record_cycle();
  double t_days = static_cast<double>(day - s.epoch_day);
  if (!s.cycle_given) {
    const long long last = s.msafe ? std::max(s.table->day.back(), s.msafe->last_day()) : s.table->day.back();
    t_days = static_cast<double>(day - last);
  }
  const CycleFlux flux(c);
  w.f107_previous_day_sfu = flux.f107_sfu((t_days - 1) * constants::seconds_per_day);
  w.f107a_sfu = flux.f107_sfu(t_days * constants::seconds_per_day);
  w.ap_daily = kAssumedMeanAp;
  return w;
}

Nrlmsise00Atmosphere::Nrlmsise00Atmosphere(Nrlmsise00Settings settings)
    : Atmosphere(true), s_(std::move(settings)), instance_(g_next_instance.fetch_add(1)) {  // time-varying always: the day of year moves the density
  if (s_.ltan_h) s_.node_time_samples = 1;
  epoch_days_ = s_.epoch_ut_s / constants::seconds_per_day;
  sample_places();
}

double Nrlmsise00Atmosphere::max_altitude_m() const { return nrlmsise00::kMaxAltitudeKm * 1e3; }

std::string Nrlmsise00Atmosphere::name() const {
  std::string weather;
  switch (s_.source) {
    case MsisWeatherSource::constant:
      weather = fmt::format("constant F10.7 {:g} sfu, F10.7a {:g} sfu, Ap {:g}", s_.constant.f107_previous_day_sfu,
                            s_.constant.f107a_sfu, s_.constant.ap_daily);
      break;
    case MsisWeatherSource::solar_cycle:
      weather = CycleFlux(*s_.cycle).describe() + fmt::format(" (F10.7 = F10.7a), Ap {:g}", kAssumedMeanAp);
      break;
    case MsisWeatherSource::file: {
      const SolarCycle c = s_.cycle ? *s_.cycle : record_cycle();
      const std::string msafe =
          s_.msafe ? fmt::format(", from {} to {} the MSAFE forecast {} at its {} % column{}", s_.msafe->rows.front().month,
                                 s_.msafe->rows.back().month, s_.msafe->file, s_.msafe_percentile,
                                 s_.msafe_z == (s_.msafe_percentile - 50) / 45.0 * kMsafeZ95
                                     ? std::string()
                                     : fmt::format(" (drawn: z = {:.3f})", s_.msafe_z))
                   : std::string();
      weather = fmt::format("space weather {} ({} to {}){}; outside it {}", s_.table_name, s_.table->first_date,
                            s_.table->last_date, msafe,
                            s_.cycle_given ? CycleFlux(c).describe() + " from the epoch"
                                           : "(after the files) the " + CycleFlux(c).describe());
      weather += fmt::format(", Ap {:g} where none is given", kAssumedMeanAp);
      break;
    }
  }
  std::string plane = s_.ltan_h ? fmt::format("ascending node at {:g} h local time", *s_.ltan_h)
                                : fmt::format("averaged over {} ascending-node local times", s_.node_time_samples);
  if (s_.unused_raan_deg)
    plane += fmt::format(" — /orbit/raan_deg {:g}° is NOT used: J2 precession sweeps the node through every local time "
                         "every {:.0f} days, so the node's local time is averaged",
                         *s_.unused_raan_deg, s_.node_local_time_cycle_days);
  const std::string nodes = s_.time_node_days > 1
                                ? fmt::format("time nodes every {} days (window-mean space weather)", s_.time_node_days)
                                : std::string("daily time nodes");
  return fmt::format("NRLMSISE-00 (drag density, anomalous O included), orbit-averaged over {} × {} points ({}, "
                     "i = {:g}°, {}), epoch {}; {}",
                     s_.u_samples, s_.node_time_samples, plane, s_.inclination_deg, nodes, s_.epoch_text, weather);
}

MsisSpaceWeather Nrlmsise00Atmosphere::node_weather(long long day) const {
  const int n = s_.time_node_days;
  if (n <= 1 || s_.source == MsisWeatherSource::constant) return msis_space_weather(s_, day);
  // The N days around the node, none before the epoch's day (the decay never sees them).
  const long long first = std::max(s_.epoch_day, day - n / 2), last = day - n / 2 + n - 1;
  MsisSpaceWeather mean{};
  mean.f107_previous_day_sfu = mean.f107a_sfu = mean.ap_daily = 0;
  for (long long d = first; d <= last; ++d) {
    const MsisSpaceWeather w = msis_space_weather(s_, d);
    mean.f107_previous_day_sfu += w.f107_previous_day_sfu;
    mean.f107a_sfu += w.f107a_sfu;
    mean.ap_daily += w.ap_daily;
  }
  const double k = 1.0 / static_cast<double>(last - first + 1);
  mean.f107_previous_day_sfu *= k;
  mean.f107a_sfu *= k;
  mean.ap_daily *= k;
  return mean;
}

// The orbit's sample points (nrlmsise00.hpp's Place: what of the model depends on the place alone), the same
// every day: point j·nu + k has u_k's latitude and the node local time j's.
void Nrlmsise00Atmosphere::sample_places() {
  const double inc = s_.inclination_deg * constants::pi / 180;
  const int nu = s_.u_samples, nl = s_.node_time_samples;
  places_.reserve(static_cast<std::size_t>(nu * nl));
  latitudes_rad_.reserve(static_cast<std::size_t>(nu * nl));
  nrlmsise00::Inputs in;
  for (int j = 0; j < nl; ++j) {
    const double node_lt_h = s_.ltan_h ? *s_.ltan_h : 24.0 * (j + 0.5) / nl;
    for (int k = 0; k < nu; ++k) {
      const double u = 2 * constants::pi * (k + 0.5) / nu;
      const double frac = std::fmod((j * nu + k + 0.5) * kInverseGolden, 1.0);
      in.ut_s = 86400.0 * frac;
      const double latitude_rad = std::asin(std::sin(inc) * std::sin(u));  // geocentric (≤ 0.19° from geodetic)
      in.latitude_deg = latitude_rad * 180 / constants::pi;
      double lt = node_lt_h + std::atan2(std::cos(inc) * std::sin(u), std::cos(u)) * 12 / constants::pi;
      lt = std::fmod(std::fmod(lt, 24.0) + 24.0, 24.0);
      in.local_solar_time_h = lt;
      double lon = 15.0 * (lt - in.ut_s / 3600.0);
      lon = std::fmod(std::fmod(lon + 180.0, 360.0) + 360.0, 360.0) - 180.0;
      in.longitude_deg = lon;
      places_.emplace_back(in);
      latitudes_rad_.push_back(latitude_rad);
    }
  }
}

// The F10.7-free parts of a time node's columns, from the process-wide cache (or computed and kept there).
std::shared_ptr<const nrlmsise00::OrbitParts> Nrlmsise00Atmosphere::shared_parts(const nrlmsise00::Day& day,
                                                                                int day_of_year,
                                                                                double ap_daily) const {
  const PartsKey key{std::bit_cast<std::uint64_t>(s_.inclination_deg),
                     std::bit_cast<std::uint64_t>(s_.ltan_h.value_or(0.0)),
                     s_.u_samples,
                     s_.node_time_samples,
                     day_of_year,
                     s_.ltan_h.has_value(),
                     std::bit_cast<std::uint64_t>(ap_daily)};
  PartsKey orbit = key;
  orbit.day_of_year = 0;
  orbit.ap = 0;
  SharedParts& cache = shared_parts_cache();
  std::shared_ptr<const nrlmsise00::OrbitParts> like;
  {
    const std::lock_guard<std::mutex> lock(cache.mutex);
    if (auto it = cache.parts.find(key); it != cache.parts.end()) return it->second;
    if (auto it = cache.first_of_orbit.find(orbit); it != cache.first_of_orbit.end()) like = it->second;
  }
  auto parts = std::make_shared<const nrlmsise00::OrbitParts>(places_, day, ap_daily, like.get());
  const std::lock_guard<std::mutex> lock(cache.mutex);
  if (cache.columns + parts->size() <= kSharedColumnsKept && cache.parts.emplace(key, parts).second)
    cache.columns += parts->size();
  cache.first_of_orbit.emplace(orbit, parts);  // (kept if there is one already)
  return parts;
}

// A time node's points: the day's seasonal part, the node's weather and the F10.7-free parts computed once,
// combined with each place's. The parts are shared across atmospheres where the Ap recurs (constant weather, and
// the synthetic cycle's assumed mean Ap: the solar-cycle cases); a file's daily Ap rarely does, so those parts are
// used for the node alone (caching them would only fill the memory).
std::shared_ptr<const Nrlmsise00Atmosphere::OrbitPoints> Nrlmsise00Atmosphere::orbit_points(long long day) const {
  const MsisSpaceWeather w = node_weather(day);
  const int doy = day_of_year(day);  // of the civil date (the model ignores the year)
  const nrlmsise00::Day season = day_phases(doy);
  const nrlmsise00::Weather weather(w.f107_previous_day_sfu, w.f107a_sfu, w.ap_daily);
  const bool recurs = s_.source == MsisWeatherSource::constant || w.ap_daily == kAssumedMeanAp;
  const auto parts = recurs ? shared_parts(season, doy, w.ap_daily)
                            : std::make_shared<const nrlmsise00::OrbitParts>(places_, season, w.ap_daily);
  return std::make_shared<const OrbitPoints>(places_, season, weather, *parts);
}

// The sample points' heights at a node, with the model's day- and weather-free part there: the same latitudes
// every day (point j·nu + k has u_k's), so they are computed once per node (Bowring's iteration was a quarter of a
// decay's cost when done per day).
std::shared_ptr<const nrlmsise00::OrbitLevels> Nrlmsise00Atmosphere::point_levels(double h) const {
  const long long key = std::llround(h);
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (auto it = levels_.find(key); it != levels_.end()) return it->second;
  }
  const std::size_t nu = static_cast<std::size_t>(s_.u_samples);
  std::vector<double> z(places_.size());
  for (std::size_t k = 0; k < nu; ++k)
    z[k] = (s_.geodetic_heights ? geodesy::geodetic_height_m(geodesy::kWgs84SemiMajorAxis_m + h, latitudes_rad_[k])
                                : h) / 1e3;
  for (std::size_t i = nu; i < z.size(); ++i) z[i] = z[i % nu];
  auto levels = std::make_shared<const nrlmsise00::OrbitLevels>(places_, std::move(z));
  const std::lock_guard<std::mutex> lock(mutex_);
  levels_.emplace(key, levels);
  return levels;
}

double Nrlmsise00Atmosphere::average_over(const OrbitPoints& points, double h) const {
  return points.drag_density_sum_kg_m3(*point_levels(h)) / static_cast<double>(points.size());
}

double Nrlmsise00Atmosphere::orbit_average_density_kg_m3(double h, long long day) const {
  return average_over(*orbit_points(day), h);
}

Nrlmsise00Atmosphere::NodeRow& Nrlmsise00Atmosphere::node_row(long long day) const {
  // Each density reads the rows of the two time nodes around t, many times per step: the last two rows this thread
  // used are remembered without the lock (an uncontended lock per read was 15 % of a decay). Keyed by the
  // atmosphere's instance number, never reused, so a remembered row can only be this atmosphere's (it lives, as
  // the caller is its member function, and its rows are never erased).
  struct Recent {
    std::uint64_t instance = 0;
    long long day = 0;
    NodeRow* row = nullptr;
  };
  thread_local std::array<Recent, 2> recent{};
  thread_local std::size_t next = 0;
  for (const Recent& r : recent)
    if (r.instance == instance_ && r.day == day) return *r.row;
  NodeRow* found = nullptr;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    auto& row = cache_[day];
    if (!row) {
      row = std::make_unique<NodeRow>();
      for (auto& v : *row) v.store(std::numeric_limits<double>::quiet_NaN(), std::memory_order_relaxed);
    }
    found = row.get();
  }
  recent[next] = Recent{instance_, day, found};
  next = 1 - next;
  return *found;
}

double Nrlmsise00Atmosphere::log_node(NodeRow& row, long long day, long long node) const {
  // A value is written once (two threads racing on one node compute the same value), so relaxed order suffices.
  const double cached = row[static_cast<std::size_t>(node)].load(std::memory_order_relaxed);
  if (!std::isnan(cached)) return cached;
  std::shared_ptr<const OrbitPoints> points;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (auto it = points_.find(day); it != points_.end()) points = it->second;
  }
  if (!points) {
    points = orbit_points(day);
    const std::lock_guard<std::mutex> lock(mutex_);
    // The decay moves forward in time and needs two time nodes at once: a few days' points suffice (≈ 100 kB
    // each); an evicted day that is needed again is rebuilt, with the same values.
    if (points_.size() >= kPointDaysKept) {
      auto oldest = points_.begin();
      for (auto it = points_.begin(); it != points_.end(); ++it)
        if (it->first < oldest->first) oldest = it;
      points_.erase(oldest);
    }
    points_.emplace(day, points);
  }
  const double v = std::log(average_over(*points, static_cast<double>(node) * kNodeSpacing_m));
  row[static_cast<std::size_t>(node)].store(v, std::memory_order_relaxed);
  return v;
}

double Nrlmsise00Atmosphere::corner_height_below_m(double h) const {
  return (std::ceil(h / kNodeSpacing_m) - 1) * kNodeSpacing_m;
}

double Nrlmsise00Atmosphere::corner_time_after_s(double t) const {
  // The node after the one resolve() puts t in (its day counts from the epoch's day; epoch_days_ is the epoch's time
  // of day in days).
  const long long next_node = resolve(t).day - s_.epoch_day + s_.time_node_days;
  return (static_cast<double>(next_node) - epoch_days_) * constants::seconds_per_day;
}

AtmosphereState Nrlmsise00Atmosphere::resolve(double t) const {
  // A Dormand–Prince stage can try a time before the epoch (its coefficients are not all positive) on a step it
  // then rejects: the atmosphere is held at the epoch there, never extrapolated to days the decay does not see.
  const double days = epoch_days_ + std::max(t, 0.0) / constants::seconds_per_day;
  AtmosphereState st;
  const double n = s_.time_node_days;
  const double whole = floor_fast(days / n);
  st.day = s_.epoch_day + static_cast<long long>(whole) * s_.time_node_days;
  st.weight = days / n - whole;
  return st;
}

// The decay's right-hand side asks at one state for the densities at the tether's ends and for the column between
// them, which starts and ends at the same heights: the last few values (ln ρ, and ρ once asked) of this thread's
// last state are remembered (keyed, like node_row's, by the atmosphere's instance number), with the state's two rows.
struct Nrlmsise00Atmosphere::RecentReads {
  std::uint64_t instance = 0;
  long long day = 0;
  std::uint64_t weight = 0;  // bits
  NodeRow *now = nullptr, *next = nullptr;
  std::array<double, 4> h{}, log_rho{}, rho{};  // rho: NaN until asked
  std::size_t slot = 0;
};

Nrlmsise00Atmosphere::RecentReads& Nrlmsise00Atmosphere::recent_reads() {
  thread_local RecentReads recent;
  return recent;
}

// (Out of line, as interpolate(): what stays in log_density is the lookup most reads end in.)
[[gnu::noinline]] void Nrlmsise00Atmosphere::start_state(RecentReads& recent, const AtmosphereState& st) const {
  // The rows are kept while the day is (each right-hand side is a new time, mostly within the same two nodes).
  const bool same_rows =
      recent.instance == instance_ && recent.day == st.day && (st.weight > 0) == (recent.next != nullptr);
  if (!same_rows) {
    recent.instance = 0;  // (node_row may throw: no half-set entry is left behind)
    recent.now = &node_row(st.day);
    recent.next = st.weight > 0 ? &node_row(st.day + s_.time_node_days) : nullptr;
    recent.instance = instance_;
    recent.day = st.day;
  }
  recent.weight = std::bit_cast<std::uint64_t>(st.weight);
  recent.h.fill(std::numeric_limits<double>::quiet_NaN());  // matches no height
  recent.slot = 0;
}

// ln ρ at h: linear in h between nodes, linear in time between the two time nodes around t.
[[gnu::noinline]] double Nrlmsise00Atmosphere::interpolate(RecentReads& recent, double h, const AtmosphereState& st,
                                                           double* rho, bool remember) const {
  const double x = h / kNodeSpacing_m;
  const long long top = static_cast<long long>(kAltitudeNodes) - 1;  // max_altitude_m() / kNodeSpacing_m
  const long long n = std::min(static_cast<long long>(floor_fast(x)), top - 1);
  const double f = x - static_cast<double>(n);
  auto node = [&](NodeRow& row, long long d, long long k) {  // log_node's cached read, here inline
    const double cached = row[static_cast<std::size_t>(k)].load(std::memory_order_relaxed);
    return std::isnan(cached) ? log_node(row, d, k) : cached;
  };
  auto at_day = [&](NodeRow& row, long long d) { return (1 - f) * node(row, d, n) + f * node(row, d, n + 1); };
  const double now = at_day(*recent.now, st.day);
  const double v = st.weight > 0 ? (1 - st.weight) * now + st.weight * at_day(*recent.next, st.day + s_.time_node_days)
                                 : now;
  const double e = rho ? std::exp(v) : std::numeric_limits<double>::quiet_NaN();
  if (rho) *rho = e;
  if (remember) {
    recent.h[recent.slot] = h;
    recent.log_rho[recent.slot] = v;
    recent.rho[recent.slot] = e;
    recent.slot = (recent.slot + 1) % recent.h.size();
  }
  return v;
}

double Nrlmsise00Atmosphere::log_density(double h, const AtmosphereState& st, double* rho, bool remember) const {
  RecentReads& recent = recent_reads();
  if (recent.instance != instance_ || recent.day != st.day ||
      recent.weight != std::bit_cast<std::uint64_t>(st.weight)) [[unlikely]]
    start_state(recent, st);
  for (std::size_t k = 0; k < recent.h.size(); ++k)
    if (recent.h[k] == h) {
      if (rho) {
        if (std::isnan(recent.rho[k])) recent.rho[k] = std::exp(recent.log_rho[k]);
        *rho = recent.rho[k];
      }
      return recent.log_rho[k];
    }
  return interpolate(recent, h, st, rho, remember);
}

double Nrlmsise00Atmosphere::density_unchecked(double h, const AtmosphereState& st) const {
  double rho = 0;
  log_density(h, st, &rho);
  return rho;
}

// ∫ρ dh exactly for the interpolant: within a node interval ln ρ is linear in h, ρ = ρ_a exp(β (h − a)).
double Nrlmsise00Atmosphere::column_unchecked(double a, double b, const AtmosphereState& st) const {
  if (!(a < b)) return 0;
  double sum = 0;
  // Each interval's top is the next one's bottom: its ln ρ and ρ are carried over, not evaluated again. The ends
  // are the tether's, whose densities the right-hand side has just read (remembered); the nodes between are not
  // asked again at this state (not remembered, so they do not push the ends out).
  double rho_a = 0;
  double la = log_density(a, st, &rho_a);
  while (a < b) {
    const double next = std::min(b, (floor_fast(a / kNodeSpacing_m + 1e-12) + 1) * kNodeSpacing_m);
    const double end = next > a ? next : b;
    double rho_b = 0;
    const double lb = log_density(end, st, &rho_b, end == b);
    const double dh = end - a, beta = (lb - la) / dh;
    sum += std::abs(beta * dh) < 1e-9 ? rho_a * dh : (rho_b - rho_a) / beta;
    a = end;
    la = lb;
    rho_a = rho_b;
  }
  return sum;
}

}  // namespace dtes::lifetime
