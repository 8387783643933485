// Parsing and validating the mission's /lifetime section (settings); the physics is in lifetime.cpp.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "dtes/constants.hpp"
#include "dtes/error.hpp"
#include "dtes/geodesy.hpp"
#include "dtes/integers.hpp"
#include "dtes/io.hpp"
#include "dtes/lifetime/lifetime.hpp"
#include "parsed_file_cache.hpp"
#include "atmosphere_parsing.hpp"
#include "settings_doc.hpp"

namespace dtes::lifetime {

namespace {

// The JSON spellings of an enum's name table, for JsonObject::choice (its index is the enum value).
template <std::size_t N>
std::vector<std::string> choices(const std::array<std::string_view, N>& names) {
  return {names.begin(), names.end()};
}
template <class Enum>
Enum index_in(const std::vector<std::string>& options, const std::string& chosen) {
  return static_cast<Enum>(std::find(options.begin(), options.end(), chosen) - options.begin());
}

std::vector<double> parse_lengths(JsonObject& s, const Common& common) {
  if (!s.has("tether_lengths_m")) return {common.deployed_length_m};
  const nlohmann::json& v = s.raw("tether_lengths_m", doc::tether_lengths_m);
  if (v.is_object()) {
    JsonObject r(v, s.path_of("tether_lengths_m"));
    const double from = r.number("from", Bound::non_negative(), doc::lengths_from);
    const double to = r.number("to", Bound::non_negative(), doc::lengths_to);
    const long long count = r.integer("count", 1, 100000, doc::lengths_count);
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

std::shared_ptr<const FluxSeries> space_weather_series(const std::string& file, const std::string& column,
                                                       const std::string& start) {
  static ParsedFileCache<FluxSeries> cache(8);
  return cache.get(file, column + '\n' + start,
                   [&] { return parse_space_weather(io::read_file(file), file, column, start); });
}

SolarCycle parse_solar_cycle(JsonObject o, Bound sfu) {
  // "model": "record" (the observed-record cycle, MODEL.md §15; the default unless a sinusoid's parameter is given)
  // or "sinusoid" (the named alternative: min_sfu, max_sfu, period_years, defaults 70, 200, 11).
  const bool sine_keys = o.has("min_sfu") || o.has("max_sfu") || o.has("period_years");
  const std::string model = o.choice_or("model", {"record", "sinusoid"}, sine_keys ? "sinusoid" : "record", doc::cycle_model);
  if (model == "record") {
    if (sine_keys)
      o.fail(o.has("min_sfu") ? "min_sfu" : o.has("max_sfu") ? "max_sfu" : "period_years",
             "only used with \"model\": \"sinusoid\" (the record cycle takes its levels and length from the "
             "observed cycles)");
    SolarCycle c = record_cycle(o.number_or("start_phase", 0.0, Bound::in_closed(0, 1), doc::cycle_start_phase));
    o.finish();
    return c;
  }
  SolarCycle c;
  c.min_sfu = o.number_or("min_sfu", c.min_sfu, sfu, doc::cycle_min_sfu);
  c.max_sfu = o.number_or("max_sfu", c.max_sfu, sfu, doc::cycle_max_sfu);
  if (c.max_sfu < c.min_sfu)
    o.fail("max_sfu", fmt::format("must be ≥ min_sfu = {:g}, got {:g}", c.min_sfu, c.max_sfu));
  c.period_years = o.number_or("period_years", c.period_years, Bound::positive(), doc::cycle_period_years);
  c.start_phase = o.number_or("start_phase", c.start_phase, Bound::in_closed(0, 1), doc::cycle_start_phase);
  o.finish();
  return c;
}

namespace {

// /lifetime/end_of_mission_utc or mission_duration_days: the end of the mission the disposal rules count from.
void parse_end_of_mission(JsonObject& section, const std::optional<MissionDays>& elsewhere, Settings& s) {
  const double mission_days = section.number_or("mission_duration_days", 0.0, Bound::non_negative(), doc::mission_duration_days);
  if (section.has("end_of_mission_utc")) {
    const std::string eom = section.string("end_of_mission_utc", doc::end_of_mission_utc);
    const auto t = parse_utc(eom);
    if (!t)
      section.fail("end_of_mission_utc",
                   fmt::format("expected an ISO 8601 UTC date or date-time (YYYY-MM-DD or YYYY-MM-DDTHH:MM:SSZ), got "
                               "\"{}\"",
                               eom));
    if (*t < s.epoch_unix_s)
      section.fail("end_of_mission_utc", fmt::format("{} is before the epoch {}", eom, format_utc_date(s.epoch_unix_s)));
    if (section.has("mission_duration_days"))
      section.fail("mission_duration_days", "give end_of_mission_utc or mission_duration_days, not both");
    s.end_of_mission_unix_s = *t;
    s.end_of_mission_source = section.path_of("end_of_mission_utc");
  } else if (!section.has("mission_duration_days") && elsewhere) {
    s.end_of_mission_unix_s = s.epoch_unix_s + elsewhere->days * constants::seconds_per_day;
    s.end_of_mission_source = fmt::format("epoch + {:g} days ({}; /lifetime/mission_duration_days not given)",
                                          elsewhere->days, elsewhere->path);
  } else {
    s.end_of_mission_unix_s = s.epoch_unix_s + mission_days * constants::seconds_per_day;
    s.end_of_mission_source = fmt::format("epoch + {:g} days ({})", mission_days,
                                          section.has("mission_duration_days") ? section.path_of("mission_duration_days")
                                                                               : "mission_duration_days default 0");
  }
}

// The forecast basis's default draws: 200 on the tabulated atmosphere, kForecastCases on a dearer model (NRLMSISE-00,
// ≈ 100× a tabulated decay).
int forecast_cases(const AtmosphereSpec& spec) { return relative_decay_cost(spec) > 1 ? kForecastCases : 200; }

// The atmosphere of the space_weather and forecast bases: the mission's own when it follows a dated space-weather
// file, else the basis's model, NRLMSISE-00, with its defaults and the shipped file (its epoch errors name
// /orbit/epoch_utc).
AtmosphereSpec weather_spec(const std::string& where, const Common& common, const Settings& s) {
  const AtmosphereSpec& a = s.atmosphere;
  if (space_weather_file(a)) return a;
  const nlohmann::json none = nlohmann::json::object();
  JsonObject defaults(none, where);
  AtmosphereSpec spec{Nrlmsise00Spec::parse(defaults, {common, s.epoch_unix_s}), a.tables};
  use_geodetic_heights(spec, s.height_reference == HeightReference::geodetic);
  return spec;
}

// The activity table covers the mission's configuration from the start to re-entry (as the Monte Carlo needs).
bool table_covers(const Common& common, const Settings& s) {
  const ExponentialBands& tab = s.atmosphere.tables->activity[0];
  const TetheredSystem sys = make_system(s, common, common.deployed_length_m);
  const double top = s.height_offsets_m.empty() ? 0.0 : *std::max_element(s.height_offsets_m.begin(),
                                                                           s.height_offsets_m.end());
  return common.orbit.apogee_altitude_m() + sys.upper_offset_m() + top <= tab.max_altitude_m &&
         s.reentry_altitude_m - s.mean_height_offset_m >= tab.min_altitude_m();
}

// The forecast basis's atmosphere: the mission's own on its dated file (NRLMSISE-00); else, where the activity table covers the
// orbit, the table driven by the shipped file's 81-day mean F10.7 from the epoch and the record cycle after it (the
// same table the random-phase Monte Carlo drives); else NRLMSISE-00 with its defaults on the shipped file.
AtmosphereSpec forecast_spec(const std::string& where, const Common& common, const Settings& s) {
  const AtmosphereSpec& a = s.atmosphere;
  if (space_weather_file(a) || !table_covers(common, s)) return weather_spec(where, common, s);
  F107Spec table;
  table.source = FluxSource::forecast;
  auto series = std::make_shared<FluxSeries>(*space_weather_series(
      io::data_file("lifetime/space_weather/SW-All.csv").string(), "F10.7_OBS_CENTER81", format_utc_date(s.epoch_unix_s)));
  series->file = "the shipped SW-All.csv (CelesTrak, snapshot 2026-04)";  // named, not the install path
  table.series = series;
  table.cycle = record_cycle();
  return {table, a.tables};
}

// The default basis (issue #21 item 2): "forecast" when the epoch lies in the space-weather file, else "monte_carlo".
void default_compliance_basis(const Common& common, Settings& s) {
  const AtmosphereSpec& a = s.atmosphere;
  const auto own = space_weather_file(a);
  if (const auto model = weather_model(a); model && !own) {  // constant weather or a stated cycle: nothing dated
    s.compliance_basis_source = fmt::format("default (the {} atmosphere has no space-weather file)", *model);
    return;
  }
  if (!common.orbit.epoch_unix_s) {
    s.compliance_basis_source = "default (no /orbit/epoch_utc: the verdicts cannot follow the space weather)";
    return;
  }
  const auto table = own ? own : shipped_space_weather_table();
  const auto day = static_cast<long long>(std::floor(s.epoch_unix_s / 86400.0));
  if (day - 1 < table->day.front() || day > table->day.back()) {
    s.compliance_basis_source = fmt::format("default (the epoch {} is outside the space-weather file, {} to {})",
                                            format_utc_date(s.epoch_unix_s), table->first_date, table->last_date);
    return;
  }
  s.compliance_basis = ComplianceBasis::forecast;
  s.compliance_basis_source = "default (the epoch lies in the space-weather file)";
  s.compliance_weather_spec = forecast_spec("/orbit/epoch_utc", common, s);
  s.compliance_cases = forecast_cases(*s.compliance_weather_spec);
}

// /lifetime/compliance: the basis, its cases and percentile, the cut draws.
void parse_compliance(JsonObject& cp, const Common& common, Settings& s) {
  const std::vector<std::string> bases = choices(kComplianceBasisNames);
  s.compliance_basis = index_in<ComplianceBasis>(
      bases, cp.choice_or("basis", bases, std::string(kComplianceBasisNames[static_cast<std::size_t>(s.compliance_basis)]),
                          doc::compliance_basis));
  const bool esa = s.compliance_basis == ComplianceBasis::esa_essb;
  s.compliance_cases = static_cast<int>(cp.integer_or("cases", esa ? 24 : s.compliance_cases, esa ? 4 : 1, 1000000, doc::compliance_cases));
  if (esa && cp.has("percentile"))
    cp.fail("percentile", "not used with basis \"esa_essb\" (the ESA method keeps the worst case over the start "
                          "epochs)");
  if (s.compliance_basis == ComplianceBasis::space_weather) {
    for (const char* key : {"percentile", "cases"})
      if (cp.has(key))
        cp.fail(key, "not used with basis \"space_weather\" (one deterministic decay under the space-weather "
                     "file; percentile and cases belong to basis \"monte_carlo\")");
  }
  if (cp.has("basis")) s.compliance_basis_source = cp.path_of("basis");
  if (s.compliance_basis == ComplianceBasis::space_weather)
    s.compliance_weather_spec = weather_spec(cp.path_of("basis"), common, s);
  if (s.compliance_basis == ComplianceBasis::forecast && cp.has("basis")) {
    s.compliance_weather_spec = forecast_spec(cp.path_of("basis"), common, s);
    if (!cp.has("cases")) s.compliance_cases = forecast_cases(*s.compliance_weather_spec);
  }
  s.compliance_percentile = cp.number_or("percentile", 0.95, Bound::in_closed(0.5, 1), doc::compliance_percentile);
  // Cut draws per atmosphere case; absent (0): the basis's default (compliance.cpp basis_cases).
  s.severed_cut_positions = static_cast<int>(cp.integer_or("cut_positions", 0, 1, 1000, doc::cut_positions));
  cp.finish();
}

// F10.7 beyond the table's levels is clamped to its end columns: the note that says so rather than hide it.
std::string flux_notes(const Settings& s) {
  std::string note = clamp_note(s.atmosphere);
  if (s.monte_carlo.cases > 0) note += cycle_clamp_note(s.monte_carlo.cycle, "The Monte Carlo cycle's");
  if (!note.empty()) note.pop_back();
  return note;
}

// Cross-field checks at parse time, so run() meets no input error: something must feel drag, and every tether
// length's extent must lie inside the atmosphere's valid range from the start to re-entry.
void check_ranges(JsonObject& section, const Common& common, const Settings& s, bool lengths_given,
                  bool lengths_are_list) {
  const TetheredSystem sys0 = make_system(s, common, 0);
  if (sys0.upper_cd_area_m2 + sys0.lower_cd_area_m2 <= 0 && s.drag_coefficient_tether <= 0)
    section.fail("drag_coefficient_tether",
                 "no drag at all: the bodies' drag_coefficient·drag_area_m2 and the tether's Cd are all zero");
  auto atm = make_orbit_atmosphere(s, s.atmosphere);
  // An eccentric orbit: the lower end is checked at perigee, the upper end at apogee.
  const double h_low0 = common.orbit.perigee_altitude_m(), h_up0 = common.orbit.apogee_altitude_m();
  const std::string orbit_where = common.orbit.eccentricity > 0 ? "/orbit/perigee_altitude_km: " : "";
  const std::string apogee_where = common.orbit.eccentricity > 0 ? "/orbit/apogee_altitude_km: " : "";
  if (s.reentry_altitude_m - s.mean_height_offset_m < atm->min_altitude_m())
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
    if (h_low0 - sys.lower_offset_m() + s.mean_height_offset_m <= s.reentry_altitude_m)
      throw InputError(fmt::format("{}{}: tether length {:g} m: the lower end starts at {:.1f} km{}, at or below the "
                                   "re-entry altitude {:g} km",
                                   orbit_where, where, L, (h_low0 - sys.lower_offset_m() + s.mean_height_offset_m) / 1e3,
                                   orbit_where.empty() ? "" : " at perigee", s.reentry_altitude_m / 1e3));
    if (h_up0 + sys.upper_offset_m() > atm->max_altitude_m())
      throw InputError(fmt::format("{}{}: tether length {:g} m: the upper end starts at {:.1f} km{}, above the valid "
                                   "range of {} ({:g}–{:g} km)",
                                   apogee_where, where, L, (h_up0 + sys.upper_offset_m()) / 1e3,
                                   apogee_where.empty() ? "" : " at apogee", atm->name(),
                                   atm->min_altitude_m() / 1e3, atm->max_altitude_m() / 1e3));
  }
  if (s.monte_carlo.cases > 0) {
    // The Monte Carlo drives the activity table by F10.7: it must cover the mission's configuration.
    const ExponentialBands& tab = s.atmosphere.tables->activity[0];
    const TetheredSystem sys = make_system(s, common, common.deployed_length_m);
    const double top = s.height_offsets_m.empty() ? 0.0 : *std::max_element(s.height_offsets_m.begin(),
                                                                             s.height_offsets_m.end());
    if (h_up0 + sys.upper_offset_m() + top > tab.max_altitude_m ||
        s.reentry_altitude_m - s.mean_height_offset_m < tab.min_altitude_m())
      section.fail("monte_carlo", fmt::format("the solar-cycle Monte Carlo uses the activity table ({:g}–{:g} km), "
                                              "which does not cover {:.1f} km to {:g} km",
                                              tab.min_altitude_m() / 1e3, tab.max_altitude_m / 1e3,
                                              (h_up0 + sys.upper_offset_m()) / 1e3, s.reentry_altitude_m / 1e3));
  }
}

// Issue #28 item 7: refuse at validate a run above 12 CPU-hours. Decays counted (Monte Carlo cases, lengths, the
// compliance draws' intact decay per case and two pieces per draw) at ≈ 20 ms CPU each on the tabulated atmospheres
// (measured: the baseline lifetime run, ≈ 830 decays in 17.6 s CPU), times the kind's kRelativeDecayCost (100 on
// NRLMSISE-00).
void check_run_size(JsonObject& section, const Settings& s) {
  constexpr double kTabulatedDecay_s = 0.02, kBound_s = 12 * 3600.0;
  const double per = kTabulatedDecay_s * relative_decay_cost(s.atmosphere);
  const double cut = s.severed_cut_positions > 0 ? s.severed_cut_positions : 20;
  const double draws = static_cast<double>(s.compliance_cases) * (1 + 2 * cut);
  const double cost = per * (static_cast<double>(s.monte_carlo.cases) + static_cast<double>(s.tether_lengths_m.size())) +
                      kTabulatedDecay_s * (s.compliance_weather_spec ? relative_decay_cost(*s.compliance_weather_spec) : 1) * draws;
  if (cost > kBound_s)
    section.fail(s.severed_cut_positions > 0 || s.compliance_cases > 1000 ? "compliance"
                 : s.monte_carlo.cases > 0                                ? "monte_carlo"
                                                                          : "tether_lengths_m",
                 fmt::format("this run would take ≈ {:.0f} CPU-hours ({:.3g} decays of ≈ {:g} s each: Monte Carlo "
                             "cases, tether lengths, and the compliance draws' intact decay per case and two pieces "
                             "per draw), above the 12-hour bound: reduce monte_carlo.cases, compliance.cases, "
                             "compliance.cut_positions or tether_lengths_m.count",
                             cost / 3600, cost / per, per));
}

}  // namespace

Settings parse_settings(JsonObject& section, const Common& common, const std::optional<MissionDays>& mission_days) {
  Settings s;
  // Epoch: the orbit's, else the paper's year (stated in the output).
  if (common.orbit.epoch_unix_s) {
    s.epoch_unix_s = *common.orbit.epoch_unix_s;
  } else {
    s.epoch_unix_s = *parse_utc(kAssumedEpochUtc);
    s.epoch_note = fmt::format("/orbit/epoch_utc not given: {} assumed (the paper's year, AAS 97-406); every date "
                               "and verdict below assumes it",
                               kAssumedEpochUtc);
  }
  JsonObject a = section.object("atmosphere", doc::atmosphere);
  s.atmosphere = parse_atmosphere(a, {common, s.epoch_unix_s});
  // The long-range cycle of the Monte Carlo and of the compliance basis: the atmosphere's own solar_cycle, else the
  // observed-record cycle (MODEL.md §15); /lifetime/monte_carlo/solar_cycle overrides it.
  const std::optional<SolarCycle> own_cycle = own_solar_cycle(s.atmosphere);
  s.monte_carlo.cycle = own_cycle ? *own_cycle : record_cycle();
  const std::vector<std::string> refs = choices(kHeightReferenceNames);
  s.height_reference = index_in<HeightReference>(
      refs, section.choice_or("height_reference", refs, std::string(kHeightReferenceNames[0]), doc::height_reference));
  if (s.height_reference == HeightReference::geodetic) {
    s.height_offsets_m = geodesy::geodetic_height_offsets_m(common.orbit.radius_m,
                                                            common.orbit.inclination_deg * constants::pi / 180);
    for (double d : s.height_offsets_m) s.mean_height_offset_m += d / static_cast<double>(s.height_offsets_m.size());
    use_geodetic_heights(s.atmosphere, true);  // a kind that averages the orbit's latitudes itself (make_orbit_atmosphere)
  }
  s.horizon_years = section.number_or("horizon_years", s.horizon_years, Bound::in_closed(30, 100000), doc::horizon_years);
  parse_end_of_mission(section, mission_days, s);
  s.drag_coefficient_tether = section.number_or("drag_coefficient_tether", 2.2, Bound::non_negative(), doc::drag_coefficient_tether);
  s.reentry_altitude_m = section.number_or("reentry_altitude_km", 120.0, Bound::positive(), doc::reentry_altitude_km) * 1e3;
  const std::vector<std::string> bodies = choices(kLowerBodyNames);
  s.lower_body = index_in<LowerBody>(bodies, section.choice_or("lower_body", bodies, std::string(name_of(LowerBody::sub)), doc::lower_body));
  s.corotating_atmosphere = section.boolean_or("corotating_atmosphere", false, doc::corotating_atmosphere);
  const bool lengths_given = section.has("tether_lengths_m");
  const bool lengths_are_list = lengths_given && section.raw("tether_lengths_m", doc::tether_lengths_m).is_array();
  s.tether_lengths_m = parse_lengths(section, common);
  if (auto mc = section.optional_object("monte_carlo", doc::monte_carlo)) {
    // One case has no spread: its 5 / 50 / 95 % lines were one lifetime, drawn as a distribution.
    s.monte_carlo.cases = static_cast<int>(mc->integer("cases", 2, 1000000, doc::mc_cases));
    s.monte_carlo.seed = static_cast<std::uint64_t>(mc->integer_or("seed", 1, 0, static_cast<long long>(kMaxSeed), doc::mc_seed));
    if (auto c = mc->optional_object("solar_cycle", doc::mc_solar_cycle)) s.monte_carlo.cycle = parse_solar_cycle(*c, Bound::positive());
    mc->finish();
  }
  // After the bodies, lengths and re-entry altitude: the default basis checks the activity table's coverage.
  auto cp = section.optional_object("compliance", doc::compliance);
  if (!cp || !cp->has("basis")) default_compliance_basis(common, s);
  if (cp) parse_compliance(*cp, common, s);
  s.relative_tolerance = section.number_or("relative_tolerance", 1e-8, Bound::in_closed(1e-12, 1e-3), doc::relative_tolerance);
  section.finish();

  s.flux_note = flux_notes(s);
  check_run_size(section, s);
  check_ranges(section, common, s, lengths_given, lengths_are_list);
  return s;
}

}  // namespace dtes::lifetime
