// The model's band against a flight (/deployment/observed/model_band, src/analyses/flight_band.cpp): the statistics
// on constructed samples against hand-computed values, the reruns against direct runs of the same inputs, and the
// input errors.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_run.hpp"
#include "dtes/cli/analyses/flight_band.hpp"

using dtes::test::dtes_run;
namespace dep = dtes::deployment;

namespace {

const std::string kSeds2 = std::string(DTES_SOURCE_DIR) + "/mission_configs/seds2.json";
const std::string kBand = "/deployment/observed/model_band";

dep::FlightComparison fact(const std::string& q, double flight, double model, bool bound) {
  dep::FlightComparison f;
  f.quantity = q;
  f.unit = "m";
  f.flight = flight;
  f.model = model;
  f.kind = bound ? dep::ObservedQuantity::Kind::upper_bound : dep::ObservedQuantity::Kind::value;
  return f;
}

nlohmann::json band_of(const std::vector<std::string>& sets) {
  std::vector<std::string> args = {"flight-band", kSeds2, "--json"};
  for (const auto& s : sets) args.insert(args.end(), {"--set", s});
  const auto r = dtes_run(args);
  EXPECT_EQ(r.code, 0) << r.err;
  return nlohmann::json::parse(r.out).at("flight_band");
}

double deployed_fact(const std::string& quantity, const std::string& set) {
  const auto r = dtes_run({"deploy", kSeds2, "--json", "--set", set});
  EXPECT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);  // (a range over a temporary's member would dangle)
  for (const auto& f : j.at("deployment").at("flight_comparison"))
    if (f.at("quantity") == quantity) return f.at("model").get<double>();
  ADD_FAILURE() << quantity << " not compared";
  return NAN;
}

}  // namespace

// 100 samples 1..100 (m): the 5/50/95 % points interpolate the order statistics (type 7: 1 + 0.05·99 = 5.95), the
// flight's value 30 has 30 samples at or below it, and its Wilson interval for 30/100 is 0.21895–0.39585.
TEST(FlightBand, StatisticsPlaceTheFlightAmongTheSamples) {
  dep::Result nominal;
  nominal.flight_comparison = {fact("final length", 30, 31, false), fact("libration", 40, 2, true)};
  nominal.flight_comparison[0].tolerance = 10;  // "30 ± 10": samples 20..40 lie within it
  std::vector<dtes::cli::BandSample> samples;
  for (int k = 1; k <= 100; ++k) {
    dtes::cli::BandSample x;
    x.facts = {fact("final length", 30, k, false), fact("libration", 40, k, true)};
    x.verdict = k <= 70 ? dep::VerdictLevel::nominal : k <= 90 ? dep::VerdictLevel::marginal : dep::VerdictLevel::fails;
    // On the informed criterion: nominal in samples 1..60 (the other failures are on criteria not observed).
    x.informed_level = k <= 60 ? dep::VerdictLevel::nominal : dep::VerdictLevel::fails;
    samples.push_back(x);
  }
  const auto b = dtes::cli::flight_band_statistics({}, nominal, "nominal", "final_libration", samples);
  ASSERT_EQ(b.quantities.size(), 2u);
  const auto& len = b.quantities[0];
  EXPECT_DOUBLE_EQ(len.nominal, 31);
  EXPECT_DOUBLE_EQ(len.p05, 5.95);
  EXPECT_DOUBLE_EQ(len.p50, 50.5);
  EXPECT_DOUBLE_EQ(len.p95, 95.05);
  EXPECT_DOUBLE_EQ(len.min, 1);
  EXPECT_DOUBLE_EQ(len.max, 100);
  EXPECT_EQ(len.at_or_below.successes, 30u);
  EXPECT_NEAR(len.at_or_below.low, 0.21895, 2e-5);
  EXPECT_NEAR(len.at_or_below.high, 0.39585, 2e-5);
  EXPECT_EQ(len.within_precision.successes, 21u);
  EXPECT_EQ(len.within_precision.n, 100u);
  EXPECT_EQ(b.quantities[1].within_precision.n, 0u);  // a bound has no tolerance
  EXPECT_TRUE(b.quantities[1].upper_bound);
  EXPECT_DOUBLE_EQ(b.quantities[1].at_or_below.p, 0.40);  // the bound "< 40" met by samples 1..40
  EXPECT_EQ(b.nominal, 70u);
  EXPECT_EQ(b.marginal, 20u);
  EXPECT_EQ(b.fails, 10u);
  EXPECT_DOUBLE_EQ(b.outcome_matched.p, 0.60);
  // Nothing informed: the outcome is not compared.
  for (auto& x : samples) x.informed_level.reset();
  EXPECT_EQ(dtes::cli::flight_band_statistics({}, nominal, "nominal", "", samples).outcome_matched.n, 0u);
}

// A band whose one input can take only the mission's own value is the mission's run in every sample: the reruns
// are the mission, not an approximation of it.
TEST(FlightBand, ABandOfTheMissionsOwnValueIsTheMissionsRun) {
  const auto b = band_of({kBand + "/sample=[\"/deployment/law/deployer/friction_coefficient=choice:[0.18]\"]",
                          kBand + "/samples=21"});
  ASSERT_FALSE(b.at("quantities").empty());
  for (const auto& q : b.at("quantities")) {
    EXPECT_EQ(q.at("p05"), q.at("nominal")) << q.at("quantity");
    EXPECT_EQ(q.at("p95"), q.at("nominal")) << q.at("quantity");
  }
  EXPECT_EQ(b.at("verdicts").at("nominal").get<int>() + b.at("verdicts").at("marginal").get<int>() +
                b.at("verdicts").at("fails").get<int>(), 21);
}

// Two friction coefficients: the band's extremes are the direct runs with each (`dtes deploy --set`).
TEST(FlightBand, TheBandsExtremesAreTheDirectRunsOfItsInputs) {
  const std::string ptr = "/deployment/law/deployer/friction_coefficient";
  const auto b = band_of({kBand + "/sample=[\"" + ptr + "=choice:[0.12,0.24]\"]", kBand + "/samples=21"});
  const double a = deployed_fact("deployment time", ptr + "=0.12"), c = deployed_fact("deployment time", ptr + "=0.24");
  bool found = false;
  for (const auto& q : b.at("quantities")) {
    if (q.at("quantity") != "deployment time") continue;
    found = true;
    EXPECT_DOUBLE_EQ(q.at("min").get<double>(), std::min(a, c));
    EXPECT_DOUBLE_EQ(q.at("max").get<double>(), std::max(a, c));
    EXPECT_NE(a, c);  // the input moves the fact (else the test proves nothing)
  }
  EXPECT_TRUE(found);
}

// The reconstructed reference's shape is an input of the band like the deployer's: the time SEDS-2's reference
// reaches its top speed, drawn at its range's ends, gives the direct runs' libration at the band's extremes (the
// reference scaled by `final_length_m` to 19.8 km at 6 480 s in both: Settings.TableLawScaledToAFinalLength...).
TEST(FlightBand, TheReferencesShapeIsSampledLikeTheDeployersInputs) {
  const std::string ptr = "/deployment/law/reference/table/5/0";
  const auto b = band_of({kBand + "/sample=[\"" + ptr + "=choice:[4400,5200]\"]", kBand + "/samples=21"});
  const double a = deployed_fact("libration after deployment", ptr + "=4400"),
               c = deployed_fact("libration after deployment", ptr + "=5200");
  bool found = false;
  for (const auto& q : b.at("quantities")) {
    if (q.at("quantity") != "libration after deployment") continue;
    found = true;
    EXPECT_DOUBLE_EQ(q.at("min").get<double>(), std::min(a, c));
    EXPECT_DOUBLE_EQ(q.at("max").get<double>(), std::max(a, c));
    EXPECT_GT(std::abs(a - c), 0.1);  // the shape moves the libration by more than a tenth of a degree
  }
  EXPECT_TRUE(found);
}

TEST(FlightBand, BadBandsAreInputErrorsNamingTheirPath) {
  const struct {
    std::string set, path;
  } cases[] = {
      {kBand + "/sample=[\"/deployment/observed/final_length_m=uniform:1:2\"]", kBand + "/sample/0"},
      {kBand + "/sample=[\"/deployment/law/no_such_input=uniform:1:2\"]", kBand + "/sample/0"},
      {kBand + "/sample=[\"/deployment/law/gain_length=bogus:1\"]", kBand + "/sample/0"},
      // RFC 6901 allows "~" only as "~0" or "~1": the fuzzer's "/a~2" aborted the run before it was an input error.
      {kBand + "/sample=[\"/deployment/law/gain~2length=uniform:1:2\"]", kBand + "/sample/0"},
      {kBand + "/samples=5", kBand + "/samples"},
      {kBand + "/design=\"grid\"", kBand + "/design"},
      // A draw the mission refuses (a negative friction coefficient) fails at load, naming the band and the sample.
      {kBand + "/sample=[\"/deployment/law/deployer/friction_coefficient=uniform:-1:-0.5\"]", kBand},
  };
  for (const auto& c : cases) {
    const auto r = dtes_run({"flight-band", kSeds2, "--set", c.set});
    EXPECT_EQ(r.code, 2) << c.set;
    EXPECT_NE(r.err.find(c.path), std::string::npos) << c.set << "\n" << r.err;
  }
}

// The band's seed went to 2^53, the sweep's to 2^53 - 1 (the lifetime Monte Carlo's to 2^53 too): one bound now,
// dtes::kMaxSeed = 2^53 - 1, the largest integer no other integer rounds to as a double.
TEST(FlightBand, EverySeedHasTheSweepsBound) {
  const std::string baseline = std::string(DTES_SOURCE_DIR) + "/mission_configs/dtes_baseline.json";
  for (const auto& [mission, seed] : {std::pair{kSeds2, kBand + "/seed"},
                                      std::pair{baseline, std::string("/lifetime/monte_carlo/seed")}}) {
    const auto r = dtes_run({"validate", mission, "--set", seed + "=9007199254740992"});
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("dtes: error: --set " + seed + "=9007199254740992: " + seed + ": expected an integer in "
                         "[0, 9007199254740991], got 9007199254740992\n"), std::string::npos) << r.err;
    EXPECT_EQ(dtes_run({"validate", mission, "--set", seed + "=9007199254740991", "--quiet"}).code, 0) << seed;
  }
  const auto sweep = dtes_run({"sweep", kSeds2, "--analyses", "debris", "--sample", "/debris/lethal_ratio=uniform:0.2:0.4",
                               "--samples", "2", "--seed", "9007199254740992", "--quiet"});
  EXPECT_EQ(sweep.code, 2) << sweep.err;
  EXPECT_NE(sweep.err.find("9007199254740991"), std::string::npos) << sweep.err;
}

// What the band found: SEDS-2's reconstruction with a brake too weak for its reference (μ = 0.12 against the
// assumed 0.18) let 64 km out of a 20 km spool. Reference tracking on a deployer now locks the spool when it is
// empty, as the passive deployer does, and the verdict's spool criterion judges the stop (2.9 m/s at the lock,
// fails above 1 m/s); the assumed μ never reaches the spool's end.
TEST(FlightBand, ABrakeTooWeakForTheReferenceEmptiesTheSpoolAndNoMore) {
  const auto weak = dtes_run({"deploy", kSeds2, "--json", "--set", "/deployment/law/deployer/friction_coefficient=0.12"});
  ASSERT_EQ(weak.code, 0) << weak.err;
  const nlohmann::json d = nlohmann::json::parse(weak.out).at("deployment");
  EXPECT_NEAR(d.at("final_free_length_m").get<double>(), 20000, 1e-6);
  EXPECT_TRUE(d.at("closed_loop").at("spool_locked").get<bool>());
  EXPECT_DOUBLE_EQ(d.at("t_deployed_s").get<double>(), d.at("closed_loop").at("t_spool_locked_s").get<double>());
  EXPECT_GT(d.at("spool_lock_speed_m_s").get<double>(), 1.0);
  bool judged = false;
  for (const auto& c : d.at("verdict").at("checks"))
    if (c.at("criterion") == "spool_exhaustion") judged = c.at("level") == "fails";
  EXPECT_TRUE(judged);
  EXPECT_EQ(d.at("verdict").at("level"), "fails");

  const auto assumed = dtes_run({"deploy", kSeds2, "--json"});
  const nlohmann::json a = nlohmann::json::parse(assumed.out).at("deployment");
  EXPECT_FALSE(a.at("closed_loop").at("spool_locked").get<bool>());
  EXPECT_LT(a.at("final_free_length_m").get<double>(), 19900);
}
