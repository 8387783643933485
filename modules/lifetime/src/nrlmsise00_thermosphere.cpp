// NRLMSISE-00 above 72.5 km (the reference's GTS7): the temperature profile from T∞, the lower-boundary
// temperature TLB and gradient S (each a global mean times 1 + G(L)), and for each species its diffusive density
// from its lower-boundary density at zlb = 120 km, blended below its turbopause with the fully mixed density and
// corrected for chemistry. Anomalous oxygen is a separate hot, isothermal component.
#include <algorithm>
#include <cmath>
#include <optional>
#include <span>

#include "nrlmsise00_detail.hpp"

namespace dtes::lifetime::nrlmsise00::detail {
namespace {

// Above these altitudes [km] the turbopause blending and mixing-ratio corrections no longer matter, per species:
// He, O, N₂, O₂, Ar, (unused), H, N.
constexpr double kMixingTop[8] = {200.0, 300.0, 160.0, 250.0, 240.0, 450.0, 320.0, 450.0};
// Above the highest of them no density below za is needed (the mixed profiles start at the turbopause heights).
constexpr double kMixingTopHighest = 450.0;
// Thermal-diffusion coefficients α: He, O, N₂, O₂, Ar, (mass slot), H, N, anomalous O.
constexpr double kThermalDiffusion[9] = {-0.38, 0.0, 0.0, 0.0, 0.17, 0.0, -0.38, 0.0, 0.0};

// The drivers from G(L) of thermosphere set k (kSetPt, kSetPs, kSetPd0 + row) and of lower-atmosphere set k
// (kSetPtl0 + row, kSetPma0 + row): `variation` and `lower_variation` give them, on the spot or from their parts.
template <class Variation, class LowerVariation>
ThermosphereDrivers drivers(const Situation& at, const SwitchFactors& sw, const Coefficients& c, const DayPhases& day,
                            Variation variation, LowerVariation lower_variation, const DriverNeeds& need) {
  const auto& pdl = c.pdl;
  const auto& pdm = c.pdm;
  const auto& ptm = c.ptm;
  const auto& s = sw.main;
  ThermosphereDrivers d;
  // The order of these calls matters: the lower-thermosphere nodes use the ap activity of the last call (TLB's
  // coefficients), and the caller's activity afterwards is that of the last species (anomalous O).
  d.t_inf_mean = ptm[0] * c.pt[0];
  d.t_inf_varied = need.t_inf ? ptm[0] * c.pt[0] * (1.0 + s[16] * variation(kSetPt)) : d.t_inf_mean;
  d.gradient_mean = ptm[3] * c.ps[0];
  d.gradient_varied = need.gradient ? ptm[3] * c.ps[0] * (1.0 + s[19] * variation(kSetPs)) : d.gradient_mean;
  d.t_lb = ptm[1] * (1.0 + s[17] * variation(kSetPd0 + 3)) * c.pd[3][0];

  // Node temperatures of the lower thermosphere (110, 100, 90, 72.5 km) and the gradient at 72.5 km: their
  // variations are insignificant for densities above 300 km, so only the means are used there.
  const double bottom_mean = ptm[4] * c.ptl[3][0];
  d.node_t_mean = {0.0, ptm[6] * c.ptl[0][0], ptm[2] * c.ptl[1][0], ptm[7] * c.ptl[2][0], bottom_mean};
  d.bottom_gradient_mean = ptm[8] * c.pma[8][0] * bottom_mean * bottom_mean / (bottom_mean * bottom_mean);
  d.node_t_varied = d.node_t_mean;
  d.bottom_gradient_varied = d.bottom_gradient_mean;
  if (need.lower_nodes) {
    auto& t = d.node_t_varied;
    t[1] = ptm[6] * c.ptl[0][0] / (1.0 - s[18] * lower_variation(kSetPtl0));
    t[2] = ptm[2] * c.ptl[1][0] / (1.0 - s[18] * lower_variation(kSetPtl0 + 1));
    t[3] = ptm[7] * c.ptl[2][0] / (1.0 - s[18] * lower_variation(kSetPtl0 + 2));
    t[4] = bottom_mean / (1.0 - s[18] * s[20] * lower_variation(kSetPtl0 + 3));
    d.bottom_gradient_varied = ptm[8] * c.pma[8][0] * (1.0 + s[18] * s[20] * lower_variation(kSetPma0 + 8)) * t[4] *
                               t[4] / (bottom_mean * bottom_mean);
  }
  // Turbopause height, with its seasonal-latitudinal (asymmetric annual) variation.
  // (sin(latitude) is P_1^0; cos(…) is T∞'s asymmetric annual phase, the same expression as in its expansion.)
  d.turbopause =
      pdl[1][24] * (1.0 + s[5] * pdl[0][24] * at.legendre[0][1] * day.thermosphere[kSetPt].annual_asym);
  // Lower-boundary densities, in the reference's order: N₂, He, O, O₂, Ar, H, N, anomalous O.
  constexpr int kRow[8] = {2, 0, 1, 4, 5, 6, 7, 8};  // c.pd row of each
  constexpr int kPdm[8] = {2, 0, 1, 3, 4, 5, 6, 7};  // c.pdm row of each
  for (int k = 0; k < 8; ++k)
    d.lower_boundary[k] = pdm[kPdm[k]][0] * std::exp(s[21] * variation(kSetPd0 + kRow[k])) * c.pd[kRow[k]][0];
  return d;
}

// Lower-atmosphere set k of the drivers (lower_variation's argument) as an index of ColumnParts::lower.
int lower_node_index(int k) { return k == kSetPma0 + 8 ? kLowerNodeSets - 1 : k - kSetPtl0; }

}  // namespace

ThermosphereDrivers thermosphere_drivers(const Situation& at, const SwitchFactors& sw, const Coefficients& c,
                                         const Phases& phases, ApActivity& activity, const DriverNeeds& need) {
  auto variation = [&](int k) {
    const SetPhases ph{phases.day.thermosphere[k], phases.place[k], phases.weather[k]};
    return thermosphere_expansion(thermosphere_set(c, k), at, sw, ph, activity);
  };
  auto lower_variation = [&](int k) {
    return lower_atmosphere_expansion(lower_set(c, k), at, sw, phases.day.lower[k], activity);
  };
  return drivers(at, sw, c, phases.day, variation, lower_variation, need);
}

ColumnParts column_parts(const Situation& at, const SwitchFactors& sw, const Coefficients& c, const Phases& phases) {
  ColumnParts parts;
  ApActivity& activity = parts.activity;
  auto variation = [&](int k) {
    const SetPhases ph{phases.day.thermosphere[k], phases.place[k], phases.weather[k]};
    parts.thermosphere[k] = thermosphere_parts(thermosphere_set(c, k), at, sw, ph, activity);
    return 0.0;
  };
  auto lower_variation = [&](int k) {
    parts.lower[lower_node_index(k)] =
        lower_atmosphere_parts(lower_set(c, k), at, sw, phases.day.lower[k], activity);
    return 0.0;
  };
  drivers(at, sw, c, phases.day, variation, lower_variation, DriverNeeds{});  // the same order of evaluation
  return parts;
}

Expansions expansions(const ColumnParts& parts, const Situation& at, const SwitchFactors& sw, const Coefficients& c) {
  Expansions g;
  for (int k = 0; k < kThermosphereSets; ++k)
    g.thermosphere[k] = thermosphere_expansion(thermosphere_set(c, k), parts.thermosphere[k], sw, at.f107_minus_mean,
                                               at.mean_minus_150);
  for (int k = 0; k < kLowerNodeSets; ++k)
    g.lower[k] = lower_atmosphere_expansion(lower_set(c, k < 4 ? kSetPtl0 + k : kSetPma0 + 8), parts.lower[k], sw,
                                            at.mean_minus_150);
  return g;
}

ThermosphereDrivers thermosphere_drivers(const Expansions& g, const Situation& at, const SwitchFactors& sw,
                                         const Coefficients& c, const DayPhases& day) {
  auto variation = [&](int k) { return g.thermosphere[k]; };
  auto lower_variation = [&](int k) { return g.lower[lower_node_index(k)]; };
  return drivers(at, sw, c, day, variation, lower_variation, DriverNeeds{});
}

namespace {

// What every species' density at one altitude shares: the regime's profiles and anchors, the level, the blending.
struct SpeciesAt {
  const RegimeProfiles& rp;
  const ThermosphereProfile::Level& here;
  const Coefficients& c;
  const ThermosphereDrivers& drv;
  double z;
  bool mixing;   // switch 15: departures from diffusive equilibrium
  double xmm;    // mean molecular mass of the mixed atmosphere [amu]
  double zhm;    // blending scale length, shared by every species
  double solar;  // 1 + s₁·pdl[0][23]·(F10.7A − 150): the O and O₂ corrections' solar factor
  const AltitudeParts& level;

  // The diffusive density of lower-boundary species `k` (ThermosphereDrivers::lower_boundary) of mass m.
  double diffusive(int k, double mass, double alpha) const {
    return rp.profile.density(here, drv.lower_boundary[k], mass, alpha);
  }
  // Blended with its mixed profile (the mixed density at its turbopause, anchor i, carried up with the mean mass).
  double blend(double n, int i, double mass) const {
    const double mixed = rp.profile.density(here, rp.anchor[i], xmm, 0.0);
    return turbopause_blend(n, mixed, zhm, xmm, mass);
  }
  // ... and corrected to its ground mixing ratio (He, O₂, Ar, H, N below their tops); the correction's scale height
  // and height are pdm[row][5]·pdl and pdm[row][4]·pdl at pdl[j / 100][j % 100] for j = h_index, zh_index.
  double blend_to_mixing_ratio(double n, int i, int pdm_row, double mass, int h_index, int zh_index) const {
    const auto& pdm = c.pdm;
    const auto& pdl = c.pdl;
    return blend(n, i, mass) * chemistry_correction(z, rp.ratio_log[i],
                                                    pdm[pdm_row][5] * pdl[h_index / 100][h_index % 100],
                                                    pdm[pdm_row][4] * pdl[zh_index / 100][zh_index % 100]);
  }
};

// The minor species in the order of RegimeProfiles::anchor: lower-boundary index, pdm row, mass, thermal
// diffusion, mixing top, and the scale of the ground mixing ratio (H's and N's carry a pdl factor).
struct MinorSpecies {
  int boundary, pdm_row;
  double mass, alpha, top;
};
constexpr MinorSpecies kMinor[6] = {{1, 0, 4.0, kThermalDiffusion[0], kMixingTop[0]},
                                    {2, 1, 16.0, kThermalDiffusion[1], kMixingTop[1]},
                                    {3, 3, 32.0, kThermalDiffusion[3], kMixingTop[3]},
                                    {4, 4, 40.0, kThermalDiffusion[4], kMixingTop[4]},
                                    {5, 5, 1.0, kThermalDiffusion[6], kMixingTop[6]},
                                    {6, 6, 14.0, kThermalDiffusion[7], kMixingTop[7]}};
double mixing_ratio_scale(const Coefficients& c, int i) {
  return i == 4 ? std::abs(c.pdl[1][17]) : i == 5 ? std::abs(c.pdl[0][2]) : 1.0;
}
// Whether minor species i is blended at altitude z (He below its top, the others at or below).
bool blended_at(int i, double z) { return i == 0 ? z < kMinor[i].top : z <= kMinor[i].top; }

// He, O, O₂, Ar, H, N: each diffusive, then below its mixing top blended with its mixed profile and corrected for
// its ground mixing ratio and chemistry; `d` in GTS7's order (He, O, N₂, O₂, Ar, mass, H, N, anomalous O).
void minor_species(const SpeciesAt& a, std::array<double, 9>& d) {
  const auto& pdl = a.c.pdl;
  const auto& pdm = a.c.pdm;
  const double z = a.z;
  const bool he = a.mixing && blended_at(0, z), o = a.mixing && blended_at(1, z), o2 = a.mixing && blended_at(2, z);
  const bool ar = a.mixing && blended_at(3, z), h = a.mixing && blended_at(4, z), n = a.mixing && blended_at(5, z);
  // He: diffusive, blended, and corrected to the specified mixing ratio at the ground.
  d[0] = a.diffusive(1, 4.0, kThermalDiffusion[0]);
  if (he) d[0] = a.blend_to_mixing_ratio(d[0], 0, 0, 4.0, 101, 100);

  // O: blended; a solar-activity-dependent ratio correction and a chemistry (photochemical loss) correction.
  d[1] = a.diffusive(2, 16.0, kThermalDiffusion[1]);
  if (o) {
    d[1] = a.blend(d[1], 1, 16.0);
    const double rl = pdm[1][1] * pdl[1][16] * a.solar;
    d[1] *= chemistry_correction2(z, rl, pdm[1][5] * pdl[1][3], pdm[1][4] * pdl[1][2], pdm[1][5] * pdl[1][4]);
    d[1] *= chemistry_correction(z, pdm[1][3] * pdl[1][14], pdm[1][7] * pdl[1][13], pdm[1][6] * pdl[1][12]);
  }

  // O₂: blended below 250 km; a departure from diffusive equilibrium above zlb at every altitude.
  d[3] = a.diffusive(3, 32.0, kThermalDiffusion[3]);
  if (a.mixing) {
    if (o2) d[3] = a.blend_to_mixing_ratio(d[3], 2, 3, 32.0, 107, 106);
    const double rc32 = pdm[3][3] * pdl[1][23] * a.solar;
    d[3] *= chemistry_correction2(a.level.o2, rc32);
  }

  // Ar.
  d[4] = a.diffusive(4, 40.0, kThermalDiffusion[4]);
  if (ar) d[4] = a.blend_to_mixing_ratio(d[4], 3, 4, 40.0, 109, 108);

  // H and N: blended, ratio and chemistry corrections.
  d[6] = a.diffusive(5, 1.0, kThermalDiffusion[6]);
  if (h) {
    d[6] = a.blend_to_mixing_ratio(d[6], 4, 5, 1.0, 111, 110);
    d[6] *= chemistry_correction(z, pdm[5][3] * pdl[1][20], pdm[5][7] * pdl[1][19], pdm[5][6] * pdl[1][18]);
  }
  d[7] = a.diffusive(6, 14.0, kThermalDiffusion[7]);
  if (n) {
    d[7] = a.blend_to_mixing_ratio(d[7], 5, 6, 14.0, 1, 0);
    d[7] *= chemistry_correction(z, pdm[6][3] * pdl[0][5], pdm[6][7] * pdl[0][4], pdm[6][6] * pdl[0][3]);
  }
}

// Anomalous O: diffusive in an isothermal profile at its own temperature, times a factor that removes it below its
// reference altitude zmho with scale length zsht.
double anomalous_oxygen(double z, const ThermosphereDrivers& drv, const ThermosphereProfile& hot,
                        const AltitudeParts& level) {
  const double hot_diffusive = hot.density(z, drv.lower_boundary[7], 16.0, kThermalDiffusion[8]);
  const double n = hot_diffusive * level.hot_oxygen_removal;
  // Below za the hot profile's spline runs from T_hot (zero gradient) at za to the thermosphere's nodes; at storm
  // time its 1/T can cross zero there (MODEL.md §11). The reference release then returns (T(za)/T)·e^(−50), a
  // vanishing negative density (it adds < 1e-20 of the total); anomalous O is taken as 0 there, which agrees with
  // the release's total density to round-off.
  return std::isfinite(n) ? n : 0.0;
}

}  // namespace

AltitudeParts altitude_parts(double z, const Coefficients& c, const Gravity& g) {
  const auto& pdm = c.pdm;
  const auto& pdl = c.pdl;
  AltitudeParts a;
  a.o2 = chemistry_transition(z, pdm[3][7] * pdl[1][22], pdm[3][6] * pdl[1][21], pdm[3][7] * pdl[0][22]);
  const double zsht = pdm[7][5], zmho = pdm[7][4];
  const double zsho = scale_height_km(g, zmho, 16.0, hot_oxygen_temperature_K(c));
  a.hot_oxygen_removal = std::exp(-zsht / zsho * (std::exp(-(z - zmho) / zsht) - 1.0));
  a.zeta = geopotential_km(g, z, c.ptm[5]);
  return a;
}

namespace {
// The species of UpperColumns in lower_boundary order (N₂, He, O, O₂, Ar, H, N): mass [amu], thermal diffusion.
constexpr double kUpperMass[kUpperSpecies] = {28.0, 4.0, 16.0, 32.0, 40.0, 1.0, 14.0};
constexpr double kUpperAlpha[kUpperSpecies] = {kThermalDiffusion[2], kThermalDiffusion[0], kThermalDiffusion[1],
                                               kThermalDiffusion[3], kThermalDiffusion[4], kThermalDiffusion[6],
                                               kThermalDiffusion[7]};
constexpr std::size_t kUpperChunk = 32;  // points per pass: the scratch arrays stay in L1
}  // namespace

namespace {

// One chunk of set_upper_columns: every array a local (so the loops vectorise), then copied out.
[[gnu::always_inline]] inline void upper_columns_chunk(UpperColumns& u, const double* g, const double* gravity_lb,
                                                       std::size_t base, std::size_t m, const SwitchFactors& sw,
                                                       const Coefficients& c) {
  constexpr int kRow[8] = {2, 0, 1, 4, 5, 6, 7, 8};  // as drivers(): c.pd row and c.pdm row of each species
  constexpr int kPdm[8] = {2, 0, 1, 3, 4, 5, 6, 7};
  const auto& sm = sw.main;
  const auto& ptm = c.ptm;
  const std::size_t n = u.n;
  auto set = [&](int k) { return g + static_cast<std::size_t>(k) * n + base; };  // set k's G(L) of the chunk
  // drivers(): the lower-boundary densities (their exponentials together), T∞, the gradient, TLB.
  double x[8][kUpperChunk] = {};
  for (int k = 0; k < 8; ++k)
    for (std::size_t j = 0; j < m; ++j) x[k][j] = sm[21] * set(kSetPd0 + kRow[k])[j];
  for (int k = 0; k < 8; ++k) exp_in_place(x[k], kUpperChunk);
  double t_inf[kUpperChunk], t_lb[kUpperChunk], t_span[kUpperChunk], s[kUpperChunk], minus_s[kUpperChunk];
  for (std::size_t j = 0; j < m; ++j) {
    t_inf[j] = ptm[0] * c.pt[0] * (1.0 + sm[16] * set(kSetPt)[j]);
    t_lb[j] = ptm[1] * (1.0 + sm[17] * set(kSetPd0 + 3)[j]) * c.pd[3][0];
    t_span[j] = t_inf[j] - t_lb[j];
    s[j] = ptm[3] * c.ps[0] * (1.0 + sm[19] * set(kSetPs)[j]) / t_span[j];
    minus_s[j] = -s[j];
  }
  auto out = [&](std::span<double> to, const double* from) { std::copy(from, from + m, to.data() + base); };
  out(u.t_inf, t_inf);
  out(u.t_span, t_span);
  out(u.t_lb, t_lb);
  out(u.minus_s, minus_s);
  // ThermosphereProfile's constants of each species (set_upper_column's, column by column before).
  const double* g_lb = gravity_lb + base;
  double power[kUpperChunk], decay[kUpperChunk], boundary[kUpperChunk];
  for (int k = 0; k < kUpperSpecies; ++k) {
    for (std::size_t j = 0; j < m; ++j) {
      const double gamma = kUpperMass[k] * g_lb[j] / (s[j] * kGasConstant * t_inf[j]);
      power[j] = 1.0 + kUpperAlpha[k] + gamma;
      decay[j] = -s[j] * gamma;
      boundary[j] = c.pdm[kPdm[k]][0] * x[k][j] * c.pd[kRow[k]][0];
    }
    out(u.power[k], power);
    out(u.decay[k], decay);
    out(u.boundary[k], boundary);
  }
  const double hot_t = hot_oxygen_temperature_K(c);
  for (std::size_t j = 0; j < m; ++j) {
    const double hot_gamma = 16.0 * g_lb[j] / (s[j] * kGasConstant * hot_t);
    decay[j] = -s[j] * hot_gamma;
    boundary[j] = c.pdm[kPdm[7]][0] * x[7][j] * c.pd[kRow[7]][0];
    u.closed_form[base + j] = !(t_inf[j] == t_lb[j]);
  }
  out(u.hot_decay, decay);
  out(u.hot_boundary, boundary);
}

[[gnu::always_inline]] inline void upper_columns_body(UpperColumns& u, const double* g, const double* gravity_lb,
                                                      const SwitchFactors& sw, const Coefficients& c) {
  for (std::size_t base = 0; base < u.n; base += kUpperChunk)
    upper_columns_chunk(u, g, gravity_lb, base, std::min(kUpperChunk, u.n - base), sw, c);
}
#if defined(__x86_64__)
// The same loops with 4 lanes (cpu_has_avx2).
__attribute__((target("avx2"))) void set_upper_columns_avx2(UpperColumns& u, const double* g,
                                                            const double* gravity_lb, const SwitchFactors& sw,
                                                            const Coefficients& c) {
  upper_columns_body(u, g, gravity_lb, sw, c);
}
#endif

}  // namespace

void set_upper_columns(UpperColumns& u, const double* g, const double* gravity_lb, const SwitchFactors& sw,
                       const Coefficients& c, double solar) {
  u.o2_ratio = c.pdm[3][3] * c.pdl[1][23] * solar;
#if defined(__x86_64__)
  if (cpu_has_avx2()) return set_upper_columns_avx2(u, g, gravity_lb, sw, c);
#endif
  upper_columns_body(u, g, gravity_lb, sw, c);
}

namespace {

[[gnu::always_inline]] inline void upper_drag_densities_body(const UpperColumns& u, const AltitudeParts* level,
                                                             std::size_t first, std::size_t count, double* kg_m3) {
  const double log50 = std::log(50.0);
  for (std::size_t base = first; base < first + count; base += kUpperChunk) {
    const std::size_t m = std::min(kUpperChunk, first + count - base);
    // Each exponential's arguments for the chunk's points, then exp_in_place on them all; the padding lanes beyond m
    // take e^0.
    double zeta[kUpperChunk], log_t[kUpperChunk], mass[kUpperChunk];
    std::array<double[kUpperChunk], kUpperSpecies> n;
    double level_x[kUpperChunk] = {}, o2_x[kUpperChunk] = {}, hot_x[kUpperChunk] = {};
    // The level: T = T∞ − (T∞ − TLB)·e^(−s·ζ) and ln(TLB/T).
    for (std::size_t j = 0; j < m; ++j) {
      zeta[j] = level[base + j].zeta;
      level_x[j] = u.minus_s[base + j] * zeta[j];
    }
    exp_in_place(level_x, kUpperChunk);
    for (std::size_t j = 0; j < m; ++j) {
      const std::size_t i = base + j;
      log_t[j] = std::log(u.t_lb[i] / (u.t_inf[i] - u.t_span[i] * level_x[j]));
    }
    // Each species' diffusive density (ThermosphereProfile::density above za).
    for (int k = 0; k < kUpperSpecies; ++k) {
      const double *power = u.power[k].data() + base, *decay = u.decay[k].data() + base;
      double* x = n[k];
      for (std::size_t j = 0; j < m; ++j) x[j] = power[j] * log_t[j] + std::min(decay[j] * zeta[j], log50);
      std::fill(x + m, x + kUpperChunk, 0.0);
      exp_in_place(x, kUpperChunk);
      const double* boundary = u.boundary[k].data() + base;
      for (std::size_t j = 0; j < m; ++j) x[j] *= boundary[j];
    }
    // O₂'s departure from diffusive equilibrium (chemistry_correction2: 1 above its transition, else an exponential).
    for (std::size_t j = 0; j < m; ++j) {
      const ChemistryTransition& t = level[base + j].o2;
      o2_x[j] = t.e1 < -70.0 && t.e2 < -70.0 ? u.o2_ratio : u.o2_ratio / (1.0 + 0.5 * t.sum);
    }
    exp_in_place(o2_x, kUpperChunk);
    // Anomalous O: isothermal (ln(TLB/T) = 0), times its removal factor (anomalous_oxygen()).
    for (std::size_t j = 0; j < m; ++j) hot_x[j] = std::min(u.hot_decay[base + j] * zeta[j], log50);
    exp_in_place(hot_x, kUpperChunk);
    for (std::size_t j = 0; j < m; ++j) {
      const std::size_t i = base + j;
      const ChemistryTransition& t = level[i].o2;
      if (!(t.e1 > 70.0 || t.e2 > 70.0)) n[3][j] *= o2_x[j];
      mass[j] = kAtomicMassGram * (4.0 * n[1][j] + 16.0 * n[2][j] + 28.0 * n[0][j] + 32.0 * n[3][j] +
                                   40.0 * n[4][j] + n[5][j] + 14.0 * n[6][j]);
      const double hot = u.hot_boundary[i] * hot_x[j] * level[i].hot_oxygen_removal;
      kg_m3[j + base - first] = (mass[j] + kAtomicMassGram * 16.0 * (std::isfinite(hot) ? hot : 0.0)) * 1.0e3;
    }
  }
}

#if defined(__x86_64__)
// The same loops with 4 lanes (cpu_has_avx2).
__attribute__((target("avx2"))) void upper_drag_densities_avx2(const UpperColumns& u, const AltitudeParts* level,
                                                               std::size_t first, std::size_t count, double* kg_m3) {
  upper_drag_densities_body(u, level, first, count, kg_m3);
}
#endif

}  // namespace

void upper_drag_densities(const UpperColumns& u, const AltitudeParts* level, std::size_t first, std::size_t count,
                          double* kg_m3) {
#if defined(__x86_64__)
  if (cpu_has_avx2()) return upper_drag_densities_avx2(u, level, first, count, kg_m3);
#endif
  upper_drag_densities_body(u, level, first, count, kg_m3);
}

ThermosphereRegime thermosphere_regime(double z, const ThermosphereDrivers& drv, const Coefficients& c) {
  const double z_a = c.pdl[1][15];
  ThermosphereRegime r;
  r.node_z = {z_a, 110.0, 100.0, 90.0, 72.5};
  // T∞ varies only where it matters (above za); the gradient only above 72.5 km; the lower nodes below 300 km.
  r.t_inf = z > z_a ? drv.t_inf_varied : drv.t_inf_mean;
  r.gradient = z > r.node_z[4] ? drv.gradient_varied : drv.gradient_mean;
  r.shape = r.gradient / (r.t_inf - drv.t_lb);  // the Bates shape factor s
  r.node_t = z < 300.0 ? drv.node_t_varied : drv.node_t_mean;
  r.bottom_gradient = z < 300.0 ? drv.bottom_gradient_varied : drv.bottom_gradient_mean;
  r.spline = z <= kMixingTopHighest || z < z_a;  // the mixed profiles start at the turbopause heights, below za
  r.hot_spline = z < z_a;
  return r;
}

RegimeProfiles regime_profiles(const ThermosphereRegime& r, const ThermosphereDrivers& drv, const Coefficients& c,
                               const Gravity& g, double lowest_km, bool mixing) {
  const auto& pdm = c.pdm;
  const double t_hot = hot_oxygen_temperature_K(c);
  RegimeProfiles rp{r,
                    ThermosphereProfile(g, r.t_inf, drv.t_lb, c.ptm[5], r.shape, r.node_z, r.node_t, r.bottom_gradient,
                                        r.spline),
                    ThermosphereProfile(g, t_hot, t_hot, c.ptm[5], r.shape, r.node_z, r.node_t, r.bottom_gradient,
                                        r.hot_spline)};
  const double xmm = pdm[2][4];
  // N₂'s mixed density at its turbopause: the anchor of every mixing correction, all of them below 450 km.
  if (lowest_km <= kMixingTopHighest)
    rp.b28 = rp.profile.density(pdm[2][2] * drv.turbopause, drv.lower_boundary[0], 28.0 - xmm,
                                kThermalDiffusion[2] - 1.0);
  for (int i = 0; i < 6; ++i) {
    const MinorSpecies& m = kMinor[i];
    if (!mixing || !blended_at(i, lowest_km)) continue;
    rp.anchor[i] = rp.profile.density(pdm[m.pdm_row][2], drv.lower_boundary[m.boundary], m.mass - xmm, m.alpha - 1.0);
    if (i != 1) rp.ratio_log[i] = std::log(rp.b28 * pdm[m.pdm_row][1] * mixing_ratio_scale(c, i) / rp.anchor[i]);
  }
  return rp;
}

Thermosphere thermosphere(double altitude_km, const ThermosphereDrivers& drv, const Situation& at,
                          const SwitchFactors& sw, const Coefficients& c, const Gravity& g,
                          const RegimeProfiles* shared, const AltitudeParts* level) {
  const auto& pdl = c.pdl;
  const auto& pdm = c.pdm;
  const double z = altitude_km;
  const bool mixing = sw.main[15] != 0;
  const ThermosphereRegime r = thermosphere_regime(z, drv, c);
  std::optional<RegimeProfiles> own;
  const RegimeProfiles& rp =
      shared != nullptr && shared->regime == r ? *shared : own.emplace(regime_profiles(r, drv, c, g, z, mixing));
  Thermosphere out;
  out.exospheric_temperature_K = r.t_inf;
  out.bottom_node_temperature_K = r.node_t[4];
  out.bottom_node_gradient_K_km = r.bottom_gradient;

  const ThermosphereProfile::Level here = rp.profile.level(z);  // shared by every species' density at z
  const double xmm = pdm[2][4];
  auto& d = out.d;

  // N₂: diffusive; the mixed profile anchored at its turbopause; the mixed density also anchors the others.
  d[2] = rp.profile.density(here, drv.lower_boundary[0], 28.0, kThermalDiffusion[2]);
  const double zhm = pdm[2][3] * pdl[1][5];
  if (z <= kMixingTop[2]) {
    out.mixed_n2_cm3 = rp.profile.density(here, rp.b28, xmm, kThermalDiffusion[2]);
    if (mixing) d[2] = turbopause_blend(d[2], out.mixed_n2_cm3, zhm, xmm, 28.0);
  }

  std::optional<AltitudeParts> own_level;
  const AltitudeParts& lv = level != nullptr ? *level : own_level.emplace(altitude_parts(z, c, g));
  const SpeciesAt species{rp, here, c, drv, z, mixing, xmm, zhm, 1.0 + sw.main[1] * pdl[0][23] * at.mean_minus_150, lv};
  minor_species(species, d);
  d[8] = anomalous_oxygen(z, drv, rp.hot, lv);
  d[5] = kAtomicMassGram * (4.0 * d[0] + 16.0 * d[1] + 28.0 * d[2] + 32.0 * d[3] + 40.0 * d[4] + d[6] + 14.0 * d[7]);
  out.temperature_K = here.temperature_K;
  return out;
}

}  // namespace dtes::lifetime::nrlmsise00::detail
