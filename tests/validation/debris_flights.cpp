// SEDS-2 and TiPS together (FLIGHTS.md): the shipped flight table equals what the flight configs compute, the SEDS-2
// meteoroid source uses the isotropic wire factor, and the joint scale factor on the cut rate the two imply.
// Also the baseline's standard-model rate (Kessler 1997 + Grün at Table 2's conditions) quoted in the README.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "dtes/constants.hpp"
#include "dtes/debris/debris.hpp"
#include "dtes/debris/environment.hpp"
#include "dtes_test.hpp"

using namespace dtes;
using namespace dtes::debris;

namespace {
struct Loaded { Common common; Settings settings; Result result; };
Loaded load(const std::string& name, const std::optional<DeployedLength>& deployed = std::nullopt) {
  const std::filesystem::path file = dtes::test::source_path("mission_configs/" + name);
  nlohmann::json doc = read_json_file(file.string());
  JsonObject root(doc, "");
  Loaded l;
  l.common = parse_common(root, deployed);
  l.common.mission_dir = file.parent_path().string();
  JsonObject sec = root.object("debris");
  l.settings = parse_settings(sec, l.common);
  l.result = run(l.settings, l.common);
  return l;
}
}  // namespace

// The shipped table (calibration.cpp) is what the configs compute today, and carries FLIGHTS.md's durations.
TEST(Flights, ShippedTableEqualsTheFlightConfigs) {
  const auto seds = load("seds2.json"), tips = load("tips.json");
  const auto& f = shipped_flights();
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].flight, "SEDS-2");
  EXPECT_NEAR(f[0].model_cuts_per_day, seds.result.cuts_per_strand_per_day, 1e-9 * f[0].model_cuts_per_day);
  EXPECT_NEAR(f[1].model_cuts_per_day, tips.result.cuts_per_strand_per_day, 1e-9 * f[1].model_cuts_per_day);
  EXPECT_DOUBLE_EQ(f[0].days, 3.7);      // FLIGHTS.md: cut about 3.7 days after deployment [Q]
  EXPECT_DOUBLE_EQ(f[1].days, 3652.5);   // FLIGHTS.md: survived about 10 years [R]
  EXPECT_DOUBLE_EQ(seds.settings.observed->days, 3.7);
  EXPECT_DOUBLE_EQ(tips.settings.observed->days, 3652.5);
}

// Must show: SEDS-2's meteoroid geometry factor is the isotropic one (π − (η − sin η cos η) over sf, η at 350 km).
TEST(Flights, SedsTwoMeteoroidFactorIsIsotropic) {
  const auto seds = load("seds2.json");
  ASSERT_EQ(seds.result.sources.size(), 2u);
  EXPECT_EQ(seds.result.sources[1].population, Population::meteoroid);
  EXPECT_NEAR(seds.result.sources[1].geometry_factor, 3.3144, 5e-4);
  EXPECT_DOUBLE_EQ(seds.result.sources[0].geometry_factor, 4.0);
}

// The figures the README quotes: SEDS-2 0.01849/day (P(cut by 3.7 d) = 0.0661), TiPS 8.962e-4/day
// (P(survive 10 y) = 0.0379), joint k̂ = 0.302 with 95 % interval 0.0173 – 1.33.
TEST(Flights, JointScaleFactorFromBothFlights) {
  const auto seds = load("seds2.json"), tips = load("tips.json");
  EXPECT_NEAR(seds.result.cuts_per_strand_per_day, 0.018488, 1e-3 * 0.018488);
  EXPECT_NEAR(tips.result.cuts_per_strand_per_day, 8.962e-4, 1e-3 * 8.962e-4);
  EXPECT_NEAR(*seds.result.observed_probability, 0.06612, 1e-3 * 0.06612);
  EXPECT_NEAR(*tips.result.observed_probability, 0.03789, 1e-3 * 0.03789);
  for (const auto* r : {&seds.result, &tips.result}) {
    ASSERT_TRUE(r->flight_calibration && r->flight_calibration->scale_mle);
    const auto& c = *r->flight_calibration;
    EXPECT_EQ(c.flights.size(), 2u);  // the mission stood in for its own row
    EXPECT_NEAR(*c.scale_mle, 0.3023, 1e-3 * 0.3023);
    EXPECT_NEAR(*c.scale_low, 0.01725, 1e-3 * 0.01725);
    EXPECT_NEAR(*c.scale_high, 1.3313, 1e-3 * 1.3313);
  }
  const double a = 0.018488 * 3.7, B = 8.962e-4 * 3652.5;  // closed form ln(1 + a/B)/a
  EXPECT_NEAR(*seds.result.flight_calibration->scale_mle, std::log1p(a / B) / a, 1e-3);
}

// TiPS's "about 10 years" is recalled (FLIGHTS.md [R]) and the calibration's only survival: the description gives the
// calibration at 8 and 12 years too. The independent review's Python (the same likelihood, a log-uniform prior)
// gave posterior medians 0.261 / 0.175 and maxima 0.377 / 0.252; the closed form of the maximum checks them here.
TEST(Flights, CalibrationStatesItsSensitivityToTheRecalledTipsDuration) {
  const std::string text = dtes::debris::calibration_description();
  EXPECT_NE(text.find("a recalled figure: FLIGHTS.md [R]"), std::string::npos) << text;
  EXPECT_NE(text.find("8 years: median 0.261, maximum likelihood 0.377"), std::string::npos) << text;
  EXPECT_NE(text.find("12 years: median 0.175, maximum likelihood 0.252"), std::string::npos) << text;
  const double a = 0.0184876 * 3.7;
  for (double years : {8.0, 12.0}) {
    const double B = 8.962154e-4 * years * 365.25;
    const double k_hat = std::log1p(a / B) / a;  // dℓ/dk = 0 for one cut and one survival
    EXPECT_NEAR(k_hat, years == 8 ? 0.377 : 0.252, 0.0005);
  }
}

// The baseline's 20 cuts/day rests on the reconstructed Fig. 2 flux; the standard models at the same conditions
// (750 km, 98.18 deg, φ 0.1 mm, 20 km, k_c 0.3, W = D, up to 10 mm; Kessler 1997 at F10.7 = 70 + Grün) give 1.085/day (18.4x less).
TEST(Flights, BaselineStandardModelRate) {
  const auto base = load("dtes_baseline.json", DeployedLength{20000, "/deployment/law/final_length_m"});
  const auto r = run(standard_model_settings(base.settings, base.common), base.common);
  EXPECT_NEAR(r.cuts_per_strand_per_day, 1.0848, 1e-3 * 1.0848);
  EXPECT_NEAR(base.result.cuts_per_strand_per_day / r.cuts_per_strand_per_day, 18.43, 0.02);
}
