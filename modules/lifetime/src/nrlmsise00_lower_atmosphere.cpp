// NRLMSISE-00 entry point (the reference's GTD7 / GTD7D) and the atmosphere below 72.5 km: a fully mixed
// atmosphere in hydrostatic equilibrium whose temperature is a spline through middle-atmosphere nodes (72.5, 55,
// 45, 32.5 km) and lower-atmosphere nodes (32.5, 20, 15, 10, 0 km), anchored to the thermosphere's mixed N₂ at
// 72.5 km, with a linear transition to the thermosphere's composition between 62.5 and 72.5 km.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <atomic>
#include <memory>
#include <optional>
#include <stdexcept>

#include "dtes/error.hpp"
#include "nrlmsise00_column.hpp"

namespace dtes::lifetime::nrlmsise00 {
namespace {

using namespace detail;

constexpr double kThermosphereBottom = 72.5;  // km: GTS7 is valid above, the mixed lower atmosphere below
constexpr double kFullMixingTop = 62.5;       // km: below, the composition is the ground mixing ratios

void require_in(double value, double lo, double hi, const char* field) {
  if (!(value >= lo && value <= hi))
    throw InputError(fmt::format("NRLMSISE-00 input {}: expected a number in [{}, {}], got {}", field, lo, hi, value));
}

void validate(const Inputs& in, const Switches& switches) {
  if (in.day_of_year < 1 || in.day_of_year > 366)
    throw InputError(fmt::format("NRLMSISE-00 input day_of_year: expected an integer in [1, 366], got {}",
                                 in.day_of_year));
  require_in(in.ut_s, 0.0, 86400.0, "ut_s");
  require_in(in.altitude_km, 0.0, kMaxAltitudeKm, "altitude_km");
  require_in(in.latitude_deg, -90.0, 90.0, "latitude_deg");
  require_in(in.longitude_deg, -360.0, 360.0, "longitude_deg");
  if (in.local_solar_time_h) require_in(*in.local_solar_time_h, 0.0, 24.0, "local_solar_time_h");
  // F10.7 below 0 or Ap outside 0–400 is not a solar or geomagnetic state; the model was fitted within these.
  if (!(in.f107_sfu > 0 && in.f107_sfu <= 1000))
    throw InputError(fmt::format("NRLMSISE-00 input f107_sfu: expected a number in (0, 1000], got {}", in.f107_sfu));
  if (!(in.f107a_sfu > 0 && in.f107a_sfu <= 1000))
    throw InputError(
        fmt::format("NRLMSISE-00 input f107a_sfu: expected a number in (0, 1000], got {}", in.f107a_sfu));
  require_in(in.ap_daily, 0.0, 400.0, "ap_daily");
  if (in.ap_history)
    for (std::size_t i = 0; i < in.ap_history->size(); ++i)
      require_in((*in.ap_history)[i], 0.0, 400.0, fmt::format("ap_history[{}]", i).c_str());
  for (int i = 0; i < 24; ++i) {
    const int v = switches[i];
    const bool ok = i == 9 ? (v >= -1 && v <= 1) : (v >= 0 && v <= 2);
    if (!ok)
      throw InputError(fmt::format("NRLMSISE-00 switch {}: expected {}, got {}", i, i == 9 ? "-1, 0 or 1" : "0, 1 or 2",
                                   v));
  }
  if (switches[9] == -1 && !in.ap_history)
    throw InputError("NRLMSISE-00 input ap_history: switch 9 = -1 needs the 7-element 3-hourly ap history");
}

// Temperature and mixed density below 72.5 km (the reference's DENSM), from the density d0 at 72.5 km of a gas of
// mean mass xm: hydrostatic, n T constant apart from the weight of the column above.
struct MixedPoint {
  double temperature_K, density;
};
MixedPoint mixed_atmosphere(double z, double d0, double xm, const NodeProfile& middle, const NodeProfile* lower) {
  const NodeProfile::Point m = middle.at(std::max(z, 32.5));
  MixedPoint out{m.temperature_K, d0 * (middle.top_temperature_K() / m.temperature_K) *
                                      std::exp(-std::min(xm * m.exponent_per_amu, 50.0))};
  if (z < 32.5) {
    const NodeProfile::Point l = lower->at(z);
    out.temperature_K = l.temperature_K;
    out.density *= (lower->top_temperature_K() / l.temperature_K) * std::exp(-std::min(xm * l.exponent_per_amu, 50.0));
  }
  return out;
}

}  // namespace

Switches default_switches() {
  Switches s;
  s.fill(1);
  return s;
}

double local_solar_time_h(double ut_s, double longitude_deg) {
  const double lst = std::fmod(ut_s / 3600.0 + longitude_deg / 15.0, 24.0);
  return lst < 0 ? lst + 24.0 : lst;
}

namespace {

// The reference's switches as used with inputs `in`: the history is used unless switch 9 turns geomagnetic activity
// off.
const std::array<double, 7>* history_used(const Inputs& in, const Switches& switches) {
  return in.ap_history && switches[9] != 0 ? &*in.ap_history : nullptr;
}

void prepare(Column::Impl& p, const Inputs& in, const Switches& switches, const Coefficients& c,
             const DriverNeeds& need, const DayPhases& day) {
  p.in = in;
  p.c = &c;
  p.day = &day;
  const std::array<double, 7>* history = history_used(p.in, switches);
  Switches effective = switches;
  if (history) effective[9] = -1;
  p.sw = switch_factors(effective);
  const double lst = in.local_solar_time_h ? *in.local_solar_time_h : local_solar_time_h(in.ut_s, in.longitude_deg);
  p.at = make_situation(p.in, lst, history);
  p.g = gravity_at_latitude(p.sw.main[2] == 0 ? 45.0 : in.latitude_deg);  // switch 2 off: no latitude
  const auto place = place_phases(c, p.at, history != nullptr);
  const auto weather = weather_phases(c, in.ap_daily);
  p.drivers = thermosphere_drivers(p.at, p.sw, c, Phases{day, place, weather}, p.activity, need);
}

// The regime of one altitude (as the reference evaluates it: only the variations that matter there).
DriverNeeds needs_at(double z, const Coefficients& c) {
  const double zt = std::max(z, kThermosphereBottom);
  return DriverNeeds{zt > c.pdl[1][15], zt > kThermosphereBottom, zt < 300.0};
}

// The column's regime profiles for the thermosphere at z (72.5 km and above): the regimes are 72.5 km itself,
// up to za, up to 300 km, up to 450 km (the highest mixing top) and above; each is built for the lowest altitude of
// its range, so it serves every altitude in it (thermosphere() checks the regime and builds its own otherwise).
const RegimeProfiles* column_regime(const Column::Impl& p, double z) {
  if (!p.shares_regimes) return nullptr;
  const double z_a = p.c->pdl[1][15];
  const double lowest[5] = {kThermosphereBottom, kThermosphereBottom, z_a, 300.0, std::nextafter(450.0, 1e300)};
  const int i = z <= kThermosphereBottom ? 0 : z <= z_a ? 1 : z < 300.0 ? 2 : z <= 450.0 ? 3 : 4;
  if (const RegimeProfiles* built = p.regimes[i].load(std::memory_order_acquire)) return built;
  auto mine = std::make_unique<const RegimeProfiles>(regime_profiles(
      thermosphere_regime(z, p.drivers, *p.c), p.drivers, *p.c, p.g, std::min(lowest[i], z), p.sw.main[15] != 0));
  const RegimeProfiles* expected = nullptr;
  if (p.regimes[i].compare_exchange_strong(expected, mine.get(), std::memory_order_acq_rel)) return mine.release();
  return expected;  // another thread's, equal to ours
}

Output model_output_at(const Column::Impl& p, double z, const AltitudeParts* level = nullptr) {
  const Coefficients& c = *p.c;
  const SwitchFactors& sw = p.sw;
  const Situation& at = p.at;
  const Gravity& g = p.g;
  const ApActivity& activity = p.activity;
  const double zt = std::max(z, kThermosphereBottom);
  const Thermosphere th = thermosphere(zt, p.drivers, at, sw, c, g, column_regime(p, zt), level);
  std::array<double, 9> d = th.d;  // He, O, N₂, O₂, Ar, mass, H, N, anomalous O [cm⁻³, g/cm³]
  double temperature = th.temperature_K;

  if (z < kThermosphereBottom) {
    const auto& pma = c.pma;
    const auto& avg = c.pavgm;
    const auto& s = sw.main;
    auto variation = [&](int k) {
      return lower_atmosphere_expansion(pma[static_cast<std::size_t>(k)], at, sw, p.day->lower[kSetPma0 + k], activity);
    };
    // Middle-atmosphere nodes: 1/T is linear in the spherical-harmonic expansion; the top joins the thermosphere.
    const double zn2[4] = {72.5, 55.0, 45.0, 32.5};
    double tn2[4];
    tn2[0] = th.bottom_node_temperature_K;
    tn2[1] = pma[0][0] * avg[0] / (1.0 - s[20] * variation(0));
    tn2[2] = pma[1][0] * avg[1] / (1.0 - s[20] * variation(1));
    tn2[3] = pma[2][0] * avg[2] / (1.0 - s[20] * s[22] * variation(2));
    const double mean3 = pma[2][0] * avg[2];
    const double gradient_32 =
        avg[8] * pma[9][0] * (1.0 + s[20] * s[22] * variation(9)) * tn2[3] * tn2[3] / (mean3 * mean3);
    const NodeProfile middle(g, zn2, tn2, 4, th.bottom_node_gradient_K_km, gradient_32);

    NodeProfile lower;
    if (z < 32.5) {
      const double zn3[5] = {32.5, 20.0, 15.0, 10.0, 0.0};
      double tn3[5];
      tn3[0] = tn2[3];
      for (int k = 1; k <= 4; ++k) tn3[k] = pma[k + 2][0] * avg[k + 2] / (1.0 - s[22] * variation(k + 2));
      const double mean0 = pma[6][0] * avg[6];
      const double gradient_0 =
          pma[7][0] * avg[7] * (1.0 + s[22] * variation(7)) * tn3[4] * tn3[4] / (mean0 * mean0);
      lower = NodeProfile(g, zn3, tn3, 5, gradient_32, gradient_0);
    }

    // Composition: the ground mixing ratios (pdm[k][1] relative to N₂) below 62.5 km, moving linearly to the
    // thermosphere's at 72.5 km.
    const double blend = z > kFullMixingTop ? 1.0 - (kThermosphereBottom - z) / (kThermosphereBottom - kFullMixingTop)
                                             : 0.0;
    const double n2_72 = th.d[2];
    const double xmm = c.pdm[2][4];
    const MixedPoint n2 = mixed_atmosphere(z, th.mixed_n2_cm3, xmm, middle, z < 32.5 ? &lower : nullptr);
    d[2] = n2.density * (1.0 + (th.d[2] / th.mixed_n2_cm3 - 1.0) * blend);
    auto ratio_to_n2 = [&](double thermosphere_density, double ground_ratio) {
      return d[2] * ground_ratio * (1.0 + (thermosphere_density / (n2_72 * ground_ratio) - 1.0) * blend);
    };
    d[0] = ratio_to_n2(th.d[0], c.pdm[0][1]);
    d[3] = ratio_to_n2(th.d[3], c.pdm[3][1]);
    d[4] = ratio_to_n2(th.d[4], c.pdm[4][1]);
    d[1] = d[6] = d[7] = d[8] = 0;  // O, H, N and anomalous O are not modelled below 72.5 km
    d[5] = kAtomicMassGram * (4.0 * d[0] + 28.0 * d[2] + 32.0 * d[3] + 40.0 * d[4]);
    temperature = n2.temperature_K;
  }

  constexpr double kPerCm3ToPerM3 = 1.0e6, kGramPerCm3ToKgPerM3 = 1.0e3;
  Output out;
  out.he_m3 = d[0] * kPerCm3ToPerM3;
  out.o_m3 = d[1] * kPerCm3ToPerM3;
  out.n2_m3 = d[2] * kPerCm3ToPerM3;
  out.o2_m3 = d[3] * kPerCm3ToPerM3;
  out.ar_m3 = d[4] * kPerCm3ToPerM3;
  out.h_m3 = d[6] * kPerCm3ToPerM3;
  out.n_m3 = d[7] * kPerCm3ToPerM3;
  out.anomalous_o_m3 = d[8] * kPerCm3ToPerM3;
  out.mass_density_kg_m3 = d[5] * kGramPerCm3ToKgPerM3;
  out.drag_mass_density_kg_m3 = (d[5] + kAtomicMassGram * 16.0 * d[8]) * kGramPerCm3ToKgPerM3;
  out.exospheric_temperature_K = th.exospheric_temperature_K;
  out.temperature_K = temperature;
  return out;
}

// Where the published formulation breaks down (MODEL.md §11): storm-time T∞ steepens the Bates profile at za so
// much that the lower-thermosphere spline of 1/T crosses zero below za; a species' (T(za)/T)^(1+α) then has no
// value (the reference release prints "dnet log error" and returns NaN). DTES bridges such an altitude: every
// output is interpolated in altitude between the nearest altitudes above and below, on a 0.1 km grid within
// 72.5 km … za + 10 km, at which the model is defined (densities log-linearly, temperatures linearly), and the
// output says so (Output::formulation_breakdown).
constexpr double kBridgeStep_km = 0.1;
Output bridge_breakdown(const Column::Impl& p, double z) {
  const double z_a = p.c->pdl[1][15];
  auto defined = [&](double zz, Output& o) {
    o = model_output_at(p, zz);
    return std::isfinite(o.drag_mass_density_kg_m3) && std::isfinite(o.temperature_K);
  };
  Output above{}, below{};
  double z_hi = z, z_lo = z;
  bool have_hi = false, have_lo = false;
  for (int k = 1; !have_hi && z + k * kBridgeStep_km <= z_a + 10.0; ++k) have_hi = defined(z_hi = z + k * kBridgeStep_km, above);
  for (int k = 1; !have_lo && z - k * kBridgeStep_km >= kThermosphereBottom; ++k)
    have_lo = defined(z_lo = z - k * kBridgeStep_km, below);
  if (!have_hi || !have_lo) return model_output_at(p, z);  // nothing to bridge from: the caller's check reports it
  const double w = (z - z_lo) / (z_hi - z_lo);
  auto log_mix = [w](double a, double b) {
    return a > 0 && b > 0 ? std::exp((1 - w) * std::log(a) + w * std::log(b)) : (1 - w) * a + w * b;
  };
  Output o;
  o.he_m3 = log_mix(below.he_m3, above.he_m3);
  o.o_m3 = log_mix(below.o_m3, above.o_m3);
  o.n2_m3 = log_mix(below.n2_m3, above.n2_m3);
  o.o2_m3 = log_mix(below.o2_m3, above.o2_m3);
  o.ar_m3 = log_mix(below.ar_m3, above.ar_m3);
  o.h_m3 = log_mix(below.h_m3, above.h_m3);
  o.n_m3 = log_mix(below.n_m3, above.n_m3);
  o.anomalous_o_m3 = log_mix(below.anomalous_o_m3, above.anomalous_o_m3);
  o.mass_density_kg_m3 = log_mix(below.mass_density_kg_m3, above.mass_density_kg_m3);
  o.drag_mass_density_kg_m3 = log_mix(below.drag_mass_density_kg_m3, above.drag_mass_density_kg_m3);
  o.exospheric_temperature_K = model_output_at(p, z).exospheric_temperature_K;  // altitude-independent
  o.temperature_K = (1 - w) * below.temperature_K + w * above.temperature_K;
  o.formulation_breakdown = true;
  return o;
}

// A non-finite output is a defect of this evaluation, never the user's: an internal error (exit code 1) that names
// the model and every input, so that it can be reproduced.
void require_finite(const Column::Impl& p, double z, const Output& o) {
  const double values[] = {o.he_m3, o.o_m3, o.n2_m3, o.o2_m3, o.ar_m3, o.h_m3, o.n_m3, o.anomalous_o_m3,
                           o.mass_density_kg_m3, o.drag_mass_density_kg_m3, o.exospheric_temperature_K, o.temperature_K};
  static const char* const names[] = {"He", "O", "N2", "O2", "Ar", "H", "N", "anomalous O", "mass density",
                                      "drag mass density", "exospheric temperature", "temperature"};
  for (std::size_t i = 0; i < std::size(values); ++i) {
    if (std::isfinite(values[i])) continue;
    const Inputs& in = p.in;
    throw std::runtime_error(fmt::format(
        "internal error: NRLMSISE-00 gave a non-finite {} ({}) at day of year {}, UT {} s, altitude {} km, "
        "latitude {}°, longitude {}°, local solar time {} h, F10.7 {} sfu, F10.7A {} sfu, Ap {}{} — a defect of the "
        "model's evaluation, not of the input",
        names[i], values[i], in.day_of_year, in.ut_s, z, in.latitude_deg, in.longitude_deg,
        in.local_solar_time_h ? *in.local_solar_time_h : local_solar_time_h(in.ut_s, in.longitude_deg), in.f107_sfu,
        in.f107a_sfu, in.ap_daily, in.ap_history ? " (3-hourly ap history given)" : ""));
  }
}

}  // namespace

Output detail::output_at(const Column::Impl& p, double z, const AltitudeParts* level) {
  Output o = model_output_at(p, z, level);
  if (!std::isfinite(o.drag_mass_density_kg_m3) && z > kThermosphereBottom && z < p.c->pdl[1][15])
    o = bridge_breakdown(p, z);
  require_finite(p, z, o);
  return o;
}

Output evaluate(const Inputs& in, const Switches& switches, const Coefficients& c) {
  validate(in, switches);
  Column::Impl p;
  const DayPhases day = day_phases(c, in.day_of_year, in.altitude_km < kThermosphereBottom);
  prepare(p, in, switches, c, needs_at(in.altitude_km, c), day);
  return output_at(p, in.altitude_km);
}

Column::Column(const Inputs& in, const Switches& switches, const Coefficients& c) {
  Inputs checked = in;
  checked.altitude_km = 0;  // any altitude: at() checks each
  validate(checked, switches);
  auto p = std::make_shared<Impl>();
  p->day_owned = std::make_shared<const DayPhases>(day_phases(c, in.day_of_year, true));
  prepare(*p, in, switches, c, DriverNeeds{}, *p->day_owned);  // every variation: any altitude's regime can be served
  p->shares_regimes = true;
  impl_ = std::move(p);
}

namespace {
const SwitchFactors& default_switch_factors() {
  static const SwitchFactors f = switch_factors(default_switches());
  return f;
}
}  // namespace

Place::Place(const Inputs& in) {
  Inputs checked = in;
  checked.altitude_km = 0;
  checked.day_of_year = 1;
  checked.f107_sfu = checked.f107a_sfu = 150;
  checked.ap_daily = 4;
  checked.ap_history.reset();
  validate(checked, default_switches());
  auto p = std::make_shared<Impl>();
  p->in = checked;
  const double lst = in.local_solar_time_h ? *in.local_solar_time_h : local_solar_time_h(in.ut_s, in.longitude_deg);
  p->at = make_situation(checked, lst, nullptr);
  p->g = gravity_at_latitude(in.latitude_deg);
  p->cosines = place_phases(Coefficients::shipped(), p->at, false);
  impl_ = std::move(p);
}

Day::Day(int day_of_year) {
  Inputs checked;
  checked.day_of_year = day_of_year;
  validate(checked, default_switches());
  impl_ = std::make_shared<const Impl>(Impl{day_of_year, day_phases(Coefficients::shipped(), day_of_year, true)});
}

Weather::Weather(double f107_sfu, double f107a_sfu, double ap_daily) {
  Inputs checked;
  checked.f107_sfu = f107_sfu;
  checked.f107a_sfu = f107a_sfu;
  checked.ap_daily = ap_daily;
  validate(checked, default_switches());
  impl_ = std::make_shared<const Impl>(
      Impl{f107_sfu, f107a_sfu, ap_daily, weather_phases(Coefficients::shipped(), ap_daily)});
}

namespace detail {

ColumnParts column_parts(const Place::Impl& place, const Day::Impl& day, const Weather::Impl& weather) {
  return column_parts(place.at, default_switch_factors(), Coefficients::shipped(),
                      Phases{day.phases, place.cosines, weather.activity});
}

// The same steps as prepare(), each shared part taken from where it was computed once: make_situation's weather
// fields, then the drivers (from the expansions).
void prepare_shared(Column::Impl& p, const Place::Impl& where, const Day::Impl& day, const Weather::Impl& w,
                    const ThermosphereDrivers& drivers, const ApActivity& activity) {
  const Coefficients& c = Coefficients::shipped();
  p.in = where.in;
  p.in.day_of_year = day.day_of_year;
  p.in.f107_sfu = w.f107_sfu;
  p.in.f107a_sfu = w.f107a_sfu;
  p.in.ap_daily = w.ap_daily;
  p.c = &c;
  p.sw = default_switch_factors();
  p.at = where.at;
  p.at.day_of_year = p.in.day_of_year;
  p.at.f107_minus_mean = p.in.f107_sfu - p.in.f107a_sfu;
  p.at.mean_minus_150 = p.in.f107a_sfu - 150.0;
  p.at.ap_daily = p.in.ap_daily;
  p.g = where.g;
  p.day = &day.phases;
  p.activity = activity;
  p.drivers = drivers;
  p.shares_regimes = true;
}

}  // namespace detail

Column::Column(const Place& place, const Day& day, const Weather& weather) {
  auto p = std::make_shared<Impl>();
  const ColumnParts parts = column_parts(*place.impl_, *day.impl_, *weather.impl_);
  Situation at = place.impl_->at;  // its F10.7 departures, as prepare_shared sets them
  at.f107_minus_mean = weather.impl_->f107_sfu - weather.impl_->f107a_sfu;
  at.mean_minus_150 = weather.impl_->f107a_sfu - 150.0;
  const SwitchFactors& sw = default_switch_factors();
  const Coefficients& c = Coefficients::shipped();
  // (The drivers read the situation's latitude terms only, the place's.)
  prepare_shared(*p, *place.impl_, *day.impl_, *weather.impl_,
                 thermosphere_drivers(expansions(parts, at, sw, c), at, sw, c, day.impl_->phases), parts.activity);
  p->day_owned = std::shared_ptr<const DayPhases>(day.impl_, &day.impl_->phases);  // shares the day's
  impl_ = std::move(p);
}

Output Column::at(double altitude_km) const {
  require_in(altitude_km, 0.0, kMaxAltitudeKm, "altitude_km");
  return output_at(*impl_, altitude_km);
}

double density_kg_m3(const Inputs& in) { return evaluate(in).drag_mass_density_kg_m3; }

}  // namespace dtes::lifetime::nrlmsise00
