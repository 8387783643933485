#include "dtes/lifetime/lifetime.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <filesystem>
#include <map>
#include <mutex>
#include <numeric>

#include "dtes/constants.hpp"
#include "dtes/error.hpp"
#include "dtes/io.hpp"
#include "dtes/parallel.hpp"
#include "dtes/random.hpp"

namespace dtes::lifetime {

namespace {

constexpr double kEarthRotation_rad_s = 7.2921159e-5;  // IERS mean angular velocity

const std::vector<std::string> kKinds = {"activity_table", "vallado", "harris_priester", "f107", "exponential"};
const std::vector<std::string> kLevels = {"low", "moderate", "high_long_term", "high_short_term"};

// Keys of /lifetime/atmosphere and the kind each belongs to: a key given with another kind is an error that says so.
const std::map<std::string, std::string, std::less<>> kKindOfKey = {
    {"level", "activity_table"},
    {"harris_priester_exponent", "harris_priester"},
    {"harris_priester_beta_deg", "harris_priester"},
    {"f107_sfu", "f107"},
    {"space_weather_file", "f107"},
    {"start_date", "f107"},
    {"f107_column", "f107"},
    {"solar_cycle", "f107"},
    {"reference_altitude_km", "exponential"},
    {"reference_density_kg_m3", "exponential"},
    {"scale_height_km", "exponential"},
    {"min_altitude_km", "exponential"},
    {"max_altitude_km", "exponential"},
};

SolarCycle parse_cycle(JsonObject o) {
  SolarCycle c;
  c.min_sfu = o.number_or("min_sfu", c.min_sfu, Bound::positive());
  c.max_sfu = o.number_or("max_sfu", c.max_sfu, Bound::positive());
  if (c.max_sfu < c.min_sfu)
    o.fail("max_sfu", fmt::format("must be ≥ min_sfu = {:g}, got {:g}", c.min_sfu, c.max_sfu));
  c.period_years = o.number_or("period_years", c.period_years, Bound::positive());
  c.start_phase = o.number_or("start_phase", c.start_phase, Bound::in_closed(0, 1));
  o.finish();
  return c;
}

// A space-weather series, parsed once per (file, column, start date) and shared: a sweep parses every point's
// settings (twice), and SW-All.csv is large. An entry is reused only while the file's size and modification time are
// unchanged; failures are not cached (the next parse reports them again). A few entries, the oldest dropped first.
std::shared_ptr<const FluxSeries> space_weather_series(const std::string& file, const std::string& column,
                                                       const std::string& start) {
  struct Entry {
    std::string file, column, start;
    std::uintmax_t size;
    std::filesystem::file_time_type mtime;
    std::shared_ptr<const FluxSeries> series;
  };
  static std::mutex mutex;
  static std::deque<Entry> cache;
  constexpr std::size_t kCapacity = 8;
  std::error_code ec1, ec2;
  const std::uintmax_t size = std::filesystem::file_size(file, ec1);
  const auto mtime = std::filesystem::last_write_time(file, ec2);
  const bool stat_ok = !ec1 && !ec2;
  if (stat_ok) {
    const std::lock_guard<std::mutex> lock(mutex);
    for (const Entry& e : cache)
      if (e.file == file && e.column == column && e.start == start && e.size == size && e.mtime == mtime)
        return e.series;
  }
  // Read and parse outside the lock (io::read_file reports a missing or unreadable file).
  auto series = std::make_shared<const FluxSeries>(parse_space_weather(io::read_file(file), file, column, start));
  if (stat_ok) {
    const std::lock_guard<std::mutex> lock(mutex);
    std::erase_if(cache, [&](const Entry& e) { return e.file == file && e.column == column && e.start == start; });
    if (cache.size() >= kCapacity) cache.pop_front();
    cache.push_back({file, column, start, size, mtime, series});
  }
  return series;
}

AtmosphereSpec parse_atmosphere(JsonObject& a, const Common& common) {
  AtmosphereSpec spec;
  const std::string kind = a.choice("kind", kKinds);
  spec.kind = static_cast<AtmosphereKind>(std::find(kKinds.begin(), kKinds.end(), kind) - kKinds.begin());
  for (const auto& [key, owner] : kKindOfKey)
    if (owner != kind && a.has(key)) a.fail(key, fmt::format("only used with \"kind\": \"{}\"", owner));
  spec.tables = shipped_atmosphere_tables();

  switch (spec.kind) {
    case AtmosphereKind::activity_table: {
      const std::string level = a.choice("level", kLevels);
      spec.level = static_cast<ActivityLevel>(std::find(kLevels.begin(), kLevels.end(), level) - kLevels.begin());
      break;
    }
    case AtmosphereKind::vallado: break;
    case AtmosphereKind::harris_priester: {
      auto n = a.optional_number("harris_priester_exponent", Bound::in_closed(1, 12));
      spec.harris_priester_exponent =
          n ? *n : HarrisPriesterAtmosphere::exponent_from_inclination(common.orbit.inclination_deg);
      if (auto beta = a.optional_number("harris_priester_beta_deg", Bound::in_closed(-90, 90)))
        spec.harris_priester_beta_rad = *beta * constants::pi / 180;
      break;
    }
    case AtmosphereKind::f107: {
      const int given = a.has("f107_sfu") + a.has("space_weather_file") + a.has("solar_cycle");
      if (given != 1)
        a.fail("f107_sfu", "give exactly one of \"f107_sfu\", \"space_weather_file\" or \"solar_cycle\"");
      if (a.has("f107_sfu")) {
        spec.flux_source = FluxSource::constant;
        spec.f107_sfu = a.number("f107_sfu", Bound::in_closed(65, 300));
      } else if (a.has("solar_cycle")) {
        spec.flux_source = FluxSource::solar_cycle;
        spec.cycle = parse_cycle(a.object("solar_cycle"));
      } else {
        spec.flux_source = FluxSource::space_weather_file;
        const std::string file = common.resolve(a.string("space_weather_file"));
        const std::string column = a.string_or("f107_column", "F10.7_OBS_CENTER81");
        const std::string start = a.string("start_date");
        long long day;
        if (!parse_date(start, day)) a.fail("start_date", fmt::format("expected YYYY-MM-DD, got \"{}\"", start));
        spec.series = space_weather_series(file, column, start);
      }
      if (!a.has("space_weather_file") && (a.has("start_date") || a.has("f107_column")))
        a.fail(a.has("start_date") ? "start_date" : "f107_column", "only used with \"space_weather_file\"");
      break;
    }
    case AtmosphereKind::exponential: {
      const double h0 = a.number("reference_altitude_km", Bound::non_negative()) * 1e3;
      const double rho0 = a.number("reference_density_kg_m3", Bound::positive());
      const double H = a.number("scale_height_km", Bound::positive()) * 1e3;
      const double lo = a.number_or("min_altitude_km", 0.0, Bound::non_negative()) * 1e3;
      const double hi = a.number_or("max_altitude_km", 2000.0, Bound::positive()) * 1e3;
      if (hi <= lo) a.fail("max_altitude_km", "must exceed min_altitude_km");
      spec.exponential = single_exponential(h0, rho0, H, lo, hi);
      break;
    }
  }
  a.finish();
  return spec;
}

std::vector<double> parse_lengths(JsonObject& s, const Common& common) {
  if (!s.has("tether_lengths_m")) return {common.deployed_length_m};
  const nlohmann::json& v = s.raw("tether_lengths_m");
  if (v.is_object()) {
    JsonObject r(v, s.path_of("tether_lengths_m"));
    const double from = r.number("from", Bound::non_negative());
    const double to = r.number("to", Bound::non_negative());
    const long long count = r.integer("count", 1, 100000);
    r.finish();
    if (to < from) r.fail("to", fmt::format("must be ≥ from = {:g}, got {:g}", from, to));
    if (count == 1 && to != from) r.fail("count", "must be ≥ 2 when to ≠ from");
    std::vector<double> out;
    for (long long i = 0; i < count; ++i)
      out.push_back(count == 1 ? from : from + (to - from) * static_cast<double>(i) / static_cast<double>(count - 1));
    return out;
  }
  if (!v.is_array() || v.empty())
    s.fail("tether_lengths_m", "expected a non-empty array of lengths [m] or {\"from\", \"to\", \"count\"}, got " +
                                   describe(v));
  std::vector<double> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_number() || !(v[i].get<double>() >= 0) || !std::isfinite(v[i].get<double>()))
      throw InputError(fmt::format("{}/{}: expected a number >= 0, got {}", s.path_of("tether_lengths_m"), i,
                                   describe(v[i])));
    out.push_back(v[i].get<double>());
  }
  return out;
}

}  // namespace

std::unique_ptr<Atmosphere> make_atmosphere(const AtmosphereSpec& s) {
  switch (s.kind) {
    case AtmosphereKind::activity_table:
      return std::make_unique<BandedAtmosphere>(
          s.tables->activity[static_cast<int>(s.level)],
          fmt::format("density-by-activity table (CIRA-2012-style, provenance unconfirmed), {} activity (F10.7 ≈ {:g})",
                      level_label(s.level), level_f107_sfu(s.level)));
    case AtmosphereKind::vallado:
      return std::make_unique<BandedAtmosphere>(s.tables->vallado,
                                                "Vallado exponential table (Table 8-4, ≈ mean activity)");
    case AtmosphereKind::harris_priester: {
      const double n = s.harris_priester_exponent;
      const double f = s.harris_priester_beta_rad
                           ? HarrisPriesterAtmosphere::orbit_average_fraction(n, *s.harris_priester_beta_rad)
                           : HarrisPriesterAtmosphere::sphere_average_fraction(n);
      return std::make_unique<HarrisPriesterAtmosphere>(*s.tables, n, f);
    }
    case AtmosphereKind::f107: {
      std::shared_ptr<const SolarFlux> flux;
      switch (s.flux_source) {
        case FluxSource::constant: flux = std::make_shared<ConstantFlux>(s.f107_sfu); break;
        case FluxSource::solar_cycle: flux = std::make_shared<CycleFlux>(s.cycle); break;
        case FluxSource::space_weather_file: flux = std::make_shared<SeriesFlux>(s.series); break;
      }
      return std::make_unique<F107Atmosphere>(*s.tables, flux);
    }
    case AtmosphereKind::exponential: {
      const auto& b = s.exponential;
      return std::make_unique<BandedAtmosphere>(
          b, fmt::format("single exponential atmosphere, scale height {:g} km", b.scale_height_m[0] / 1e3));
    }
  }
  throw std::logic_error("unknown atmosphere kind");
}

AtmosphereSpec activity_level_spec(const AtmosphereSpec& base, ActivityLevel level) {
  AtmosphereSpec s;
  s.kind = AtmosphereKind::activity_table;
  s.level = level;
  s.tables = base.tables;
  return s;
}

AtmosphereSpec cycle_spec(const AtmosphereSpec& base, const SolarCycle& cycle) {
  AtmosphereSpec s;
  s.kind = AtmosphereKind::f107;
  s.flux_source = FluxSource::solar_cycle;
  s.cycle = cycle;
  s.tables = base.tables;
  return s;
}

TetheredSystem make_system(const Settings& s, const Common& c, double L) {
  const Body& low = s.lower_body == LowerBody::sub ? c.sub : c.main;
  const Body& up = s.lower_body == LowerBody::sub ? c.main : c.sub;
  TetheredSystem sys;
  sys.upper_mass_kg = up.mass_kg;
  sys.lower_mass_kg = low.mass_kg;
  sys.upper_cd_area_m2 = up.drag_coefficient * up.drag_area_m2;
  sys.lower_cd_area_m2 = low.drag_coefficient * low.drag_area_m2;
  sys.tether_length_m = L;
  sys.tether_cd_width_m = s.drag_coefficient_tether * c.tether.diameter_m * c.tether.strands;
  return sys;
}

DecayOptions decay_options(const Settings& s, const Common& c) {
  DecayOptions o;
  o.reentry_altitude_m = s.reentry_altitude_m;
  o.mu_m3_s2 = constants::mu_earth_m3_s2;
  o.earth_radius_m = constants::earth_radius_m;
  o.relative_tolerance = s.relative_tolerance;
  if (s.corotating_atmosphere) {
    // Relative speed v − ω_E r cos i along the track (orbit-averaged to first order): F_D scales by its square.
    const double n = std::sqrt(constants::mu_earth_m3_s2 / std::pow(c.orbit.radius_m, 3));
    const double k = 1 - kEarthRotation_rad_s * std::cos(c.orbit.inclination_deg * constants::pi / 180) / n;
    o.drag_factor_scale = k * k;
  }
  return o;
}

double lifetime_days(const Settings& s, const Common& c, double L, const AtmosphereSpec& spec) {
  auto atm = make_atmosphere(spec);
  DecayOptions o = decay_options(s, c);
  o.record_history = false;
  return decay(make_system(s, c, L), *atm, c.orbit.altitude_m(), o).lifetime_s / constants::seconds_per_day;
}

double lifetime_days(const Settings& s, const Common& c, double L) { return lifetime_days(s, c, L, s.atmosphere); }

Settings parse_settings(JsonObject& section, const Common& common) {
  Settings s;
  JsonObject a = section.object("atmosphere");
  s.atmosphere = parse_atmosphere(a, common);
  s.drag_coefficient_tether = section.number_or("drag_coefficient_tether", 2.2, Bound::non_negative());
  s.reentry_altitude_m = section.number_or("reentry_altitude_km", 120.0, Bound::positive()) * 1e3;
  s.lower_body = section.choice_or("lower_body", {"sub", "main"}, "sub") == "sub" ? LowerBody::sub : LowerBody::main;
  s.corotating_atmosphere = section.boolean_or("corotating_atmosphere", false);
  const bool lengths_given = section.has("tether_lengths_m");
  const bool lengths_are_list = lengths_given && section.raw("tether_lengths_m").is_array();
  s.tether_lengths_m = parse_lengths(section, common);
  if (auto mc = section.optional_object("monte_carlo")) {
    s.monte_carlo.cases = static_cast<int>(mc->integer("cases", 1, 1000000));
    s.monte_carlo.seed = static_cast<std::uint64_t>(mc->integer_or("seed", 1, 0, (1LL << 53)));
    if (auto c = mc->optional_object("solar_cycle"))
      s.monte_carlo.cycle = parse_cycle(*c);
    else if (s.atmosphere.kind == AtmosphereKind::f107 && s.atmosphere.flux_source == FluxSource::solar_cycle)
      s.monte_carlo.cycle = s.atmosphere.cycle;
    mc->finish();
  }
  s.relative_tolerance = section.number_or("relative_tolerance", 1e-8, Bound::in_closed(1e-12, 1e-3));
  section.finish();

  // F10.7 beyond the table's levels is clamped to its end columns; say so rather than hide it.
  const double f_lo = level_f107_sfu(ActivityLevel::low), f_hi = level_f107_sfu(ActivityLevel::high_short_term);
  auto cycle_note = [&](const SolarCycle& c, const char* what) {
    if (c.min_sfu < f_lo || c.max_sfu > f_hi)
      s.flux_note += fmt::format("{} F10.7 {:g}–{:g} sfu exceeds the activity table's {:g}–{:g} sfu; clamped to its "
                                 "end columns. ",
                                 what, c.min_sfu, c.max_sfu, f_lo, f_hi);
  };
  if (s.atmosphere.kind == AtmosphereKind::f107 && s.atmosphere.flux_source == FluxSource::solar_cycle)
    cycle_note(s.atmosphere.cycle, "The solar cycle's");
  if (s.atmosphere.kind == AtmosphereKind::f107 && s.atmosphere.flux_source == FluxSource::space_weather_file) {
    const auto& f = s.atmosphere.series->f107_sfu;
    const auto outside = std::count_if(f.begin(), f.end(), [&](double x) { return x < f_lo || x > f_hi; });
    if (outside > 0)
      s.flux_note += fmt::format("{} of the {} F10.7 values in {} lie outside the activity table's {:g}–{:g} sfu; "
                                 "clamped to its end columns. ",
                                 outside, f.size(), s.atmosphere.series->file, f_lo, f_hi);
  }
  if (s.monte_carlo.cases > 0) cycle_note(s.monte_carlo.cycle, "The Monte Carlo cycle's");
  if (!s.flux_note.empty()) s.flux_note.pop_back();

  // Cross-field checks now, so run() meets no input error: something must feel drag, and every tether length's
  // extent must lie inside the atmosphere's valid range from the start to re-entry.
  const TetheredSystem sys0 = make_system(s, common, 0);
  if (sys0.upper_cd_area_m2 + sys0.lower_cd_area_m2 <= 0 && s.drag_coefficient_tether <= 0)
    section.fail("drag_coefficient_tether",
                 "no drag at all: the bodies' drag_coefficient·drag_area_m2 and the tether's Cd are all zero");
  auto atm = make_atmosphere(s.atmosphere);
  const double h0 = common.orbit.altitude_m();
  if (s.reentry_altitude_m < atm->min_altitude_m())
    section.fail("reentry_altitude_km", fmt::format("{:g} km is below the valid range of {} ({:g}–{:g} km)",
                                                    s.reentry_altitude_m / 1e3, atm->name(),
                                                    atm->min_altitude_m() / 1e3, atm->max_altitude_m() / 1e3));
  // Each length is checked where it came from: the list's element, or the mission's own /tether or /deployment.
  for (std::size_t i = 0; i <= s.tether_lengths_m.size(); ++i) {
    const bool own = i == s.tether_lengths_m.size();
    const double L = own ? common.deployed_length_m : s.tether_lengths_m[i];
    const std::string where = own || !lengths_given ? (common.deployed_length_source.empty() ? "/tether/length_m"
                                                                           : common.deployed_length_source)
                                  : section.path_of("tether_lengths_m") +
                                        (lengths_are_list ? fmt::format("/{}", i) : "");
    const TetheredSystem sys = make_system(s, common, L);
    // With L = 0 only the bodies can feel drag: B = 0 would make the decay rate infinite.
    if (!(sys.upper_cd_area_m2 + sys.lower_cd_area_m2 > 0) && !(L > 0 && sys.tether_cd_width_m > 0))
      throw InputError(fmt::format("{}: tether length {:g} m: no drag at all: the bodies' "
                                   "drag_coefficient·drag_area_m2 are zero and {}",
                                   where, L, L > 0 ? "the tether's Cd is zero" : "a zero-length tether has no drag"));
    if (h0 - sys.lower_offset_m() <= s.reentry_altitude_m)
      throw InputError(fmt::format("{}: tether length {:g} m: the lower end starts at {:.1f} km, at or below the "
                                   "re-entry altitude {:g} km",
                                   where, L, (h0 - sys.lower_offset_m()) / 1e3, s.reentry_altitude_m / 1e3));
    if (h0 + sys.upper_offset_m() > atm->max_altitude_m())
      throw InputError(fmt::format("{}: tether length {:g} m: the upper end starts at {:.1f} km, above the valid "
                                   "range of {} ({:g}–{:g} km)",
                                   where, L, (h0 + sys.upper_offset_m()) / 1e3, atm->name(),
                                   atm->min_altitude_m() / 1e3, atm->max_altitude_m() / 1e3));
  }
  if (s.monte_carlo.cases > 0) {
    // The Monte Carlo drives the activity table by F10.7: it must cover the mission's configuration.
    const ExponentialBands& tab = s.atmosphere.tables->activity[0];
    const TetheredSystem sys = make_system(s, common, common.deployed_length_m);
    if (h0 + sys.upper_offset_m() > tab.max_altitude_m || s.reentry_altitude_m < tab.min_altitude_m())
      section.fail("monte_carlo", fmt::format("the solar-cycle Monte Carlo uses the activity table ({:g}–{:g} km), "
                                              "which does not cover {:.1f} km to {:g} km",
                                              tab.min_altitude_m() / 1e3, tab.max_altitude_m / 1e3,
                                              (h0 + sys.upper_offset_m()) / 1e3, s.reentry_altitude_m / 1e3));
  }
  return s;
}

double quantile_sorted(const std::vector<double>& v, double p) {
  if (v.empty()) return 0;
  const double x = p * static_cast<double>(v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(x));
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (x - static_cast<double>(i)) * (v[i + 1] - v[i]);
}

Result run(const Settings& s, const Common& c) {
  Result r;
  r.flux_note = s.flux_note;
  const double L = c.deployed_length_m;
  r.tether_length_m = L;
  {
    auto atm = make_atmosphere(s.atmosphere);
    r.atmosphere_name = atm->name();
    const DecayResult d = decay(make_system(s, c, L), *atm, c.orbit.altitude_m(), decay_options(s, c));
    r.lifetime_days = d.lifetime_s / constants::seconds_per_day;
    for (std::size_t i = 0; i < d.time_s.size(); ++i) {
      r.time_days.push_back(d.time_s[i] / constants::seconds_per_day);
      r.cm_altitude_km.push_back(d.cm_altitude_m[i] / 1e3);
      r.lower_altitude_km.push_back(d.lower_altitude_m[i] / 1e3);
    }
  }

  const std::size_t n = s.tether_lengths_m.size();
  r.by_length.resize(n);
  parallel_for(n, [&](std::size_t i) {
    r.by_length[i] = {s.tether_lengths_m[i], lifetime_days(s, c, s.tether_lengths_m[i])};
  });

  // Bands and the paper comparison need the activity table to cover every configuration.
  static const double paper_length_m[] = {20000, 100000}, paper_days[] = {450, 60};
  const ExponentialBands& tab = s.atmosphere.tables->activity[0];
  const double h0 = c.orbit.altitude_m();
  auto covered = [&](double length) {
    const TetheredSystem sys = make_system(s, c, length);
    return h0 + sys.upper_offset_m() <= tab.max_altitude_m && s.reentry_altitude_m >= tab.min_altitude_m() &&
           h0 - sys.lower_offset_m() > s.reentry_altitude_m;
  };
  bool bands_ok = covered(L);
  for (double x : s.tether_lengths_m) bands_ok = bands_ok && covered(x);
  if (bands_ok) {
    r.bands.resize(kActivityLevels);
    for (int l = 0; l < kActivityLevels; ++l) {
      r.bands[l].level = static_cast<ActivityLevel>(l);
      r.bands[l].by_length.resize(n);
    }
    const std::size_t per = n + 1;
    parallel_for(kActivityLevels * per, [&](std::size_t k) {
      const int l = static_cast<int>(k / per);
      const std::size_t j = k % per;
      const AtmosphereSpec spec = activity_level_spec(s.atmosphere, static_cast<ActivityLevel>(l));
      if (j == n)
        r.bands[l].lifetime_days = lifetime_days(s, c, L, spec);
      else
        r.bands[l].by_length[j] = {s.tether_lengths_m[j], lifetime_days(s, c, s.tether_lengths_m[j], spec)};
    });
  } else {
    r.bands_note = fmt::format(
        "activity bands not computed: the orbit ({:.0f} km), tether extent or re-entry altitude lies outside the "
        "activity table's {:g}–{:g} km",
        h0 / 1e3, tab.min_altitude_m() / 1e3, tab.max_altitude_m / 1e3);
  }
  if (covered(paper_length_m[0]) && covered(paper_length_m[1])) {
    r.paper.resize(2);
    Common one = c;
    one.tether.strands = 1;
    for (std::size_t i = 0; i < 2; ++i) {
      r.paper[i].length_m = paper_length_m[i];
      r.paper[i].paper_days = paper_days[i];
    }
    // Each task writes only its own (length, strands, level) slot.
    parallel_for(4 * kActivityLevels, [&](std::size_t k) {
      const std::size_t i = (k / kActivityLevels) % 2;
      const bool single = k >= 2 * kActivityLevels;
      const int l = static_cast<int>(k % kActivityLevels);
      const AtmosphereSpec spec = activity_level_spec(s.atmosphere, static_cast<ActivityLevel>(l));
      if (single)
        r.paper[i].one_strand_by_level_days[l] = lifetime_days(s, one, paper_length_m[i], spec);
      else
        r.paper[i].by_level_days[l] = lifetime_days(s, c, paper_length_m[i], spec);
    });
  }

  // parse_settings has checked that the activity table covers the mission's configuration when cases > 0.
  if (s.monte_carlo.cases > 0) {
    MonteCarloResult mc;
    mc.cases = s.monte_carlo.cases;
    mc.seed = s.monte_carlo.seed;
    mc.cycle = s.monte_carlo.cycle;
    const std::size_t m = static_cast<std::size_t>(mc.cases);
    mc.start_phase.resize(m);
    mc.lifetime_days.resize(m);
    parallel_for(m, [&](std::size_t i) {
      // Case i's phase depends on (seed, i) only: any case reruns alone, whatever the thread count.
      const std::uint64_t z = dtes::splitmix64(mc.seed ^ dtes::splitmix64(static_cast<std::uint64_t>(i)));
      SolarCycle cyc = mc.cycle;
      cyc.start_phase = static_cast<double>(z >> 11) * 0x1.0p-53;
      mc.start_phase[i] = cyc.start_phase;
      mc.lifetime_days[i] = lifetime_days(s, c, L, cycle_spec(s.atmosphere, cyc));
    });
    std::vector<double> sorted = mc.lifetime_days;
    std::sort(sorted.begin(), sorted.end());
    mc.median_days = quantile_sorted(sorted, 0.5);
    mc.p05_days = quantile_sorted(sorted, 0.05);
    mc.p95_days = quantile_sorted(sorted, 0.95);
    mc.mean_days = std::accumulate(sorted.begin(), sorted.end(), 0.0) / static_cast<double>(m);
    mc.min_days = sorted.front();
    mc.max_days = sorted.back();
    r.monte_carlo = std::move(mc);
  }
  return r;
}

nlohmann::json to_json(const Result& r) {
  using nlohmann::json;
  json j;
  j["atmosphere"] = r.atmosphere_name;
  j["tether_length_m"] = r.tether_length_m;
  j["lifetime_days"] = r.lifetime_days;
  j["by_length"] = json::array();
  for (const auto& x : r.by_length) j["by_length"].push_back({{"length_m", x.length_m}, {"lifetime_days", x.lifetime_days}});
  j["bands"] = json::array();
  for (const auto& b : r.bands) {
    json bl = json::array();
    for (const auto& x : b.by_length) bl.push_back({{"length_m", x.length_m}, {"lifetime_days", x.lifetime_days}});
    j["bands"].push_back({{"level", level_name(b.level)},
                          {"f107_sfu", level_f107_sfu(b.level)},
                          {"lifetime_days", b.lifetime_days},
                          {"by_length", bl}});
  }
  if (!r.bands_note.empty()) j["bands_note"] = r.bands_note;
  if (!r.flux_note.empty()) j["flux_note"] = r.flux_note;
  j["paper_comparison"] = json::array();
  for (const auto& p : r.paper) {
    json lv;
    for (int l = 0; l < kActivityLevels; ++l) lv[level_name(static_cast<ActivityLevel>(l))] = p.by_level_days[l];
    json one;
    for (int l = 0; l < kActivityLevels; ++l) one[level_name(static_cast<ActivityLevel>(l))] = p.one_strand_by_level_days[l];
    j["paper_comparison"].push_back({{"length_m", p.length_m},
                                     {"paper_days", p.paper_days},
                                     {"by_level_days", lv},
                                     {"one_strand_by_level_days", one}});
  }
  if (r.monte_carlo) {
    const auto& m = *r.monte_carlo;
    j["monte_carlo"] = {{"cases", m.cases},
                        {"seed", m.seed},
                        {"cycle", {{"min_sfu", m.cycle.min_sfu}, {"max_sfu", m.cycle.max_sfu},
                                   {"period_years", m.cycle.period_years}}},
                        {"median_days", m.median_days},
                        {"p05_days", m.p05_days},
                        {"p95_days", m.p95_days},
                        {"mean_days", m.mean_days},
                        {"min_days", m.min_days},
                        {"max_days", m.max_days},
                        {"start_phase", m.start_phase},
                        {"lifetime_days", m.lifetime_days}};
  } else {
    j["monte_carlo"] = nullptr;
  }
  j["history"] = {{"time_days", r.time_days}, {"cm_altitude_km", r.cm_altitude_km},
                  {"lower_altitude_km", r.lower_altitude_km}};
  return j;
}

}  // namespace dtes::lifetime
