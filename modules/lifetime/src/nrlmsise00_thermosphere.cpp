// NRLMSISE-00 above 72.5 km (the reference's GTS7): the temperature profile from T∞, the lower-boundary
// temperature TLB and gradient S (each a global mean times 1 + G(L)), and for each species its diffusive density
// from its lower-boundary density at zlb = 120 km, blended below its turbopause with the fully mixed density and
// corrected for chemistry. Anomalous oxygen is a separate hot, isothermal component.
#include <algorithm>
#include <cmath>
#include <optional>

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

}  // namespace

ThermosphereDrivers thermosphere_drivers(const Situation& at, const SwitchFactors& sw, const Coefficients& c,
                                         const Phases& phases, ApActivity& activity, const DriverNeeds& need) {
  const auto& pdl = c.pdl;
  const auto& pdm = c.pdm;
  const auto& ptm = c.ptm;
  const auto& s = sw.main;
  // G(L) of thermosphere set k (kSetPt, kSetPs, kSetPd0 + row) and of lower-atmosphere set k (kSetPtl0 + row,
  // kSetPma0 + row), with the day's, place's and weather's shared parts.
  auto variation = [&](int k) {
    const SetPhases ph{phases.day.thermosphere[k], phases.place[k], phases.weather[k]};
    return thermosphere_expansion(thermosphere_set(c, k), at, sw, ph, activity);
  };
  auto lower_variation = [&](int k) {
    return lower_atmosphere_expansion(lower_set(c, k), at, sw, phases.day.lower[k], activity);
  };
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
      pdl[1][24] * (1.0 + s[5] * pdl[0][24] * at.legendre[0][1] * phases.day.thermosphere[kSetPt].annual_asym);
  // Lower-boundary densities, in the reference's order: N₂, He, O, O₂, Ar, H, N, anomalous O.
  constexpr int kRow[8] = {2, 0, 1, 4, 5, 6, 7, 8};  // c.pd row of each
  constexpr int kPdm[8] = {2, 0, 1, 3, 4, 5, 6, 7};  // c.pdm row of each
  for (int k = 0; k < 8; ++k)
    d.lower_boundary[k] = pdm[kPdm[k]][0] * std::exp(s[21] * variation(kSetPd0 + kRow[k])) * c.pd[kRow[k]][0];
  return d;
}

namespace {

// What every species' density at one altitude shares: the profile, the level, and the mixing anchors.
struct SpeciesAt {
  const ThermosphereProfile& profile;
  const ThermosphereProfile::Level& here;
  const Coefficients& c;
  const ThermosphereDrivers& drv;
  double z;
  bool mixing;   // switch 15: departures from diffusive equilibrium
  double xmm;    // mean molecular mass of the mixed atmosphere [amu]
  double zhm;    // blending scale length, shared by every species
  double b28;    // N₂'s mixed density at its turbopause (below 450 km; the ratio corrections' anchor)
  double solar;  // 1 + s₁·pdl[0][23]·(F10.7A − 150): the O and O₂ corrections' solar factor

  // A species with its own mixed profile: the mixed density at its turbopause zh, carried up with the mean mass.
  struct Mixed {
    double at_turbopause, at_altitude;
  };
  Mixed mixed_profile(double db, double zh, double mass, double alpha) const {
    const double b = profile.density(zh, db, mass - xmm, alpha - 1.0);
    return Mixed{b, profile.density(here, b, xmm, 0.0)};
  }
  // The diffusive density of lower-boundary species `k` (ThermosphereDrivers::lower_boundary) of mass m.
  double diffusive(int k, double mass, double alpha) const {
    return profile.density(here, drv.lower_boundary[k], mass, alpha);
  }
  // Blended with its mixed profile and corrected to its ground mixing ratio (He, O₂, Ar, H, N below their tops);
  // the correction's scale height and height are pdm[row][5]·pdl and pdm[row][4]·pdl at pdl[i / 100][i % 100] for
  // i = h_index, zh_index.
  double blend_to_mixing_ratio(double n, int k, int pdm_row, double mass, double alpha, double ratio_scale,
                               int h_index, int zh_index) const {
    const auto& pdm = c.pdm;
    const auto& pdl = c.pdl;
    const Mixed m = mixed_profile(drv.lower_boundary[k], pdm[pdm_row][2], mass, alpha);
    n = turbopause_blend(n, m.at_altitude, zhm, xmm, mass);
    const double rl = std::log(b28 * pdm[pdm_row][1] * ratio_scale / m.at_turbopause);
    return n * chemistry_correction(z, rl, pdm[pdm_row][5] * pdl[h_index / 100][h_index % 100],
                                    pdm[pdm_row][4] * pdl[zh_index / 100][zh_index % 100]);
  }
};

// He, O, O₂, Ar, H, N: each diffusive, then below its mixing top blended with its mixed profile and corrected for
// its ground mixing ratio and chemistry; `d` in GTS7's order (He, O, N₂, O₂, Ar, mass, H, N, anomalous O).
void minor_species(const SpeciesAt& a, std::array<double, 9>& d) {
  const auto& pdl = a.c.pdl;
  const auto& pdm = a.c.pdm;
  const double z = a.z;
  // He: diffusive, blended, and corrected to the specified mixing ratio at the ground.
  d[0] = a.diffusive(1, 4.0, kThermalDiffusion[0]);
  if (a.mixing && z < kMixingTop[0]) d[0] = a.blend_to_mixing_ratio(d[0], 1, 0, 4.0, kThermalDiffusion[0], 1.0, 101, 100);

  // O: blended; a solar-activity-dependent ratio correction and a chemistry (photochemical loss) correction.
  d[1] = a.diffusive(2, 16.0, kThermalDiffusion[1]);
  if (a.mixing && z <= kMixingTop[1]) {
    const SpeciesAt::Mixed m = a.mixed_profile(a.drv.lower_boundary[2], pdm[1][2], 16.0, kThermalDiffusion[1]);
    d[1] = turbopause_blend(d[1], m.at_altitude, a.zhm, a.xmm, 16.0);
    const double rl = pdm[1][1] * pdl[1][16] * a.solar;
    d[1] *= chemistry_correction2(z, rl, pdm[1][5] * pdl[1][3], pdm[1][4] * pdl[1][2], pdm[1][5] * pdl[1][4]);
    d[1] *= chemistry_correction(z, pdm[1][3] * pdl[1][14], pdm[1][7] * pdl[1][13], pdm[1][6] * pdl[1][12]);
  }

  // O₂: blended below 250 km; a departure from diffusive equilibrium above zlb at every altitude.
  d[3] = a.diffusive(3, 32.0, kThermalDiffusion[3]);
  if (a.mixing) {
    if (z <= kMixingTop[3]) d[3] = a.blend_to_mixing_ratio(d[3], 3, 3, 32.0, kThermalDiffusion[3], 1.0, 107, 106);
    const double rc32 = pdm[3][3] * pdl[1][23] * a.solar;
    d[3] *= chemistry_correction2(z, rc32, pdm[3][7] * pdl[1][22], pdm[3][6] * pdl[1][21], pdm[3][7] * pdl[0][22]);
  }

  // Ar.
  d[4] = a.diffusive(4, 40.0, kThermalDiffusion[4]);
  if (a.mixing && z <= kMixingTop[4]) d[4] = a.blend_to_mixing_ratio(d[4], 4, 4, 40.0, kThermalDiffusion[4], 1.0, 109, 108);

  // H and N: blended, ratio and chemistry corrections.
  d[6] = a.diffusive(5, 1.0, kThermalDiffusion[6]);
  if (a.mixing && z <= kMixingTop[6]) {
    d[6] = a.blend_to_mixing_ratio(d[6], 5, 5, 1.0, kThermalDiffusion[6], std::abs(pdl[1][17]), 111, 110);
    d[6] *= chemistry_correction(z, pdm[5][3] * pdl[1][20], pdm[5][7] * pdl[1][19], pdm[5][6] * pdl[1][18]);
  }
  d[7] = a.diffusive(6, 14.0, kThermalDiffusion[7]);
  if (a.mixing && z <= kMixingTop[7]) {
    d[7] = a.blend_to_mixing_ratio(d[7], 6, 6, 14.0, kThermalDiffusion[7], std::abs(pdl[0][2]), 1, 0);
    d[7] *= chemistry_correction(z, pdm[6][3] * pdl[0][5], pdm[6][7] * pdl[0][4], pdm[6][6] * pdl[0][3]);
  }
}

// Anomalous O: diffusive in an isothermal profile at its own temperature, times a factor that removes it below its
// reference altitude zmho with scale length zsht.
double anomalous_oxygen(double z, const Coefficients& c, const Gravity& g, const ThermosphereDrivers& drv,
                        const ThermosphereProfile& hot) {
  const auto& pdm = c.pdm;
  const double t_hot = hot_oxygen_temperature_K(c);
  const double hot_diffusive = hot.density(z, drv.lower_boundary[7], 16.0, kThermalDiffusion[8]);
  const double zsht = pdm[7][5], zmho = pdm[7][4];
  const double zsho = scale_height_km(g, zmho, 16.0, t_hot);
  const double n = hot_diffusive * std::exp(-zsht / zsho * (std::exp(-(z - zmho) / zsht) - 1.0));
  // Below za the hot profile's spline runs from T_hot (zero gradient) at za to the thermosphere's nodes; at storm
  // time its 1/T can cross zero there (MODEL.md §11). The reference release then returns (T(za)/T)·e^(−50), a
  // vanishing negative density (it adds < 1e-20 of the total); anomalous O is taken as 0 there, which agrees with
  // the release's total density to round-off.
  return std::isfinite(n) ? n : 0.0;
}

}  // namespace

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

ThermosphereProfile thermosphere_profile(const ThermosphereRegime& r, const ThermosphereDrivers& drv,
                                         const Coefficients& c, const Gravity& g) {
  return ThermosphereProfile(g, r.t_inf, drv.t_lb, c.ptm[5], r.shape, r.node_z, r.node_t, r.bottom_gradient, r.spline);
}

ThermosphereProfile hot_oxygen_profile(const ThermosphereRegime& r, const Coefficients& c, const Gravity& g) {
  const double t_hot = hot_oxygen_temperature_K(c);
  return ThermosphereProfile(g, t_hot, t_hot, c.ptm[5], r.shape, r.node_z, r.node_t, r.bottom_gradient, r.hot_spline);
}

UpperProfiles upper_profiles(const ThermosphereDrivers& drv, const Coefficients& c, const Gravity& g) {
  const double bottom = std::max(kMixingTopHighest, c.pdl[1][15]);
  const ThermosphereRegime r = thermosphere_regime(std::nextafter(bottom, 1e300), drv, c);
  return UpperProfiles{bottom, thermosphere_profile(r, drv, c, g), hot_oxygen_profile(r, c, g)};
}

Thermosphere thermosphere(double altitude_km, const ThermosphereDrivers& drv, const Situation& at,
                          const SwitchFactors& sw, const Coefficients& c, const Gravity& g, const UpperProfiles* upper) {
  const auto& pdl = c.pdl;
  const auto& pdm = c.pdm;
  const double z = altitude_km;
  const ThermosphereRegime r = thermosphere_regime(z, drv, c);
  Thermosphere out;
  out.exospheric_temperature_K = r.t_inf;
  out.bottom_node_temperature_K = r.node_t[4];
  out.bottom_node_gradient_K_km = r.bottom_gradient;

  const bool mixing_region = z <= kMixingTopHighest;
  // Above every mixing top and za the column's prebuilt profiles serve (the same regime, so the same values).
  const bool prebuilt = upper != nullptr && z > upper->bottom_km;
  std::optional<ThermosphereProfile> own;
  const ThermosphereProfile& profile = prebuilt ? upper->profile : own.emplace(thermosphere_profile(r, drv, c, g));
  const ThermosphereProfile::Level here = profile.level(z);  // shared by every species' density at z
  const bool mixing = sw.main[15] != 0;
  const double xmm = pdm[2][4];
  auto& d = out.d;

  // N₂: diffusive; the mixed profile anchored at its turbopause; the mixed density also anchors the others.
  const double db28 = drv.lower_boundary[0];
  d[2] = profile.density(here, db28, 28.0, kThermalDiffusion[2]);
  const double b28 = mixing_region
                         ? profile.density(pdm[2][2] * drv.turbopause, db28, 28.0 - xmm, kThermalDiffusion[2] - 1.0)
                         : 0.0;
  const double zhm = pdm[2][3] * pdl[1][5];
  if (z <= kMixingTop[2]) {
    out.mixed_n2_cm3 = profile.density(here, b28, xmm, kThermalDiffusion[2]);
    if (mixing) d[2] = turbopause_blend(d[2], out.mixed_n2_cm3, zhm, xmm, 28.0);
  }

  const SpeciesAt species{profile, here, c, drv, z, mixing, xmm, zhm, b28,
                          1.0 + sw.main[1] * pdl[0][23] * at.mean_minus_150};
  minor_species(species, d);
  std::optional<ThermosphereProfile> own_hot;
  d[8] = anomalous_oxygen(z, c, g, drv, prebuilt ? upper->hot : own_hot.emplace(hot_oxygen_profile(r, c, g)));
  d[5] = kAtomicMassGram * (4.0 * d[0] + 16.0 * d[1] + 28.0 * d[2] + 32.0 * d[3] + 40.0 * d[4] + d[6] + 14.0 * d[7]);
  out.temperature_K = here.temperature_K;
  return out;
}

}  // namespace dtes::lifetime::nrlmsise00::detail
