// NRLMSISE-00: the thermosphere's G(L) from its F10.7-free parts (nrlmsise00_detail.hpp's ThermosphereParts) and
// the weather's F10.7 departures — one column, or many stored field by field (ThermospherePartsColumns, the orbit
// batch's: issue #24). Every path gives the bits of the whole expansion.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "nrlmsise00_detail.hpp"

namespace dtes::lifetime::nrlmsise00::detail {

namespace {

// What the F10.7 factors of one set's expansion share for every column of one weather (computed once per batch).
struct SolarFactors {
  double t0, solar_annual, solar_tides;  // the solar term t[0]; the modulation of the annual term and the tides
  double dfa, swc1;                      // for the zonal term's own dfa·swc₁
  double longitude, ut, ut_longitude;    // 1 + p80·dfa·swc₁, 1 + p81·dfa·swc₁, 1 + p137·dfa·swc₁
  bool diurnal, semidiurnal, terdiurnal, longitudinal;  // the switches that keep those terms
  std::array<double, 14> weight;                        // |switch i + 1|
};

SolarFactors solar_factors(const Coefficients::Row150& p, const SwitchFactors& sw, double f107_minus_mean,
                           double mean_minus_150) {
  const auto& swc = sw.cross;
  // Solar activity: linear and quadratic in the short-term and long-term F10.7 departures; it modulates the
  // annual term and the tides.
  const double df = f107_minus_mean, dfa = mean_minus_150;
  SolarFactors f;
  f.t0 = p[19] * df * (1.0 + p[59] * dfa) + p[20] * df * df + p[21] * dfa + p[29] * dfa * dfa;
  f.solar_annual = 1.0 + (p[47] * dfa + p[19] * df + p[20] * df * df) * swc[1];
  f.solar_tides = 1.0 + (p[49] * dfa + p[19] * df + p[20] * df * df) * swc[1];
  f.dfa = dfa;
  f.swc1 = swc[1];
  f.longitude = 1.0 + p[80] * dfa * swc[1];
  f.ut = 1.0 + p[81] * dfa * swc[1];
  f.ut_longitude = 1.0 + p[137] * dfa * swc[1];
  f.diurnal = sw.main[7] != 0;
  f.semidiurnal = sw.main[8] != 0;
  f.terdiurnal = sw.main[14] != 0;
  f.longitudinal = sw.main[10] != 0 && sw.main[11] != 0;
  for (int i = 0; i < 14; ++i) f.weight[i] = std::abs(sw.main[i + 1]);
  return f;
}

// G(L) = p30 + Σ |switch| t[i], each term as the whole expansion computes it.
inline double combine_thermosphere(double p30, const ThermosphereParts& parts, const SolarFactors& f) {
  std::array<double, 14> t{};  // the term groups, t[i] weighted by switch i + 1
  t[0] = f.t0;
  t[1] = parts.zonal + parts.zonal_solar * f.dfa * f.swc1 + parts.zonal_tail;
  t[2] = parts.annual_sym;
  t[3] = parts.semiannual_sym;
  t[4] = f.solar_annual * parts.annual * parts.annual_cos;
  t[5] = parts.semiannual_asym;
  if (f.diurnal) t[6] = f.solar_tides * parts.diurnal;
  if (f.semidiurnal) t[7] = f.solar_tides * parts.semidiurnal;
  t[8] = parts.geomagnetic;
  if (f.longitudinal) t[10] = f.longitude * parts.longitude;
  if (parts.has_ut) t[11] = parts.ut_latitude * f.ut * parts.ut_seasonal * parts.ut;
  if (parts.has_ut_longitude) t[11] += parts.ut_longitude * f.ut_longitude;
  t[12] = parts.mixed_activity;
  if (f.terdiurnal) t[13] = f.solar_tides * parts.terdiurnal;
  double g = p30;
  for (int i = 0; i < 14; ++i) g += f.weight[i] * t[i];
  return g;
}

}  // namespace

double thermosphere_expansion(const Coefficients::Row150& p, const ThermosphereParts& parts, const SwitchFactors& sw,
                              double f107_minus_mean, double mean_minus_150) {
  return combine_thermosphere(p[30], parts, solar_factors(p, sw, f107_minus_mean, mean_minus_150));
}

namespace {

using Columns = ThermospherePartsColumns;

bool finite(const SolarFactors& f) {
  for (const double v : {f.t0, f.solar_annual, f.solar_tides, f.dfa, f.swc1, f.longitude, f.ut, f.ut_longitude})
    if (!std::isfinite(v)) return false;
  return true;
}

bool standard(const SolarFactors& f) {
  bool all = f.diurnal && f.semidiurnal && f.terdiurnal && f.longitudinal;
  for (const double w : f.weight) all = all && w == 1.0;
  return all;
}

}  // namespace

ThermospherePartsColumns::ThermospherePartsColumns(const ThermosphereParts* parts, std::size_t n, double p30,
                                                   const ThermospherePartsColumns* like)
    : n_(n) {
  if (n == 0) return;
  has_ut = parts[0].has_ut;
  has_ut_longitude = parts[0].has_ut_longitude;
  for (std::size_t i = 0; i < n; ++i)
    if (parts[i].has_ut != has_ut || parts[i].has_ut_longitude != has_ut_longitude)
      throw std::logic_error("nrlmsise00::ThermospherePartsColumns: columns of one set with different UT terms");
  // Which fields are ±0 in every column, which have one value (bitwise) in every column, and whether every value is
  // finite (see the header: only then are zero terms dropped).
  std::array<bool, kFields> zero, same;
  exact_skips_ = !std::signbit(p30);
  for (int f = 0; f < kFields; ++f) {
    bool all_zero = true, all_finite = true, all_same = true;
    const std::uint64_t first = std::bit_cast<std::uint64_t>(parts[0].*kMember[f]);
    for (std::size_t i = 0; i < n; ++i) {
      const double v = parts[i].*kMember[f];
      all_zero = all_zero && v == 0.0;
      all_finite = all_finite && std::isfinite(v);
      all_same = all_same && std::bit_cast<std::uint64_t>(v) == first;
    }
    zero[f] = all_zero;
    same[f] = all_same;
    exact_skips_ = exact_skips_ && all_finite;
  }
  auto equals_like = [&](int f) {
    const double* v = like && like->n_ == n ? like->field_[f] : nullptr;
    if (!v) return false;
    for (std::size_t i = 0; i < n; ++i)
      if (std::bit_cast<std::uint64_t>(v[i]) != std::bit_cast<std::uint64_t>(parts[i].*kMember[f])) return false;
    return true;
  };
  // (a field dropped reads as +0: see thermosphere_expansions)
  std::array<int, kFields> slot;  // -1: dropped or uniform; -2: shared with `like`; else its row here
  int stored = 0;
  for (int f = 0; f < kFields; ++f) {
    uniform_[f] = same[f] && !(exact_skips_ && zero[f]);
    uniform_value_[f] = uniform_[f] ? parts[0].*kMember[f] : 0.0;
    slot[f] = (exact_skips_ && zero[f]) || uniform_[f] ? -1 : equals_like(f) ? -2 : stored++;
  }
  auto values = std::make_shared<std::vector<double>>(static_cast<std::size_t>(stored) * n);
  bool shares = false;
  for (int f = 0; f < kFields; ++f) {
    if (slot[f] == -2) {
      field_[f] = like->field_[f];
      shares = true;
    } else if (slot[f] >= 0) {
      double* out = values->data() + static_cast<std::size_t>(slot[f]) * n;
      for (std::size_t i = 0; i < n; ++i) out[i] = parts[i].*kMember[f];
      field_[f] = out;
    }
  }
  values_ = std::move(values);
  if (shares) {
    shared_ = like->shared_;
    shared_.push_back(like->values_);
  }
}

ThermosphereParts ThermospherePartsColumns::column(std::size_t i) const {
  ThermosphereParts q;
  q.has_ut = has_ut;
  q.has_ut_longitude = has_ut_longitude;
  for (int f = 0; f < kFields; ++f) {
    const auto field = static_cast<Field>(f);
    if (const double* v = this->field(field)) q.*kMember[f] = v[i];
    if (uniform(field)) q.*kMember[f] = uniform_value(field);
  }
  return q;
}

namespace {

// The combination of the standard switches, one column per iteration over contiguous fields (so the loop
// vectorises): combine_thermosphere's sum term by term in its order, without its multiplications by 1 (exact) and
// its tests of the switches.
struct CombineInputs {
  std::array<const double*, Columns::kFields> field;
  double start;  // p30 + t[0]
  SolarFactors f;
};
[[gnu::always_inline]] inline void combine_standard(const CombineInputs& in, std::size_t n, double* __restrict g) {
  // (__restrict: g is none of the fields, so the loop needs no overlap tests to vectorise; fields may share the
  // zeros, which are only read.)
  const auto& v = in.field;
  const double* __restrict zonal = v[Columns::kZonal];
  const double* __restrict zonal_solar = v[Columns::kZonalSolar];
  const double* __restrict zonal_tail = v[Columns::kZonalTail];
  const double* __restrict annual_sym = v[Columns::kAnnualSym];
  const double* __restrict semiannual_sym = v[Columns::kSemiannualSym];
  const double* __restrict annual = v[Columns::kAnnual];
  const double* __restrict annual_cos = v[Columns::kAnnualCos];
  const double* __restrict semiannual_asym = v[Columns::kSemiannualAsym];
  const double* __restrict diurnal = v[Columns::kDiurnal];
  const double* __restrict semidiurnal = v[Columns::kSemidiurnal];
  const double* __restrict geomagnetic = v[Columns::kGeomagnetic];
  const double* __restrict longitude = v[Columns::kLongitude];
  const double* __restrict ut_latitude = v[Columns::kUtLatitude];
  const double* __restrict ut_seasonal = v[Columns::kUtSeasonal];
  const double* __restrict ut = v[Columns::kUt];
  const double* __restrict ut_longitude = v[Columns::kUtLongitude];
  const double* __restrict mixed_activity = v[Columns::kMixedActivity];
  const double* __restrict terdiurnal = v[Columns::kTerdiurnal];
  const SolarFactors f = in.f;
  const double start = in.start;
  for (std::size_t i = 0; i < n; ++i) {
    double sum = start;
    sum += zonal[i] + zonal_solar[i] * f.dfa * f.swc1 + zonal_tail[i];
    sum += annual_sym[i];
    sum += semiannual_sym[i];
    sum += f.solar_annual * annual[i] * annual_cos[i];
    sum += semiannual_asym[i];
    sum += f.solar_tides * diurnal[i];
    sum += f.solar_tides * semidiurnal[i];
    sum += geomagnetic[i];
    // (t[9] is 0.)
    sum += f.longitude * longitude[i];
    sum += ut_latitude[i] * f.ut * ut_seasonal[i] * ut[i] + ut_longitude[i] * f.ut_longitude;
    sum += mixed_activity[i];
    sum += f.solar_tides * terdiurnal[i];
    g[i] = sum;
  }
}

#if defined(__x86_64__)
// The same loop with 4 lanes (cpu_has_avx2).
__attribute__((target("avx2"))) void combine_standard_avx2(const CombineInputs& in, std::size_t n, double* g) {
  combine_standard(in, n, g);
}
#endif
void combine_standard_default(const CombineInputs& in, std::size_t n, double* g) { combine_standard(in, n, g); }

}  // namespace

// The standard switches with finite factors and exact skips: combine_standard above, a field not stored (±0 in every
// column) read as +0 and the term t[9] = 0 not added. Exact: a round-to-nearest sum is −0 only if every addend is −0, and p30 (its first) is not (checked), so no
// partial sum is −0 and adding ±0 leaves it unchanged; a term with a ±0 piece in place of another ±0 differs at most
// in the sign of a zero (e.g. zonal + (±0) + tail, or the UT term of a set without one: (±0)·f·(±0)·(±0) + (±0) where
// the expansion adds 0.0), its products with a zero factor staying ±0 as every part and factor is finite (checked).
void thermosphere_expansions(const Coefficients::Row150& p, const ThermospherePartsColumns& q,
                             const SwitchFactors& sw, double f107_minus_mean, double mean_minus_150,
                             double* __restrict g) {
  const SolarFactors f = solar_factors(p, sw, f107_minus_mean, mean_minus_150);
  const std::size_t n = q.size();
  if (!q.exact_skips() || !standard(f) || !finite(f)) {
    for (std::size_t i = 0; i < n; ++i) g[i] = combine_thermosphere(p[30], q.column(i), f);
    return;
  }
  // What a field not stored reads: zeros (a dropped field) or its one value in each column (a uniform one).
  thread_local std::vector<double> zeros, uniform_rows;
  if (zeros.size() < n) zeros.assign(n, 0.0);
  if (uniform_rows.size() < Columns::kFields * n) uniform_rows.resize(Columns::kFields * n);
  CombineInputs in{{}, p[30] + f.t0, f};
  for (int k = 0; k < Columns::kFields; ++k) {
    const auto field = static_cast<Columns::Field>(k);
    if (const double* v = q.field(field)) {
      in.field[k] = v;
    } else if (q.uniform(field)) {
      double* row = uniform_rows.data() + static_cast<std::size_t>(k) * n;
      std::fill(row, row + n, q.uniform_value(field));
      in.field[k] = row;
    } else {
      in.field[k] = zeros.data();
    }
  }
#if defined(__x86_64__)
  if (cpu_has_avx2()) return combine_standard_avx2(in, n, g);
#endif
  combine_standard_default(in, n, g);
}

}  // namespace dtes::lifetime::nrlmsise00::detail
