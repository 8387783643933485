// Atmosphere models (MODEL.md §10): the shipped tables as the models see them.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

#include "dtes/constants.hpp"
#include "dtes/error.hpp"
#include "dtes/io.hpp"
#include "dtes/lifetime/atmosphere.hpp"
#include "dtes/lifetime/decay.hpp"

using namespace dtes;
using namespace dtes::lifetime;

namespace {
const AtmosphereTables& tables() {
  static const AtmosphereTables t = load_atmosphere_tables();
  return t;
}

// Composite Simpson on [a, b], for checking the exact column integrals.
template <class F>
double simpson(F f, double a, double b, int n = 20000) {
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += f(a + i * h) * (i % 2 ? 4 : 2);
  return s * h / 3;
}
}  // namespace

TEST(Vallado, ContinuousAtEveryBandEdgeWithinPointTwoPercent) {
  BandedAtmosphere atm(tables().vallado, "Vallado");
  const auto& b = tables().vallado;
  ASSERT_EQ(b.base_altitude_m.size(), 28u);
  for (std::size_t i = 0; i + 1 < b.base_altitude_m.size(); ++i) {
    const double edge = b.base_altitude_m[i + 1];
    const double below = atm.density_kg_m3(edge - 1e-3, 0);  // band i extrapolated to its top
    const double above = atm.density_kg_m3(edge, 0);         // band i+1 at its base
    EXPECT_NEAR(below / above, 1.0, 2e-3) << "band edge " << edge / 1e3 << " km";
  }
}

TEST(Vallado, ReproducesItsBaseDensities) {
  BandedAtmosphere atm(tables().vallado, "Vallado");
  EXPECT_DOUBLE_EQ(atm.density_kg_m3(0, 0), 1.225);
  EXPECT_DOUBLE_EQ(atm.density_kg_m3(700e3, 0), 3.614e-14);
  // Inside a band: ρ0 exp(−Δh/H) with the printed H (600 km band, H = 71.835 km).
  EXPECT_NEAR(atm.density_kg_m3(650e3, 0), 1.454e-13 * std::exp(-50.0 / 71.835), 1e-27);
}

TEST(Vallado, RejectsAltitudesOutsideItsRange) {
  BandedAtmosphere atm(tables().vallado, "Vallado exponential table");
  EXPECT_THROW(atm.density_kg_m3(-1e3, 0), InputError);
  try {
    atm.density_kg_m3(1200e3, 0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("1200.000 km is outside the model's valid range 0–1000 km"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(atm.column_kg_m2(900e3, 1001e3, 0), InputError);
}

TEST(HarrisPriester, LiesBetweenItsMinAndMaxColumns) {
  const double n = 6;
  HarrisPriesterAtmosphere atm(tables(), n, HarrisPriesterAtmosphere::sphere_average_fraction(n));
  for (double h = 100e3; h <= 1000e3; h += 7.3e3) {
    const double lo = tables().hp_min.density_kg_m3(h), hi = tables().hp_max.density_kg_m3(h);
    ASSERT_LE(lo, hi * (1 + 1e-12));
    for (double psi = 0; psi <= constants::pi; psi += 0.1) {
      const double rho = atm.density_at_bulge_angle(h, psi);
      EXPECT_GE(rho, lo * (1 - 1e-12));
      EXPECT_LE(rho, hi * (1 + 1e-12));
    }
    const double avg = atm.density_kg_m3(h, 0);
    EXPECT_GE(avg, lo * (1 - 1e-12));
    EXPECT_LE(avg, hi * (1 + 1e-12));
  }
  // Apex gives the max column, antapex the min (M&G §3.5.2, table values at 700 km).
  EXPECT_NEAR(atm.density_at_bulge_angle(700e3, 0), 2.185e-13, 1e-25);
  EXPECT_NEAR(atm.density_at_bulge_angle(700e3, constants::pi), 2.043e-14, 1e-26);
}

TEST(HarrisPriester, BulgeAverageOverOrbitOrientationsIsTwoOverNPlusTwo) {
  // Average the orbit-averaged fraction over the apex's angle β from the orbit plane, weight cos β / 2.
  for (double n : {2.0, 4.0, 6.0}) {
    const double avg = simpson(
        [&](double beta) { return 0.5 * std::cos(beta) * HarrisPriesterAtmosphere::orbit_average_fraction(n, beta); },
        -constants::pi / 2, constants::pi / 2, 400);
    EXPECT_NEAR(avg, HarrisPriesterAtmosphere::sphere_average_fraction(n), 1e-6) << "n = " << n;
  }
  // In the orbit plane with n = 2: ⟨(1 + cos u)/2⟩ = 1/2.
  EXPECT_NEAR(HarrisPriesterAtmosphere::orbit_average_fraction(2, 0), 0.5, 1e-12);
}

TEST(HarrisPriester, ExponentFromInclination) {
  EXPECT_DOUBLE_EQ(HarrisPriesterAtmosphere::exponent_from_inclination(0), 2);
  EXPECT_DOUBLE_EQ(HarrisPriesterAtmosphere::exponent_from_inclination(90), 6);
  EXPECT_NEAR(HarrisPriesterAtmosphere::exponent_from_inclination(98.18), 2 + 4 * 81.82 / 90, 1e-12);
}

TEST(HarrisPriester, RejectsAltitudesBelowOneHundredKm) {
  HarrisPriesterAtmosphere atm(tables(), 2, 0.5);
  EXPECT_THROW(atm.density_kg_m3(90e3, 0), InputError);
  EXPECT_THROW(atm.density_at_bulge_angle(1100e3, 0), InputError);
}

TEST(ActivityTable, ReproducesItsRows) {
  const auto tab = io::read_csv_table(io::data_file("lifetime/atmosphere_mean_density_by_activity.csv"));
  ASSERT_EQ(tab.columns.size(), 5u);
  for (int l = 0; l < kActivityLevels; ++l) {
    BandedAtmosphere atm(tables().activity[l], level_name(static_cast<ActivityLevel>(l)));
    for (const auto& row : tab.rows)
      EXPECT_NEAR(atm.density_kg_m3(row[0] * 1e3, 0), row[1 + l], 1e-12 * row[1 + l])
          << level_name(static_cast<ActivityLevel>(l)) << " at " << row[0] << " km";
  }
}

TEST(ActivityTable, LogInterpolatedBetweenRows) {
  BandedAtmosphere atm(tables().activity[3], "high short-term");
  // Midway 700–720 km: geometric mean of 7.09e-13 and 5.94e-13.
  EXPECT_NEAR(atm.density_kg_m3(710e3, 0), std::sqrt(7.09e-13 * 5.94e-13), 1e-25);
  EXPECT_THROW(atm.density_kg_m3(950e3, 0), InputError);
  EXPECT_THROW(atm.density_kg_m3(99e3, 0), InputError);
}

TEST(F107, ConstantFluxAtTheLevelsReproducesTheColumns) {
  for (int l = 0; l < kActivityLevels; ++l) {
    const auto level = static_cast<ActivityLevel>(l);
    F107Atmosphere atm(tables(), std::make_shared<ConstantFlux>(level_f107_sfu(level)));
    for (double h : {150e3, 455e3, 700e3, 880e3})
      EXPECT_NEAR(atm.density_kg_m3(h, 0) / tables().activity[l].density_kg_m3(h), 1.0, 1e-12);
  }
  // Log-linear in F10.7: 195 sfu is halfway between moderate (140) and high long-term (250).
  F107Atmosphere mid(tables(), std::make_shared<ConstantFlux>(195));
  EXPECT_NEAR(mid.density_kg_m3(700e3, 0), std::sqrt(5.60e-14 * 3.47e-13), 1e-26);
  // Outside 65–300 sfu the end columns hold.
  F107Atmosphere low(tables(), std::make_shared<ConstantFlux>(40));
  EXPECT_NEAR(low.density_kg_m3(700e3, 0), 4.50e-15, 1e-27);
}

TEST(Columns, ExactIntegralMatchesQuadrature) {
  BandedAtmosphere vallado(tables().vallado, "Vallado");
  HarrisPriesterAtmosphere hp(tables(), 5, 0.3);
  F107Atmosphere f107(tables(), std::make_shared<ConstantFlux>(222));
  for (const Atmosphere* atm : std::initializer_list<const Atmosphere*>{&vallado, &hp, &f107}) {
    for (auto [a, b] : {std::pair{630e3, 730e3}, std::pair{120e3, 190e3}, std::pair{686e3, 706e3}}) {
      const double exact = atm->column_kg_m2(a, b, 0);
      const double quad = simpson([&](double h) { return atm->density_kg_m3(h, 0); }, a, b);
      EXPECT_NEAR(exact / quad, 1.0, 1e-8) << atm->name() << " " << a << "–" << b;
    }
  }
}

namespace {
// A solar cycle that counts how often it is asked for F10.7.
class CountingFlux final : public SolarFlux {
 public:
  explicit CountingFlux(const SolarCycle& c) : cycle_(c) {}
  double f107_sfu(double t) const override {
    ++calls;
    return cycle_.f107_sfu(t);
  }
  std::string describe() const override { return "counting"; }
  mutable std::atomic<int> calls{0};

 private:
  CycleFlux cycle_;
};
}  // namespace

TEST(F107, AtTimeResolvesTheFluxOnceForDensitiesAndColumn) {
  auto flux = std::make_shared<CountingFlux>(SolarCycle{70, 260, 11, 0.2, nullptr});
  F107Atmosphere atm(tables(), flux);
  TetheredSystem sys;
  sys.upper_mass_kg = 35;
  sys.lower_mass_kg = 15;
  sys.upper_cd_area_m2 = 0.55;
  sys.lower_cd_area_m2 = 0.2;
  sys.tether_length_m = 20000;
  sys.tether_cd_width_m = 4.4e-4;
  for (double t : {0.0, 3e7, 1.2e8}) {
    flux->calls = 0;
    const double b = sys.drag_factor_kg_m(atm, 650e3, t);
    EXPECT_EQ(flux->calls, 1) << "one F10.7 evaluation per right-hand side, t = " << t;
    // The view gives what the time-taking calls give, from one bracket.
    const Atmosphere::At at = atm.at_time(t);
    int lower;
    double w;
    F107Atmosphere::bracket(flux->f107_sfu(t), lower, w);
    EXPECT_EQ(at.state().lower_level, lower);
    EXPECT_EQ(at.state().weight, w);
    EXPECT_EQ(at.density_kg_m3(656e3), atm.density_kg_m3(656e3, t));
    EXPECT_EQ(at.column_kg_m2(636e3, 656e3), atm.column_kg_m2(636e3, 656e3, t));
    EXPECT_EQ(b, 0.55 * at.density_kg_m3(656e3) + 0.2 * at.density_kg_m3(636e3) +
                     4.4e-4 * at.column_kg_m2(636e3, 656e3));
  }
  EXPECT_THROW(atm.at_time(0).density_kg_m3(950e3), InputError);
  EXPECT_THROW(atm.at_time(0).column_kg_m2(800e3, 950e3), InputError);
}

TEST(Columns, BlendedAndSingleTableWalksAgreeAcrossBands) {
  // The F10.7 blend at a level's own flux (weight 0 or 1) is that level's column, over many bands.
  for (int l = 0; l < kActivityLevels; ++l) {
    const auto level = static_cast<ActivityLevel>(l);
    F107Atmosphere f107(tables(), std::make_shared<ConstantFlux>(level_f107_sfu(level)));
    for (auto [a, b] : {std::pair{100e3, 900e3}, std::pair{123.4e3, 456.7e3}, std::pair{700e3, 700.5e3}})
      EXPECT_NEAR(f107.column_kg_m2(a, b, 0) / tables().activity[l].column_kg_m2(a, b), 1.0, 1e-12)
          << level_name(level) << " " << a << "–" << b;
  }
}

TEST(ShippedTables, ReadOnceAndShared) {
  const auto a = shipped_atmosphere_tables();
  const auto b = shipped_atmosphere_tables();
  ASSERT_TRUE(a);
  EXPECT_EQ(a.get(), b.get());
  EXPECT_EQ(a->vallado.base_density_kg_m3, tables().vallado.base_density_kg_m3);
  EXPECT_EQ(a->activity[2].scale_height_m, tables().activity[2].scale_height_m);
  EXPECT_EQ(a->hp_source, tables().hp_source);
}
