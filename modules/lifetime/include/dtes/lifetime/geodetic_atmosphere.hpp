#pragma once
// Any atmosphere read at the height above the WGS-84 ellipsoid, averaged over the orbit's latitudes (MODEL.md §10,
// issue #11 item 2). The decay's altitude coordinate stays h = r − a_WGS84 (the height above the equatorial
// radius); at argument of latitude u the surface below lies δ(u) = h_geodetic − h lower, so
//     ρ̄(h) = (1/N) Σ_k ρ(h + δ_k),   ∫ρ̄ dh over [a, b] = (1/N) Σ_k ∫_{a+δ_k}^{b+δ_k} ρ dh,
// exact for the vertical tether (every point of it shares the same δ at one u, to metres). The offsets are computed
// once at the initial orbit radius (they change by metres between 900 and 100 km).
#include <memory>
#include <string>
#include <vector>

#include "dtes/lifetime/atmosphere.hpp"

namespace dtes::lifetime {

class GeodeticAtmosphere final : public Atmosphere {
 public:
  // offsets_m: δ_k ≥ 0 at equally weighted sample points (dtes::geodesy::geodetic_height_offsets_m).
  GeodeticAtmosphere(std::unique_ptr<Atmosphere> inner, std::vector<double> offsets_m);
  std::string name() const override;
  // The range in the h coordinate: every shifted height must stay inside the wrapped model's range.
  double min_altitude_m() const override { return min_altitude_m_; }
  double max_altitude_m() const override { return max_altitude_m_; }
  double mean_offset_m() const { return mean_offset_m_; }
  // The wrapped model's time corners (its height corners are spread over the offsets: none is declared).
  double corner_time_after_s(double t) const override { return inner_->corner_time_after_s(t); }

 private:
  AtmosphereState resolve(double t) const override { return inner_->resolve(t); }
  double density_unchecked(double h, const AtmosphereState& st) const override;
  double column_unchecked(double a, double b, const AtmosphereState& st) const override;
  std::unique_ptr<Atmosphere> inner_;
  std::vector<double> offsets_m_;
  double min_offset_m_ = 0, max_offset_m_ = 0, mean_offset_m_ = 0;
  double min_altitude_m_ = 0, max_altitude_m_ = 0;  // the range above, once (every density checks it)
};

// The wrapped atmosphere `shift_s` later: a piece of a tether cut at time τ decays from τ, but its own decay's clock
// starts at 0, so the solar activity (cycle phase, space-weather date) it meets is the wrapped model's at t + τ.
class TimeShiftedAtmosphere final : public Atmosphere {
 public:
  TimeShiftedAtmosphere(std::unique_ptr<Atmosphere> inner, double shift_s)
      : Atmosphere(inner->time_varying()), inner_(std::move(inner)), shift_s_(shift_s) {}
  std::string name() const override { return inner_->name(); }
  double min_altitude_m() const override { return inner_->min_altitude_m(); }
  double max_altitude_m() const override { return inner_->max_altitude_m(); }
  double corner_height_below_m(double h) const override { return inner_->corner_height_below_m(h); }
  double corner_time_after_s(double t) const override { return inner_->corner_time_after_s(t + shift_s_) - shift_s_; }

 private:
  AtmosphereState resolve(double t) const override { return inner_->resolve(t + shift_s_); }
  double density_unchecked(double h, const AtmosphereState& st) const override {
    return inner_->density_unchecked(h, st);
  }
  double column_unchecked(double a, double b, const AtmosphereState& st) const override {
    return inner_->column_unchecked(a, b, st);
  }
  double shifted_density_sum(double h, const std::vector<double>& offsets_m, const AtmosphereState& st) const override {
    return inner_->shifted_density_sum(h, offsets_m, st);
  }
  double shifted_column_sum(double a, double b, const std::vector<double>& offsets_m,
                            const AtmosphereState& st) const override {
    return inner_->shifted_column_sum(a, b, offsets_m, st);
  }
  std::unique_ptr<Atmosphere> inner_;
  double shift_s_;
};

}  // namespace dtes::lifetime
