#include "dtes/lifetime/atmosphere.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <utility>

#include "dtes/constants.hpp"
#include "dtes/error.hpp"
#include "dtes/io.hpp"

namespace dtes::lifetime {

std::size_t ExponentialBands::band(double h) const {
  // The last node at or below h (0 below the table; the last for NaN, as std::upper_bound gives). The decay asks
  // this several times per right-hand side: the index is guessed as if the nodes were evenly spaced (the activity
  // table's are, every 20 km), then walked to the exact node, so any spacing gives the binary search's index.
  const std::vector<double>& b = base_altitude_m;
  const std::size_t n = b.size();
  if (!(h >= b.front())) return std::isnan(h) ? n - 1 : 0;
  if (h >= b.back()) return n - 1;
  const double x = (h - b.front()) / (b.back() - b.front()) * static_cast<double>(n - 1);
  std::size_t i = std::min(static_cast<std::size_t>(x), n - 2);
  while (b[i] > h) --i;        // b[0] <= h: stops at 0 at the latest
  while (b[i + 1] <= h) ++i;   // b[n − 1] > h: stops at n − 2 at the latest
  return i;
}

double ExponentialBands::density_kg_m3(double h) const {
  return density_in_band(band(h), h);
}

namespace {

// ∫_from^to ρ dh (from ≤ to, no range check) over the bands of `grid`, band i being ρ = ρ0_i exp(−(h − h_i)/H_i)
// with (ρ0_i, 1/H_i) = band(i): exact on each band. Shared by the single tables and the F10.7 blend of two.
// `i` is band(from).
template <class Band>
double band_column(const ExponentialBands& grid, double from, double to, std::size_t i, Band band) {
  const std::vector<double>& base = grid.base_altitude_m;
  double sum = 0;
  double a = from;
  while (a < to) {
    const double top = i + 1 < base.size() ? std::min(to, base[i + 1]) : to;
    const auto [rho0, inv_H] = band(i);
    // From a band's base (every band after the first) the factor is exp(−0) = 1 exactly: not evaluated.
    const double rho_a = a == base[i] ? rho0 : rho0 * std::exp(-(a - base[i]) * inv_H);
    sum += -rho_a * std::expm1(-(top - a) * inv_H) / inv_H;  // ∫_a^top ρ_a e^{−(h−a)/H} dh
    a = top;
    ++i;
  }
  return sum;
}

}  // namespace

double ExponentialBands::column_kg_m2(double from, double to) const { return column_kg_m2(from, to, band(from)); }

double ExponentialBands::column_kg_m2(double from, double to, std::size_t first_band) const {
  return band_column(*this, from, to, first_band, [this](std::size_t i) {
    return std::pair{base_density_kg_m3[i], 1.0 / scale_height_m[i]};
  });
}

ExponentialBands bands_from_nodes(const std::vector<double>& h, const std::vector<double>& rho) {
  ExponentialBands b;
  for (std::size_t i = 0; i + 1 < h.size(); ++i) {
    b.base_altitude_m.push_back(h[i]);
    b.base_density_kg_m3.push_back(rho[i]);
    b.scale_height_m.push_back((h[i + 1] - h[i]) / std::log(rho[i] / rho[i + 1]));
  }
  b.max_altitude_m = h.back();
  return b;
}

ExponentialBands single_exponential(double h0, double rho0, double H, double lo, double hi) {
  ExponentialBands b;
  b.base_altitude_m = {lo};
  b.base_density_kg_m3 = {rho0 * std::exp(-(lo - h0) / H)};
  b.scale_height_m = {H};
  b.max_altitude_m = hi;
  return b;
}

const char* level_name(ActivityLevel l) {
  static const char* names[] = {"low", "moderate", "high_long_term", "high_short_term"};
  return names[static_cast<int>(l)];
}
const char* level_label(ActivityLevel l) {
  static const char* names[] = {"low", "moderate", "high long-term", "high short-term"};
  return names[static_cast<int>(l)];
}
double level_f107_sfu(ActivityLevel l) {
  static const double f[] = {65, 140, 250, 300};
  return f[static_cast<int>(l)];
}

namespace {

// Nodes must be strictly increasing in altitude with positive, strictly decreasing densities (a scale height
// must be finite and positive); the message names the row.
void check_nodes(const io::NumericTable& t, const std::vector<double>& h, const std::vector<double>& rho,
                 const std::string& what) {
  for (std::size_t i = 0; i < h.size(); ++i) {
    if (!(rho[i] > 0)) throw_file_error(t.file, t.line_of_row[i], what + ": density must be > 0");
    if (i > 0 && !(h[i] > h[i - 1]))
      throw_file_error(t.file, t.line_of_row[i], "altitudes must increase");
    if (i > 0 && !(rho[i] < rho[i - 1]))
      throw_file_error(t.file, t.line_of_row[i], what + ": density must decrease with altitude");
  }
}

std::vector<double> km_to_m(std::vector<double> v) {
  for (double& x : v) x *= 1e3;
  return v;
}

}  // namespace

AtmosphereTables load_atmosphere_tables() {
  AtmosphereTables t;
  {
    const auto path = io::data_file("lifetime/atmosphere_vallado_exponential.csv");
    const auto tab = io::read_csv_table(path);
    const auto h = km_to_m(tab.column(tab.column_index("base_altitude_km")));
    const auto rho = tab.column(tab.column_index("nominal_density_kg_m3"));
    const auto H = km_to_m(tab.column(tab.column_index("scale_height_km")));
    check_nodes(tab, h, rho, "nominal_density_kg_m3");
    for (std::size_t i = 0; i < H.size(); ++i)
      if (!(H[i] > 0)) throw_file_error(tab.file, tab.line_of_row[i], "scale height must be > 0");
    t.vallado.base_altitude_m = h;
    t.vallado.base_density_kg_m3 = rho;
    t.vallado.scale_height_m = H;
    t.vallado.max_altitude_m = h.back();  // tabulated to 1000 km; the last band is not used above it
    // The last row's band would start at 1000 km; with max = 1000 km it is only reached at the top edge.
    t.vallado_source = path.filename().string();
  }
  {
    const auto path = io::data_file("lifetime/atmosphere_harris_priester.csv");
    const auto tab = io::read_csv_table(path);
    const auto h = km_to_m(tab.column(tab.column_index("altitude_km")));
    const auto lo = tab.column(tab.column_index("density_min_kg_m3"));
    const auto hi = tab.column(tab.column_index("density_max_kg_m3"));
    check_nodes(tab, h, lo, "density_min_kg_m3");
    check_nodes(tab, h, hi, "density_max_kg_m3");
    t.hp_min = bands_from_nodes(h, lo);
    t.hp_max = bands_from_nodes(h, hi);
    t.hp_source = path.filename().string();
  }
  {
    const auto path = io::data_file("lifetime/atmosphere_mean_density_by_activity.csv");
    const auto tab = io::read_csv_table(path);
    const auto h = km_to_m(tab.column(tab.column_index("altitude_km")));
    static const char* cols[] = {"low_kg_m3", "moderate_kg_m3", "high_long_term_kg_m3", "high_short_term_kg_m3"};
    for (int l = 0; l < kActivityLevels; ++l) {
      const auto rho = tab.column(tab.column_index(cols[l]));
      check_nodes(tab, h, rho, cols[l]);
      t.activity[l] = bands_from_nodes(h, rho);
    }
    t.activity_source = path.filename().string();
  }
  return t;
}

std::shared_ptr<const AtmosphereTables> shipped_atmosphere_tables() {
  // Keyed by the files io::data_file resolves to (a changed DTES_DATA_DIR is honoured); a failed read is not cached.
  static std::mutex mutex;
  static std::vector<std::filesystem::path> cached_paths;
  static std::shared_ptr<const AtmosphereTables> cached;
  static std::vector<io::InputRead> cached_reads;  // noted again on every use (io::inputs_read)
  const std::vector<std::filesystem::path> paths = {io::data_file("lifetime/atmosphere_vallado_exponential.csv"),
                                                    io::data_file("lifetime/atmosphere_harris_priester.csv"),
                                                    io::data_file("lifetime/atmosphere_mean_density_by_activity.csv")};
  const std::lock_guard<std::mutex> lock(mutex);
  if (!cached || paths != cached_paths) {
    cached = std::make_shared<const AtmosphereTables>(load_atmosphere_tables());
    cached_paths = paths;
    cached_reads.clear();
    for (const auto& p : paths)
      if (auto r = io::last_read_of(p.string())) cached_reads.push_back(*r);
  }
  for (const auto& r : cached_reads) io::note_input_read(r);
  return cached;
}

// ---------------------------------------------------------------------------------------------------------------

void Atmosphere::check_range(double h) const {
  if (!in_range(h, min_altitude_m(), max_altitude_m()))
    throw InputError(fmt::format("{}: altitude {:.3f} km is outside the model's valid range {:g}–{:g} km", name(),
                                 h / 1e3, min_altitude_m() / 1e3, max_altitude_m() / 1e3));
}

double Atmosphere::At::density_kg_m3(double h) const {
  check_range(h);
  return atm_->density_unchecked(std::clamp(h, min_m_, max_m_), state_);
}

double Atmosphere::At::column_kg_m2(double a, double b) const {
  check_range(a);
  check_range(b);
  a = std::clamp(a, min_m_, max_m_);
  b = std::clamp(b, min_m_, max_m_);
  if (b <= a) return 0.0;
  return atm_->column_unchecked(a, b, state_);
}

double Atmosphere::shifted_density_sum(double h, const std::vector<double>& offsets, const AtmosphereState& st) const {
  double sum = 0;
  for (double d : offsets) sum += density_unchecked(h + d, st);
  return sum;
}

double Atmosphere::shifted_column_sum(double a, double b, const std::vector<double>& offsets,
                                      const AtmosphereState& st) const {
  double sum = 0;
  for (double d : offsets) sum += column_unchecked(a + d, b + d, st);
  return sum;
}

BandedAtmosphere::BandedAtmosphere(ExponentialBands bands, std::string name)
    : Atmosphere(false), bands_(std::move(bands)), name_(std::move(name)) {}

double BandedAtmosphere::shifted_density_sum(double h, const std::vector<double>& offsets,
                                             const AtmosphereState&) const {
  return bands_.shifted_sum(h, offsets, [&](std::size_t i, double x, double) { return bands_.density_in_band(i, x); });
}

double BandedAtmosphere::shifted_column_sum(double a, double b, const std::vector<double>& offsets,
                                            const AtmosphereState&) const {
  return bands_.shifted_sum(a, offsets,
                            [&](std::size_t i, double from, double d) { return bands_.column_kg_m2(from, b + d, i); });
}

// ---------------------------------------------------------------------------------------------------------------

HarrisPriesterAtmosphere::HarrisPriesterAtmosphere(const AtmosphereTables& t, double n, double f)
    : Atmosphere(false), min_(t.hp_min), max_(t.hp_max), n_(n), f_(f) {}

std::string HarrisPriesterAtmosphere::name() const {
  return fmt::format("Harris-Priester (mean activity), n = {:.3g}, orbit-averaged bulge fraction {:.3g}", n_, f_);
}

double HarrisPriesterAtmosphere::density_at_bulge_angle(double h, double psi) const {
  check_range(h);
  const double lo = min_.density_kg_m3(h), hi = max_.density_kg_m3(h);
  return lo + (hi - lo) * std::pow(std::abs(std::cos(psi / 2)), n_);
}

double HarrisPriesterAtmosphere::density_unchecked(double h, const AtmosphereState&) const {
  return (1 - f_) * min_.density_kg_m3(h) + f_ * max_.density_kg_m3(h);
}

double HarrisPriesterAtmosphere::column_unchecked(double a, double b, const AtmosphereState&) const {
  return (1 - f_) * min_.column_kg_m2(a, b) + f_ * max_.column_kg_m2(a, b);
}

double HarrisPriesterAtmosphere::exponent_from_inclination(double i_deg) {
  const double i = std::min(i_deg, 180.0 - i_deg);
  return 2.0 + 4.0 * i / 90.0;
}

double HarrisPriesterAtmosphere::sphere_average_fraction(double n) { return 2.0 / (n + 2.0); }

double HarrisPriesterAtmosphere::orbit_average_fraction(double n, double beta) {
  // Periodic integrand: the trapezoid rule converges spectrally.
  const int N = 512;
  double sum = 0;
  for (int k = 0; k < N; ++k) {
    const double u = 2 * constants::pi * k / N;
    sum += std::pow((1 + std::cos(beta) * std::cos(u)) / 2, n / 2);
  }
  return sum / N;
}

// ---------------------------------------------------------------------------------------------------------------

F107Atmosphere::F107Atmosphere(const AtmosphereTables& t, std::shared_ptr<const SolarFlux> flux)
    : Atmosphere(true), flux_(std::move(flux)) {
  for (int l = 0; l < kActivityLevels; ++l) {
    levels_[l] = t.activity[l];
    for (double rho : levels_[l].base_density_kg_m3) log_base_density_[l].push_back(std::log(rho));
    // The blends below read one band index for two levels: the columns of one table share its altitude nodes.
    if (levels_[l].base_altitude_m != levels_[0].base_altitude_m)
      throw std::logic_error("F107Atmosphere: the activity levels' altitude nodes differ");
  }
  // A constant flux is one blend for the whole decay: each band's blended ρ0 and 1/H (the column's terms) once.
  if (dynamic_cast<const ConstantFlux*>(flux_.get())) {
    constant_state_ = resolve(0);
    for (std::size_t i = 0; i < levels_[0].base_altitude_m.size(); ++i)
      constant_blend_.push_back(blended_band(constant_state_, i));
  }
}

std::pair<double, double> F107Atmosphere::blended_band(const AtmosphereState& st, std::size_t i) const {
  const int l = st.lower_level;
  const double w = st.weight;
  return {std::exp((1 - w) * log_base_density_[l][i] + w * log_base_density_[l + 1][i]),
          (1 - w) / levels_[l].scale_height_m[i] + w / levels_[l + 1].scale_height_m[i]};
}

std::string F107Atmosphere::name() const {
  return "density-by-activity table (CIRA-2012-style), log-interpolated in F10.7; " + flux_->describe();
}

void F107Atmosphere::bracket(double f, int& lower, double& w) {
  const double lo = level_f107_sfu(ActivityLevel::low), hi = level_f107_sfu(ActivityLevel::high_short_term);
  f = std::clamp(f, lo, hi);
  lower = 0;
  while (lower < kActivityLevels - 2 && f > level_f107_sfu(static_cast<ActivityLevel>(lower + 1))) ++lower;
  const double f0 = level_f107_sfu(static_cast<ActivityLevel>(lower));
  const double f1 = level_f107_sfu(static_cast<ActivityLevel>(lower + 1));
  w = (f - f0) / (f1 - f0);
}

AtmosphereState F107Atmosphere::resolve(double t) const {
  if (!constant_blend_.empty()) return constant_state_;  // the same flux, hence the same bracket, at every t
  AtmosphereState st;
  bracket(flux_->f107_sfu(t), st.lower_level, st.weight);
  return st;
}

inline double F107Atmosphere::blended_density(const AtmosphereState& st, std::size_t i, double h) const {
  const int l = st.lower_level;
  const double w = st.weight;
  const double a = levels_[l].density_in_band(i, h), b = levels_[l + 1].density_in_band(i, h);
  return std::exp((1 - w) * std::log(a) + w * std::log(b));
}

double F107Atmosphere::density_unchecked(double h, const AtmosphereState& st) const {
  return blended_density(st, levels_[0].band(h), h);  // the same band in every level (shared nodes)
}

double F107Atmosphere::shifted_density_sum(double h, const std::vector<double>& offsets,
                                           const AtmosphereState& st) const {
  return levels_[0].shifted_sum(h, offsets, [&](std::size_t i, double x, double) { return blended_density(st, i, x); });
}

// ∫ρ dh of the blend from `from` (in band i) to `to`: both columns share the table's altitude nodes, so the blend
// ρ_A^{1−w} ρ_B^w is exponential on each band, with 1/H = (1−w)/H_A + w/H_B; a constant flux's bands were blended
// once (constant_blend_).
double F107Atmosphere::blended_column(const AtmosphereState& st, double from, double to, std::size_t i) const {
  if (!constant_blend_.empty() && st.lower_level == constant_state_.lower_level &&
      st.weight == constant_state_.weight)
    return band_column(levels_[0], from, to, i, [&](std::size_t j) { return constant_blend_[j]; });
  return band_column(levels_[0], from, to, i, [&](std::size_t j) { return blended_band(st, j); });
}

double F107Atmosphere::column_unchecked(double from, double to, const AtmosphereState& st) const {
  return blended_column(st, from, to, levels_[0].band(from));
}

double F107Atmosphere::shifted_column_sum(double a, double b, const std::vector<double>& offsets,
                                          const AtmosphereState& st) const {
  return levels_[0].shifted_sum(
      a, offsets, [&](std::size_t i, double from, double d) { return blended_column(st, from, b + d, i); });
}

}  // namespace dtes::lifetime
