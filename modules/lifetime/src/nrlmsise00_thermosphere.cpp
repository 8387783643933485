// NRLMSISE-00 above 72.5 km (the reference's GTS7): the temperature profile from T∞, the lower-boundary
// temperature TLB and gradient S (each a global mean times 1 + G(L)), and for each species its diffusive density
// from its lower-boundary density at zlb = 120 km, blended below its turbopause with the fully mixed density and
// corrected for chemistry. Anomalous oxygen is a separate hot, isothermal component.
#include <cmath>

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

Thermosphere thermosphere(double altitude_km, const ThermosphereDrivers& drv, const Situation& at,
                          const SwitchFactors& sw, const Coefficients& c, const Gravity& g) {
  const auto& pdl = c.pdl;
  const auto& pdm = c.pdm;
  const auto& ptm = c.ptm;
  const auto& s = sw.main;
  const double z = altitude_km;
  const double z_a = pdl[1][15];  // junction of the Bates profile and the lower-thermosphere spline
  std::array<double, 5> node_z = {z_a, 110.0, 100.0, 90.0, 72.5};

  Thermosphere out;
  // T∞ varies only where it matters (above za); the gradient only above 72.5 km; the lower nodes below 300 km.
  const double t_inf = z > z_a ? drv.t_inf_varied : drv.t_inf_mean;
  const double gradient = z > node_z[4] ? drv.gradient_varied : drv.gradient_mean;
  const double t_lb = drv.t_lb;
  const double shape = gradient / (t_inf - t_lb);  // the Bates shape factor s
  std::array<double, 5> node_t = z < 300.0 ? drv.node_t_varied : drv.node_t_mean;
  const double bottom_gradient = z < 300.0 ? drv.bottom_gradient_varied : drv.bottom_gradient_mean;
  out.exospheric_temperature_K = t_inf;
  out.bottom_node_temperature_K = node_t[4];
  out.bottom_node_gradient_K_km = bottom_gradient;

  const double z_lb = ptm[5];
  const bool mixing_region = z <= kMixingTopHighest;
  const ThermosphereProfile profile(g, t_inf, t_lb, z_lb, shape, node_z, node_t, bottom_gradient,
                                    mixing_region || z < z_a);
  const ThermosphereProfile::Level here = profile.level(z);  // shared by every species' density at z
  const bool mixing = sw.main[15] != 0;
  const double xmm = pdm[2][4];  // mean molecular mass of the mixed atmosphere [amu]
  const double turbopause = drv.turbopause;
  const double zhm = pdm[2][3] * pdl[1][5];  // blending scale length, shared by every species
  auto& d = out.d;

  // N₂: diffusive; the mixed profile anchored at its turbopause; the mixed density also anchors the others.
  const double db28 = drv.lower_boundary[0];
  d[2] = profile.density(here, db28, 28.0, kThermalDiffusion[2]);
  // N₂'s mixed density at its turbopause: the anchor of every mixing correction, all of them below 450 km.
  const double b28 =
      mixing_region ? profile.density(pdm[2][2] * turbopause, db28, 28.0 - xmm, kThermalDiffusion[2] - 1.0) : 0.0;
  if (z <= kMixingTop[2]) {
    out.mixed_n2_cm3 = profile.density(here, b28, xmm, kThermalDiffusion[2]);
    if (mixing) d[2] = turbopause_blend(d[2], out.mixed_n2_cm3, zhm, xmm, 28.0);
  }

  // A species with its own mixed profile: the mixed density at its turbopause zh, carried up with the mean mass.
  struct Mixed {
    double at_turbopause, at_altitude;
  };
  auto mixed_profile = [&](double db, double zh, double mass, double alpha) {
    const double b = profile.density(zh, db, mass - xmm, alpha - 1.0);
    return Mixed{b, profile.density(here, b, xmm, 0.0)};
  };

  // He: diffusive, blended, and corrected to the specified mixing ratio at the ground.
  const double db04 = drv.lower_boundary[1];
  d[0] = profile.density(here, db04, 4.0, kThermalDiffusion[0]);
  if (mixing && z < kMixingTop[0]) {
    const Mixed m = mixed_profile(db04, pdm[0][2], 4.0, kThermalDiffusion[0]);
    d[0] = turbopause_blend(d[0], m.at_altitude, zhm, xmm, 4.0);
    const double rl = std::log(b28 * pdm[0][1] / m.at_turbopause);
    d[0] *= chemistry_correction(z, rl, pdm[0][5] * pdl[1][1], pdm[0][4] * pdl[1][0]);
  }

  // O: blended; a solar-activity-dependent ratio correction and a chemistry (photochemical loss) correction.
  const double db16 = drv.lower_boundary[2];
  d[1] = profile.density(here, db16, 16.0, kThermalDiffusion[1]);
  if (mixing && z <= kMixingTop[1]) {
    const Mixed m = mixed_profile(db16, pdm[1][2], 16.0, kThermalDiffusion[1]);
    d[1] = turbopause_blend(d[1], m.at_altitude, zhm, xmm, 16.0);
    const double rl = pdm[1][1] * pdl[1][16] * (1.0 + s[1] * pdl[0][23] * at.mean_minus_150);
    d[1] *= chemistry_correction2(z, rl, pdm[1][5] * pdl[1][3], pdm[1][4] * pdl[1][2], pdm[1][5] * pdl[1][4]);
    d[1] *= chemistry_correction(z, pdm[1][3] * pdl[1][14], pdm[1][7] * pdl[1][13], pdm[1][6] * pdl[1][12]);
  }

  // O₂: blended below 250 km; a departure from diffusive equilibrium above zlb at every altitude.
  const double db32 = drv.lower_boundary[3];
  d[3] = profile.density(here, db32, 32.0, kThermalDiffusion[3]);
  if (mixing) {
    if (z <= kMixingTop[3]) {
      const Mixed m = mixed_profile(db32, pdm[3][2], 32.0, kThermalDiffusion[3]);
      d[3] = turbopause_blend(d[3], m.at_altitude, zhm, xmm, 32.0);
      const double rl = std::log(b28 * pdm[3][1] / m.at_turbopause);
      d[3] *= chemistry_correction(z, rl, pdm[3][5] * pdl[1][7], pdm[3][4] * pdl[1][6]);
    }
    const double rc32 = pdm[3][3] * pdl[1][23] * (1.0 + s[1] * pdl[0][23] * at.mean_minus_150);
    d[3] *= chemistry_correction2(z, rc32, pdm[3][7] * pdl[1][22], pdm[3][6] * pdl[1][21], pdm[3][7] * pdl[0][22]);
  }

  // Ar.
  const double db40 = drv.lower_boundary[4];
  d[4] = profile.density(here, db40, 40.0, kThermalDiffusion[4]);
  if (mixing && z <= kMixingTop[4]) {
    const Mixed m = mixed_profile(db40, pdm[4][2], 40.0, kThermalDiffusion[4]);
    d[4] = turbopause_blend(d[4], m.at_altitude, zhm, xmm, 40.0);
    const double rl = std::log(b28 * pdm[4][1] / m.at_turbopause);
    d[4] *= chemistry_correction(z, rl, pdm[4][5] * pdl[1][9], pdm[4][4] * pdl[1][8]);
  }

  // H: blended, ratio and chemistry corrections.
  const double db01 = drv.lower_boundary[5];
  d[6] = profile.density(here, db01, 1.0, kThermalDiffusion[6]);
  if (mixing && z <= kMixingTop[6]) {
    const Mixed m = mixed_profile(db01, pdm[5][2], 1.0, kThermalDiffusion[6]);
    d[6] = turbopause_blend(d[6], m.at_altitude, zhm, xmm, 1.0);
    const double rl = std::log(b28 * pdm[5][1] * std::abs(pdl[1][17]) / m.at_turbopause);
    d[6] *= chemistry_correction(z, rl, pdm[5][5] * pdl[1][11], pdm[5][4] * pdl[1][10]);
    d[6] *= chemistry_correction(z, pdm[5][3] * pdl[1][20], pdm[5][7] * pdl[1][19], pdm[5][6] * pdl[1][18]);
  }

  // N: blended, ratio and chemistry corrections.
  const double db14 = drv.lower_boundary[6];
  d[7] = profile.density(here, db14, 14.0, kThermalDiffusion[7]);
  if (mixing && z <= kMixingTop[7]) {
    const Mixed m = mixed_profile(db14, pdm[6][2], 14.0, kThermalDiffusion[7]);
    d[7] = turbopause_blend(d[7], m.at_altitude, zhm, xmm, 14.0);
    const double rl = std::log(b28 * pdm[6][1] * std::abs(pdl[0][2]) / m.at_turbopause);
    d[7] *= chemistry_correction(z, rl, pdm[6][5] * pdl[0][1], pdm[6][4] * pdl[0][0]);
    d[7] *= chemistry_correction(z, pdm[6][3] * pdl[0][5], pdm[6][7] * pdl[0][4], pdm[6][6] * pdl[0][3]);
  }

  // Anomalous O: diffusive in an isothermal profile at its own temperature, times a factor that removes it
  // below its reference altitude zmho with scale length zsht.
  const double db16h = drv.lower_boundary[7];
  const double t_hot = pdm[7][9] * pdl[0][6];
  const ThermosphereProfile hot(g, t_hot, t_hot, z_lb, shape, node_z, node_t, bottom_gradient, z < z_a);
  const double hot_diffusive = hot.density(z, db16h, 16.0, kThermalDiffusion[8]);
  const double zsht = pdm[7][5], zmho = pdm[7][4];
  const double zsho = scale_height_km(g, zmho, 16.0, t_hot);
  d[8] = hot_diffusive * std::exp(-zsht / zsho * (std::exp(-(z - zmho) / zsht) - 1.0));
  // Below za the hot profile's spline runs from T_hot (zero gradient) at za to the thermosphere's nodes; at storm
  // time its 1/T can cross zero there (MODEL.md §11). The reference release then returns (T(za)/T)·e^(−50), a
  // vanishing negative density (it adds < 1e-20 of the total); anomalous O is taken as 0 there, which agrees with
  // the release's total density to round-off.
  if (!std::isfinite(d[8])) d[8] = 0.0;

  d[5] = kAtomicMassGram * (4.0 * d[0] + 16.0 * d[1] + 28.0 * d[2] + 32.0 * d[3] + 40.0 * d[4] + d[6] + 14.0 * d[7]);
  out.temperature_K = here.temperature_K;
  return out;
}

}  // namespace dtes::lifetime::nrlmsise00::detail
