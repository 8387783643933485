#pragma once
// Internal: the state behind nrlmsise00::Column, Place, Day, Weather and the orbit batches (not a public header).
#include <atomic>
#include <memory>

#include "nrlmsise00_detail.hpp"

namespace dtes::lifetime::nrlmsise00 {

// One horizontal point, prepared: the inputs, the switches, the situation and every altitude-independent expansion.
struct Column::Impl {
  Inputs in;
  const Coefficients* c = nullptr;
  detail::SwitchFactors sw;
  detail::Situation at;
  detail::Gravity g;
  detail::ThermosphereDrivers drivers;
  detail::ApActivity activity;  // after the last thermosphere expansion: what the lower atmosphere's expansions use
  const detail::DayPhases* day = nullptr;           // the seasonal cosines (the middle atmosphere's below 72.5 km)
  std::shared_ptr<const detail::DayPhases> day_owned;  // holds *day when this column owns it (else its batch does)
  // A column's (not evaluate()'s): the thermosphere's regime profiles, each built on first use and published
  // lock-free (two threads racing build the same values; one copy is kept). On the heap: most columns use one or
  // two of the five.
  bool shares_regimes = false;
  mutable std::array<std::atomic<const detail::RegimeProfiles*>, 5> regimes{};
  Impl() = default;
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  ~Impl() {
    for (auto& r : regimes) delete r.load(std::memory_order_acquire);
  }
};

// The bulk path's shared parts (nrlmsise00.hpp): a place, a day, a weather.
struct Place::Impl {
  Inputs in;  // its day and weather are not used
  detail::Situation at;
  detail::Gravity g;
  std::array<detail::PlaceCosines, detail::kThermosphereSets> cosines;
};
struct Day::Impl {
  int day_of_year;
  detail::DayPhases phases;
};
struct OrbitLevels::Impl {
  std::vector<double> z_km;
  std::vector<detail::AltitudeParts> parts;
};
struct Weather::Impl {
  double f107_sfu, f107a_sfu, ap_daily;
  std::array<double, detail::kThermosphereSets> activity;
};

namespace detail {

// Column::at() without its range check (nrlmsise00_lower_atmosphere.cpp); `level`: altitude_parts() of
// max(z_km, 72.5) at the column's gravity, if at hand.
Output output_at(const Column::Impl& p, double z_km, const AltitudeParts* level = nullptr);
// The activity-independent parts of the column at `place` on `day` with the daily Ap of `weather`.
ColumnParts column_parts(const Place::Impl& place, const Day::Impl& day, const Weather::Impl& weather);
// Fills p as Column(place, day, weather) does, from that column's drivers (thermosphere_drivers() of its expansions,
// from column_parts of the same place, day and daily Ap) and the activity its parts left; `day` must outlive p
// unless p.day_owned holds it.
void prepare_shared(Column::Impl& p, const Place::Impl& place, const Day::Impl& day, const Weather::Impl& weather,
                    const ThermosphereDrivers& drivers, const ApActivity& activity);

}  // namespace detail
}  // namespace dtes::lifetime::nrlmsise00
