#pragma once
// Atmospheres for drag lifetime (MODEL.md §10): density at an altitude and a time, and the column ∫ρ dh that a
// vertical tether sweeps. Every tabulated model here is piecewise exponential in altitude (Vallado's bands, or
// log-linear interpolation between table nodes), so the column integral is exact, not quadrature.
// Solar activity is a separate object (solar_activity.hpp) that the F10.7 atmosphere is given, as in Orekit.
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "dtes/lifetime/solar_activity.hpp"

namespace dtes::lifetime {

// ρ(h) = ρ_i exp(−(h − h_i)/H_i) for h_i ≤ h < h_{i+1}; the last band runs to max_altitude_m.
struct ExponentialBands {
  std::vector<double> base_altitude_m, base_density_kg_m3, scale_height_m;
  double max_altitude_m = 0;
  double min_altitude_m() const { return base_altitude_m.front(); }
  std::size_t band(double altitude_m) const;               // index i with h_i ≤ h (clamped to the table)
  // band(h), walked up from band `from` when h lies at or above that band's base (else the full search): for
  // heights visited in increasing order (the orbit average's shifted heights), a comparison or two per height.
  std::size_t band_at_or_above(std::size_t from, double altitude_m) const {
    const std::vector<double>& b = base_altitude_m;
    if (!(from < b.size() && altitude_m >= b[from])) return band(altitude_m);
    while (from + 1 < b.size() && b[from + 1] <= altitude_m) ++from;
    return from;
  }
  // Σ_k f(band(h + δ_k), h + δ_k, δ_k) over the offsets in their order, each band walked up from the last one's
  // (band_at_or_above): the orbit average's shifted heights, for the banded models' densities and columns.
  template <class PerHeight>
  double shifted_sum(double h, const std::vector<double>& offsets_m, PerHeight f) const {
    double sum = 0;
    std::size_t i = static_cast<std::size_t>(-1);  // no band yet: the first height is searched
    for (double d : offsets_m) {
      i = band_at_or_above(i, h + d);
      sum += f(i, h + d, d);
    }
    return sum;
  }
  double density_kg_m3(double altitude_m) const;           // no range check
  double density_in_band(std::size_t i, double altitude_m) const {  // band i's ρ0_i exp(−(h − h_i)/H_i)
    return base_density_kg_m3[i] * std::exp(-(altitude_m - base_altitude_m[i]) / scale_height_m[i]);
  }
  double column_kg_m2(double from_m, double to_m) const;   // exact ∫_from^to ρ dh, from ≤ to, no range check
  // The same, `from_m` lying in band `first_band` (= band(from_m)).
  double column_kg_m2(double from_m, double to_m, std::size_t first_band) const;
};

// Log-linear interpolation between nodes (h_i, ρ_i): H_i = (h_{i+1} − h_i) / ln(ρ_i / ρ_{i+1}).
ExponentialBands bands_from_nodes(const std::vector<double>& altitude_m, const std::vector<double>& density_kg_m3);

// The solar-activity levels of the CIRA-2012-style table, with the F10.7 usually quoted for them (ECSS-E-ST-10-04:
// 65 / 140 / 250 / 300 sfu, as the data file's header states).
enum class ActivityLevel { low = 0, moderate = 1, high_long_term = 2, high_short_term = 3 };
inline constexpr int kActivityLevels = 4;
const char* level_name(ActivityLevel level);                 // "low", "moderate", "high_long_term", ...
const char* level_label(ActivityLevel level);                // "high short-term"
double level_f107_sfu(ActivityLevel level);

// The shipped tables (libdtes/data/atmosphere_*.csv).
struct AtmosphereTables {
  ExponentialBands vallado;                  // Vallado Table 8-4, 0–1000 km
  ExponentialBands hp_min, hp_max;           // Harris-Priester antapex / apex columns, 100–1000 km
  ExponentialBands activity[kActivityLevels];  // by solar activity, 100–900 km
  std::string vallado_source, hp_source, activity_source;  // file names, for the report
};
AtmosphereTables load_atmosphere_tables();   // reads io::data_file(...); InputError with FILE:LINE on a bad table
// The same, read once per process and shared (thread-safe): re-read only if io::data_file resolves to other files
// (DTES_DATA_DIR changed). parse_settings uses this, so a sweep does not re-read the tables at every point.
std::shared_ptr<const AtmosphereTables> shipped_atmosphere_tables();

// What an atmosphere's time dependence resolves to at one instant: for the F10.7 model, the lower bracketing level
// of the table and the weight of the next (F107Atmosphere::bracket); time-independent models ignore it.
struct AtmosphereState {
  int lower_level = 0;
  double weight = 0;
  long long day = 0;  // NRLMSISE-00: the day (since 1970) before t; `weight` is then the fraction of it elapsed
};

class Atmosphere {
 public:
  // The atmosphere frozen at one time: the solar flux and its level bracket are evaluated once (at_time), then any
  // number of densities and columns are read from it (the decay's right-hand side needs two densities and a column).
  class At {
   public:
    double density_kg_m3(double altitude_m) const;        // InputError outside the valid range
    double column_kg_m2(double from_m, double to_m) const;  // from ≤ to; InputError if an end is outside
    void check_range(double altitude_m) const {  // InputError outside the range
      if (!in_range(altitude_m, min_m_, max_m_)) atm_->check_range(altitude_m);
    }
    const AtmosphereState& state() const { return state_; }

   private:
    friend class Atmosphere;
    // The range read once: the decay's right-hand side checks three or four heights against it.
    At(const Atmosphere& atm, AtmosphereState state)
        : atm_(&atm), state_(state), min_m_(atm.min_altitude_m()), max_m_(atm.max_altitude_m()) {}
    const Atmosphere* atm_;
    AtmosphereState state_;
    double min_m_, max_m_;
  };

  virtual ~Atmosphere() = default;
  virtual std::string name() const = 0;  // model and activity, for reports
  virtual double min_altitude_m() const = 0;
  virtual double max_altitude_m() const = 0;
  // Valid while this atmosphere lives.
  At at_time(double time_s) const { return At(*this, resolve(time_s)); }
  // Density at altitude h [m] and time t [s] since the start of the decay. InputError outside the valid range.
  double density_kg_m3(double altitude_m, double time_s) const { return at_time(time_s).density_kg_m3(altitude_m); }
  // ∫_{from}^{to} ρ dh [kg/m²], from ≤ to. InputError if either end is outside the valid range.
  double column_kg_m2(double from_m, double to_m, double time_s) const {
    return at_time(time_s).column_kg_m2(from_m, to_m);
  }
  bool time_varying() const { return time_varying_; }
  // Where the model's density has a corner (its derivative jumps): an interpolated model's nodes. Between corners
  // the density is smooth, so the decay ends its steps on them instead of letting the step-size control find each
  // by rejected steps. The largest corner height below h [m] (−∞: none), the first corner time after t [s] (+∞).
  virtual double corner_height_below_m(double /*altitude_m*/) const { return -HUGE_VAL; }
  virtual double corner_time_after_s(double /*time_s*/) const { return HUGE_VAL; }
  void check_range(double altitude_m) const;
  // Whether h lies in [min, max] up to the band edges' round-off (1e-6 m; check_range's test).
  static bool in_range(double altitude_m, double min_m, double max_m) {
    const double tol = 1e-6;  // metres: band edges computed from offsets
    return altitude_m >= min_m - tol && altitude_m <= max_m + tol;
  }

  friend class GeodeticAtmosphere;  // geodetic_atmosphere.hpp evaluates the wrapped model at shifted heights
  friend class TimeShiftedAtmosphere;  // geodetic_atmosphere.hpp: the wrapped model a fixed time later

 protected:
  explicit Atmosphere(bool time_varying) : time_varying_(time_varying) {}
  virtual AtmosphereState resolve(double /*time_s*/) const { return {}; }
  virtual double density_unchecked(double altitude_m, const AtmosphereState& state) const = 0;
  virtual double column_unchecked(double from_m, double to_m, const AtmosphereState& state) const = 0;
  // Σ_k density_unchecked(h + δ_k) and Σ_k column_unchecked(a + δ_k, b + δ_k), summed in the order of `offsets_m`
  // (GeodeticAtmosphere's orbit average): one virtual call for all the offsets. The banded models override them to
  // find each shifted height's band from the last one's; the sums are the same to the bit.
  virtual double shifted_density_sum(double h, const std::vector<double>& offsets_m, const AtmosphereState& st) const;
  virtual double shifted_column_sum(double a, double b, const std::vector<double>& offsets_m,
                                    const AtmosphereState& st) const;

 private:
  bool time_varying_;
};

// One exponential or banded profile, time-independent (Vallado's table, one activity level, a test atmosphere).
class BandedAtmosphere final : public Atmosphere {
 public:
  BandedAtmosphere(ExponentialBands bands, std::string name);
  std::string name() const override { return name_; }
  double min_altitude_m() const override { return bands_.min_altitude_m(); }
  double max_altitude_m() const override { return bands_.max_altitude_m; }

 private:
  double density_unchecked(double h, const AtmosphereState&) const override { return bands_.density_kg_m3(h); }
  double column_unchecked(double a, double b, const AtmosphereState&) const override {
    return bands_.column_kg_m2(a, b);
  }
  double shifted_density_sum(double h, const std::vector<double>& offsets_m, const AtmosphereState&) const override;
  double shifted_column_sum(double a, double b, const std::vector<double>& offsets_m,
                            const AtmosphereState&) const override;
  ExponentialBands bands_;
  std::string name_;
};

// A single exponential ρ0 exp(−(h − h0)/H) over [min, max] (the closed-form decay check; "kind": "exponential").
ExponentialBands single_exponential(double reference_altitude_m, double reference_density_kg_m3,
                                    double scale_height_m, double min_altitude_m, double max_altitude_m);

// Harris-Priester (Montenbruck & Gill §3.5.2): ρ = ρ_min + (ρ_max − ρ_min) cos^n(ψ/2), ψ the angle from the bulge
// apex. Orbit-averaged: ρ̄ = ρ_min + f (ρ_max − ρ_min), f = ⟨cos^n(ψ/2)⟩ over the orbit.
class HarrisPriesterAtmosphere final : public Atmosphere {
 public:
  // `bulge_fraction` is f in [0, 1] (see the two functions below).
  HarrisPriesterAtmosphere(const AtmosphereTables& tables, double exponent_n, double bulge_fraction);
  std::string name() const override;
  double min_altitude_m() const override { return min_.min_altitude_m(); }
  double max_altitude_m() const override { return min_.max_altitude_m; }
  // The local (not averaged) model at bulge angle ψ, for tests and plots. InputError outside the range.
  double density_at_bulge_angle(double altitude_m, double psi_rad) const;
  double bulge_fraction() const { return f_; }

  // n from the inclination: 2 at the equator to 6 at the poles, linear in min(i, 180° − i) (M&G: "n = 2 for
  // low-inclination, n = 6 for polar orbits").
  static double exponent_from_inclination(double inclination_deg);
  // f averaged over the orbit and over all orientations of the orbit plane relative to the bulge (the orbit
  // precesses against the Sun over a lifetime): the sphere average of ((1 + cos ψ)/2)^{n/2} = 2/(n + 2).
  static double sphere_average_fraction(double exponent_n);
  // f for a fixed angle β between the orbit plane and the apex direction: (1/2π)∮ ((1 + cos β cos u)/2)^{n/2} du.
  static double orbit_average_fraction(double exponent_n, double beta_rad);

 private:
  double density_unchecked(double h, const AtmosphereState&) const override;
  double column_unchecked(double a, double b, const AtmosphereState&) const override;
  ExponentialBands min_, max_;
  double n_, f_;
};

// The activity table driven by F10.7: log ρ interpolated linearly in F10.7 between the two bracketing levels'
// columns (65–140 low/moderate, 140–250 moderate/high long-term, 250–300 high long-term/high short-term).
// Fluxes outside [65, 300] sfu are clamped to the end columns (parse_settings says so in Settings::flux_note, which
// the report and JSON carry).
class F107Atmosphere final : public Atmosphere {
 public:
  F107Atmosphere(const AtmosphereTables& tables, std::shared_ptr<const SolarFlux> flux);
  std::string name() const override;
  double min_altitude_m() const override { return levels_[0].min_altitude_m(); }
  double max_altitude_m() const override { return levels_[0].max_altitude_m; }
  // The blend used at a flux: lower column index and the weight of the next one.
  static void bracket(double f107_sfu, int& lower_level, double& weight);

 private:
  AtmosphereState resolve(double t) const override;
  double density_unchecked(double h, const AtmosphereState& st) const override;
  double column_unchecked(double a, double b, const AtmosphereState& st) const override;
  double shifted_density_sum(double h, const std::vector<double>& offsets_m, const AtmosphereState& st) const override;
  double shifted_column_sum(double a, double b, const std::vector<double>& offsets_m,
                            const AtmosphereState& st) const override;
  // The blended density ρ_A^{1−w} ρ_B^w at h in band i (shared by the single and the shifted evaluations).
  double blended_density(const AtmosphereState& st, std::size_t i, double h) const;
  // Band i of the blend at `st`: its ρ0 = exp((1−w) ln ρ_A,i + w ln ρ_B,i) and 1/H = (1−w)/H_A,i + w/H_B,i.
  std::pair<double, double> blended_band(const AtmosphereState& st, std::size_t i) const;
  // ∫ρ dh of the blend at `st` from `from` (in band i) to `to`.
  double blended_column(const AtmosphereState& st, double from, double to, std::size_t i) const;
  ExponentialBands levels_[kActivityLevels];
  std::vector<double> log_base_density_[kActivityLevels];  // ln ρ_i of each level's bands, for the blended column
  std::shared_ptr<const SolarFlux> flux_;
  // A constant flux: its one state and every band's blend (empty for a time-varying flux).
  AtmosphereState constant_state_;
  std::vector<std::pair<double, double>> constant_blend_;
};

}  // namespace dtes::lifetime
