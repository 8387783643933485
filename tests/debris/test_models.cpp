// Analytic flux models against the regression values of MODEL.md §8, Ψ(i), Earth focusing/shielding, and the
// geometry conversions against the projected-area integrals that define them.
#include <gtest/gtest.h>

#include <cmath>

#include "dtes/constants.hpp"
#include "dtes/debris/flux.hpp"
#include "dtes/error.hpp"

using namespace dtes;
using namespace dtes::debris;

TEST(Kessler, RegressionValuesOfModelMd) {
  // MODEL.md §8 [R]: h = 725 km, i = 98°, Ψ = 1.218, t = 2025, k = 1, S = 70.
  KesslerInputs in{725, 98, 2025, 70, 1.218};
  EXPECT_NEAR(kessler_flux(10e-6, in), 1253, 0.5);
  EXPECT_NEAR(kessler_flux(100e-6, in), 3.96, 0.005);
  EXPECT_NEAR(kessler_flux(1e-3, in), 1.25e-2, 0.005e-2);
}

TEST(Kessler, PsiTableInterpolatesLinearly) {
  EXPECT_NEAR(kessler_psi(98), 1.218, 1e-12);  // the regression case's Ψ
  EXPECT_NEAR(kessler_psi(28.5), 0.91, 1e-12);
  EXPECT_NEAR(kessler_psi(35), 0.94, 1e-12);
  EXPECT_NEAR(kessler_psi(120), 1.05, 1e-12);
  EXPECT_THROW(kessler_psi(20), InputError);
  EXPECT_THROW(kessler_psi(130), InputError);
}

TEST(Kessler, SolarActivityAndGrowthTermsBehave) {
  KesslerInputs lo{725, 98, 2025, 70, 1.218}, hi = lo;
  hi.f107_sfu = 200;  // denser atmosphere cleans the orbit: Φ smaller
  EXPECT_LT(kessler_flux(1e-4, hi), kessler_flux(1e-4, lo));
  // g₁ = g₂ = 1 in 1988.
  KesslerInputs a = lo, b = lo;
  a.year = 1988;
  b.year = 2011;
  const double big = 1.0;  // at 1 m the F₂ term dominates: ratio → g₂(2011)/g₂(1988) = 1 + 0.05·23
  EXPECT_NEAR(kessler_flux(big, b) / kessler_flux(big, a), 1 + 0.05 * 23, 0.01);
}

TEST(Grun, RegressionValueOfModelMd) {
  // MODEL.md §8 [R]: ρ_p = 2.5 g/cm³, no focusing or shielding: F(≥100 µm) = 1.16 m⁻² yr⁻¹.
  GrunInputs in;
  in.altitude_km = 750;
  in.particle_density_kg_m3 = 2500;
  in.earth_focusing = in.earth_shielding = false;
  EXPECT_NEAR(grun_flux(100e-6, in), 1.16, 0.005);
  // The mass form directly: m = ρ π d³/6 = 1.309e-6 g.
  EXPECT_NEAR(grun_flux_mass(2.5 * constants::pi * 1e-6 / 6), 1.16, 0.005);
}

TEST(Grun, FocusingAndShieldingFactors) {
  GrunInputs in;
  in.altitude_km = 750;
  const double r = constants::earth_radius_m + 750e3;
  const double G = 1 + 2 * constants::mu_earth_m3_s2 / r / (20000.0 * 20000.0);
  EXPECT_NEAR(grun_focusing_factor(in), G, 1e-12);
  const double sin_eta = (constants::earth_radius_m + 100e3) / r;
  EXPECT_NEAR(grun_shielding_factor(in), (1 + std::sqrt(1 - sin_eta * sin_eta)) / 2, 1e-12);
  // Far away nothing is focused or shielded; at 100 km the Earth blocks half the sky.
  in.altitude_km = 1e7;
  EXPECT_NEAR(grun_focusing_factor(in), 1.0, 1e-3);
  EXPECT_NEAR(grun_shielding_factor(in), 1.0, 1e-6);
  in.altitude_km = 100;
  EXPECT_NEAR(grun_shielding_factor(in), 0.5, 1e-12);
  GrunInputs off = in;
  off.earth_focusing = off.earth_shielding = false;
  EXPECT_NEAR(grun_flux(1e-4, in) / grun_flux(1e-4, off), grun_focusing_factor(in) * grun_shielding_factor(in), 1e-12);
}

TEST(Grun, CumulativeFluxFallsWithSize) {
  GrunInputs in;
  in.altitude_km = 750;
  double prev = 1e300;
  for (double d = 1e-6; d < 1e-2; d *= 1.5) {
    const double F = grun_flux(d, in);
    EXPECT_LT(F, prev);
    prev = F;
  }
}

// The geometry factors are projected-area averages (MODEL.md §8 "Flux geometry"). Integrate over directions:
//  - one-sided plate in an isotropic flux Φ (per unit cross-section): mean exposed area = A ⟨max(cos θ, 0)⟩ = A/4,
//    so the plate flux is Φ/4 and the cross-section flux is 4 × the plate flux;
//  - a thin cylinder in an isotropic flux: mean projected width W ⟨sin θ⟩ = π/4 · W.
TEST(Geometry, ConversionFactorsAreProjectedAreaAverages) {
  const int n = 20000;
  double plate = 0, cylinder = 0;
  for (int k = 0; k < n; ++k) {
    const double mu = -1 + (k + 0.5) * 2.0 / n;  // cos θ uniform for isotropic directions
    plate += std::max(mu, 0.0);
    cylinder += std::sqrt(1 - mu * mu);
  }
  plate /= n;
  cylinder /= n;
  EXPECT_NEAR(tether_flux_factor(Geometry::tumbling_plate), 1.0 / plate, 1e-6);
  EXPECT_NEAR(tether_flux_factor(Geometry::isotropic), cylinder, 1e-6);
  EXPECT_EQ(tether_flux_factor(Geometry::cross_section), 1.0);
}

TEST(Tabulate, NodesSitOnTheModel) {
  KesslerInputs in{725, 98, 2025, 70, 1.218};
  const auto t = tabulate([&](double d) { return kessler_flux(d, in); }, 1e-5, 1e-1, 20);
  EXPECT_EQ(t.diameter_m().size(), 81u);
  EXPECT_DOUBLE_EQ(t.min_diameter_m(), 1e-5);
  EXPECT_DOUBLE_EQ(t.max_diameter_m(), 1e-1);
  EXPECT_NEAR(t.cumulative(1e-4), 3.96, 0.005);
  // Between nodes the log-log interpolation stays close to the model.
  const double d = 1.3e-4;
  EXPECT_NEAR(t.cumulative(d) / kessler_flux(d, in), 1.0, 2e-3);
}
