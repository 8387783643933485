// An atmosphere read at geodetic heights, orbit-averaged (geodetic_atmosphere.hpp).
#include "dtes/lifetime/geodetic_atmosphere.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>

namespace dtes::lifetime {

GeodeticAtmosphere::GeodeticAtmosphere(std::unique_ptr<Atmosphere> inner, std::vector<double> offsets_m)
    : Atmosphere(inner->time_varying()), inner_(std::move(inner)), offsets_m_(std::move(offsets_m)) {
  if (offsets_m_.empty()) offsets_m_.push_back(0.0);
  min_offset_m_ = *std::min_element(offsets_m_.begin(), offsets_m_.end());
  max_offset_m_ = *std::max_element(offsets_m_.begin(), offsets_m_.end());
  mean_offset_m_ = std::accumulate(offsets_m_.begin(), offsets_m_.end(), 0.0) / static_cast<double>(offsets_m_.size());
  min_altitude_m_ = inner_->min_altitude_m() - min_offset_m_;
  max_altitude_m_ = inner_->max_altitude_m() - max_offset_m_;
}

std::string GeodeticAtmosphere::name() const { return inner_->name(); }

double GeodeticAtmosphere::density_unchecked(double h, const AtmosphereState& st) const {
  return inner_->shifted_density_sum(h, offsets_m_, st) / static_cast<double>(offsets_m_.size());
}

double GeodeticAtmosphere::column_unchecked(double a, double b, const AtmosphereState& st) const {
  return inner_->shifted_column_sum(a, b, offsets_m_, st) / static_cast<double>(offsets_m_.size());
}

}  // namespace dtes::lifetime
