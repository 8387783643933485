// NRLMSISE-00 orbit batches (nrlmsise00.hpp's OrbitParts, OrbitColumns): the columns of many places on one day and
// weather stored together, their F10.7-free parts computed once and shared (issue #24).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>

#include "dtes/error.hpp"
#include "nrlmsise00_column.hpp"

namespace dtes::lifetime::nrlmsise00 {

// Set by set, each over the columns (structure of arrays): the combination with F10.7 loops over the columns.
struct OrbitParts::Impl {
  std::shared_ptr<const Day::Impl> day;
  double ap_daily = 0;
  std::size_t n = 0;
  std::vector<Place> places;  // the parts' (every OrbitColumns of them builds its whole columns from these)
  std::array<detail::ThermospherePartsColumns, detail::kThermosphereSets> thermosphere;  // field by field
  std::array<std::vector<detail::LowerParts>, detail::kLowerNodeSets> lower;
  std::vector<detail::ApActivity> activity;
  std::vector<double> gravity_lb;  // each place's gravity at zlb [cm/s²] (the upper columns' γ)
};

struct OrbitColumns::Impl {
  std::shared_ptr<const Day::Impl> day;  // the columns' seasonal cosines point into it
  std::shared_ptr<const OrbitParts::Impl> parts;
  std::shared_ptr<const Weather::Impl> weather;
  std::size_t n = 0;
  // The thermosphere's expansions, set by set: set k's of column i at k·n + i (the lower thermosphere's are
  // computed when the whole columns are built).
  std::unique_ptr<double[]> g;
  detail::UpperColumns upper;  // every column's constants above 450 km (the altitudes most of a decay's nodes are at)
  // The whole columns, for the altitudes below 450 km: built on the first such altitude (a decay reaches them only
  // in its last months, so most time nodes never need them), with the lower thermosphere's expansions. One
  // allocation for all (Column::Impl is not movable).
  mutable std::once_flag built;
  mutable std::unique_ptr<Column::Impl[]> columns;
  const Column::Impl* whole_columns() const {
    std::call_once(built, [this] { build_columns(); });
    return columns.get();
  }
  void build_columns() const;
};

OrbitParts::OrbitParts(const std::vector<Place>& places, const Day& day, double ap_daily, const OrbitParts* like) {
  // The parts use the weather only through its daily Ap (the expansions' geomagnetic response): any F10.7 will do.
  const Weather ap(150, 150, ap_daily);
  auto p = std::make_shared<Impl>();
  p->day = day.impl_;
  p->ap_daily = ap_daily;
  p->n = places.size();
  p->places = places;
  std::array<std::vector<detail::ThermosphereParts>, detail::kThermosphereSets> thermosphere;
  for (auto& v : thermosphere) v.reserve(p->n);
  for (auto& v : p->lower) v.reserve(p->n);
  p->activity.reserve(p->n);
  for (const Place& place : places) {
    const detail::ColumnParts parts = detail::column_parts(*place.impl_, *day.impl_, *ap.impl_);
    for (int k = 0; k < detail::kThermosphereSets; ++k) thermosphere[k].push_back(parts.thermosphere[k]);
    for (int k = 0; k < detail::kLowerNodeSets; ++k) p->lower[k].push_back(parts.lower[k]);
    p->activity.push_back(parts.activity);
  }
  const Coefficients& c = Coefficients::shipped();
  for (const Place& place : places) p->gravity_lb.push_back(detail::gravity_cm_s2(place.impl_->g, c.ptm[5]));
  for (int k = 0; k < detail::kThermosphereSets; ++k)
    p->thermosphere[k] =
        detail::ThermospherePartsColumns(thermosphere[k].data(), p->n, detail::thermosphere_set(c, k)[30],
                                         like && like->impl_->n == p->n ? &like->impl_->thermosphere[k] : nullptr);
  impl_ = std::move(p);
}

std::size_t OrbitParts::size() const { return impl_->n; }

OrbitColumns::OrbitColumns(const std::vector<Place>& places, const Day& day, const Weather& weather,
                           const OrbitParts& parts) {
  const OrbitParts::Impl& shared = *parts.impl_;
  const Weather::Impl& w = *weather.impl_;
  // Bitwise comparisons: the parts are exact only for the very same day and Ap.
  if (shared.n != places.size() || shared.day->day_of_year != day.impl_->day_of_year ||
      !(shared.ap_daily == w.ap_daily))
    throw std::invalid_argument(fmt::format(
        "nrlmsise00::OrbitColumns: parts of {} places on day {} with Ap {} used for {} places on day {} with Ap {}",
        shared.n, shared.day->day_of_year, shared.ap_daily, places.size(), day.impl_->day_of_year, w.ap_daily));
  const Coefficients& c = Coefficients::shipped();
  const detail::SwitchFactors sw = detail::switch_factors(default_switches());
  const std::size_t n = places.size();
  // Every expansion of every column, set by set (the F10.7 departures as the columns' situations hold them).
  const double f107_minus_mean = w.f107_sfu - w.f107a_sfu, mean_minus_150 = w.f107a_sfu - 150.0;
  auto p = std::make_shared<Impl>();
  p->day = day.impl_;
  p->parts = parts.impl_;
  p->weather = weather.impl_;
  p->n = n;
  p->g = std::make_unique_for_overwrite<double[]>(detail::kThermosphereSets * n);  // every entry written below
  for (int k = 0; k < detail::kThermosphereSets; ++k)
    detail::thermosphere_expansions(detail::thermosphere_set(c, k), shared.thermosphere[k], sw, f107_minus_mean,
                                    mean_minus_150, p->g.get() + k * n);
  p->upper = detail::UpperColumns(n);
  // Above 450 km only T∞, the gradient, TLB and the lower-boundary densities drive the profile (thermosphere_regime):
  // the lower thermosphere's expansions wait for the whole columns.
  const double solar = 1.0 + sw.main[1] * c.pdl[0][23] * mean_minus_150;  // as thermosphere()'s
  detail::set_upper_columns(p->upper, p->g.get(), shared.gravity_lb.data(), sw, c, solar);
  impl_ = std::move(p);
}

void OrbitColumns::Impl::build_columns() const {
  const Coefficients& c = Coefficients::shipped();
  const detail::SwitchFactors sw = detail::switch_factors(default_switches());
  const double mean_minus_150 = weather->f107a_sfu - 150.0;
  std::vector<double> values(n);
  std::vector<detail::Expansions> full(n);
  for (int k = 0; k < detail::kThermosphereSets; ++k)
    for (std::size_t i = 0; i < n; ++i) full[i].thermosphere[k] = g[k * n + i];
  for (int k = 0; k < detail::kLowerNodeSets; ++k) {
    const int set = k < 4 ? detail::kSetPtl0 + k : detail::kSetPma0 + 8;
    detail::lower_atmosphere_expansions(detail::lower_set(c, set), parts->lower[k].data(), n, sw, mean_minus_150,
                                        values.data());
    for (std::size_t i = 0; i < n; ++i) full[i].lower[k] = values[i];
  }
  columns = std::make_unique<Column::Impl[]>(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Place::Impl& place = *parts->places[i].impl_;
    detail::prepare_shared(columns[i], place, *day, *weather,
                           detail::thermosphere_drivers(full[i], place.at, sw, c, day->phases), parts->activity[i]);
  }
}

std::size_t OrbitColumns::size() const { return impl_->n; }

OrbitLevels::OrbitLevels(const std::vector<Place>& places, std::vector<double> z_km) {
  if (z_km.size() != places.size())
    throw std::invalid_argument(
        fmt::format("nrlmsise00::OrbitLevels: {} heights for {} places", z_km.size(), places.size()));
  auto p = std::make_shared<Impl>();
  p->parts.reserve(places.size());
  for (std::size_t i = 0; i < places.size(); ++i) {
    const double z = z_km[i];
    if (!(z >= 0.0 && z <= kMaxAltitudeKm))
      throw InputError(fmt::format("NRLMSISE-00 input altitude_km: expected a number in [0, {}], got {}",
                                   kMaxAltitudeKm, z));
    // As the column evaluates the thermosphere: at 72.5 km for the altitudes below (nrlmsise00_lower_atmosphere.cpp).
    p->parts.push_back(detail::altitude_parts(std::max(z, 72.5), Coefficients::shipped(), places[i].impl_->g));
  }
  p->z_km = std::move(z_km);
  impl_ = std::move(p);
}

std::size_t OrbitLevels::size() const { return impl_->z_km.size(); }

double OrbitColumns::drag_density_sum_kg_m3(const OrbitLevels& levels) const {
  const OrbitLevels::Impl& lv = *levels.impl_;
  const Impl& p = *impl_;
  if (lv.z_km.size() != p.n)
    throw std::invalid_argument(
        fmt::format("nrlmsise00::OrbitColumns: {} heights for {} columns", lv.z_km.size(), p.n));
  // Above 450 km the closed form for all points together (a structure of arrays), else the whole model; summed in
  // the points' order. A non-finite value is left to the whole model, which reports it.
  constexpr std::size_t kBatch = 128;
  double upper[kBatch];
  double sum = 0;
  const Column::Impl* whole = nullptr;  // (call_once costs a thread-local set-up per call: once per sum)
  for (std::size_t base = 0; base < p.n; base += kBatch) {
    const std::size_t m = std::min(kBatch, p.n - base);
    bool any_upper = false;
    for (std::size_t j = 0; j < m && !any_upper; ++j) any_upper = lv.z_km[base + j] > detail::kUpperRegimeBottomKm;
    if (any_upper) detail::upper_drag_densities(p.upper, lv.parts.data(), base, m, upper);
    for (std::size_t j = 0; j < m; ++j) {
      const std::size_t i = base + j;
      const bool closed =
          lv.z_km[i] > detail::kUpperRegimeBottomKm && p.upper.closed_form[i] && std::isfinite(upper[j]);
      if (!closed && whole == nullptr) whole = p.whole_columns();
      sum += closed ? upper[j] : detail::output_at(whole[i], lv.z_km[i], &lv.parts[i]).drag_mass_density_kg_m3;
    }
  }
  return sum;
}

}  // namespace dtes::lifetime::nrlmsise00
