// The module as the CLI uses it: parse_settings → run → to_json / report, and the pure cut-rate functions.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <string>

#include "dtes/io.hpp"
#include "test_util.hpp"

using namespace dtes;
using namespace dtes::debris;
using dtes::test::error_of;
using dtes::debris::test::make_common;
using dtes::debris::test::parse;

namespace {
const char* kTwoSources = R"({
  "flux": [
    {"kind":"table","file":"flux_sample.csv","format":"csv","flux_column":"debris_flux_m2_yr",
     "quantity":"cumulative","geometry":"cross_section","source":"debris"},
    {"kind":"table","file":"flux_sample.csv","format":"csv","flux_column":"meteoroid_flux_m2_yr",
     "quantity":"cumulative","geometry":"cross_section","source":"meteoroid"}],
  "collision_width": "diameter", "max_diameter_m": 0.01, "mission_days": 10 })";
double F_debris(double d) { return 100 * std::pow(d / 1e-4, -2.0); }
double F_meteoroid(double d) { return 10 * std::pow(d / 1e-4, -1.0); }
}  // namespace

TEST(Module, CutRateIsLengthTimesDiameterTimesFluxAboveTheLethalSize) {
  const auto c = make_common(1e-4, 2e4);
  const auto s = parse(kTwoSources, c);
  const auto r = run(s, c);
  const double dc = 1e-4 / 3;
  const double deb = 2e4 * 1e-4 * (F_debris(dc) - F_debris(0.01)) / 365.25;
  const double met = 2e4 * 1e-4 * (F_meteoroid(dc) - F_meteoroid(0.01)) / 365.25;
  EXPECT_NEAR(r.lethal_diameter_m, dc, 1e-18);
  EXPECT_NEAR(r.debris.cuts_per_day, deb, 1e-9 * deb);
  EXPECT_NEAR(r.meteoroid.cuts_per_day, met, 1e-9 * met);
  EXPECT_NEAR(r.total.cuts_per_day, deb + met, 1e-9 * (deb + met));
  EXPECT_DOUBLE_EQ(r.cuts_per_strand_per_day, r.total.cuts_per_day);
  EXPECT_NEAR(r.total.cuts_per_year(), 365.25 * (deb + met), 1e-9 * 365.25 * (deb + met));
  EXPECT_NEAR(r.total.mean_days_between_cuts(), 1 / (deb + met), 1e-9 / (deb + met));
  ASSERT_TRUE(r.single_strand_survival);
  EXPECT_NEAR(*r.single_strand_survival, std::exp(-10 * (deb + met)), 1e-12);
  EXPECT_NEAR(r.band_low_cuts_per_day * 3, r.total.cuts_per_day, 1e-12);
}

TEST(Module, DecadeContributionsSumToTheTotal) {
  const auto c = make_common(1e-4, 2e4);
  const auto r = run(parse(kTwoSources, c), c);
  ASSERT_EQ(r.decades.size(), 3u);  // 1e-5..1e-4..1e-3..1e-2
  double sum = 0;
  for (const auto& d : r.decades) sum += d.total();
  EXPECT_NEAR(sum, r.total.cuts_per_day, 1e-12 * r.total.cuts_per_day);
  // First decade holds [d_c, 1e-4]: debris 2e4·1e-4·(F(d_c) − F(1e-4))/365.25.
  const double first = 2.0 * (F_debris(1e-4 / 3) - F_debris(1e-4)) / 365.25;
  EXPECT_NEAR(r.decades[0].debris_cuts_per_day, first, 1e-9 * first);
}

TEST(Module, GeometryDeclarationScalesTheRate) {
  const auto c = make_common();
  auto rate = [&](const std::string& g) {
    return run(parse(R"({"flux":{"kind":"table","file":"flux_sample.csv","format":"csv","flux_column":2,
        "quantity":"cumulative","geometry":")" + g + R"(","source":"debris"}, "max_diameter_m":0.01})", c), c)
        .total.cuts_per_day;
  };
  const double cs = rate("cross_section");
  EXPECT_NEAR(rate("tumbling_plate") / cs, 4.0, 1e-12);
  EXPECT_NEAR(rate("isotropic") / cs, constants::pi / 4, 1e-12);
}

TEST(Module, WidthRuleAddsTheParticleDiameter) {
  const auto c = make_common(1e-4, 2e4);
  const auto s_d = parse(kTwoSources, c);
  Settings s_dd = s_d;
  s_dd.rule.width = CollisionWidth::diameter_plus_particle;
  const double extra = run(s_dd, c).debris.cuts_per_day - run(s_d, c).debris.cuts_per_day;
  const double a = 1e-4 / 3, b = 0.01;
  const double want = 2e4 * 2 * 100 * 1e-8 * (1 / a - 1 / b) / 365.25;  // L ∫ d f dd for F = 100 (d/1e-4)^-2
  EXPECT_NEAR(extra, want, 1e-9 * want);
}

TEST(Module, MinDiameterRaisesTheLowerLimitAndLethalRatioScalesIt) {
  const auto c = make_common(1e-4, 2e4);
  Settings s = parse(kTwoSources, c);
  s.rule.min_diameter_m = 1e-4;
  auto r = run(s, c);
  EXPECT_NEAR(r.sources[0].rate.lower_m, 1e-4, 1e-18);
  s.rule.min_diameter_m = 0;
  s.rule.lethal_ratio = 0.5;
  r = run(s, c);
  EXPECT_NEAR(r.sources[0].rate.lower_m, 0.5e-4, 1e-18);
}

TEST(Module, TradesAreLinearInLengthAndMarkUncoveredDiameters) {
  const auto c = make_common(1e-4, 2e4);
  const auto r = run(parse(kTwoSources, c), c);
  for (const auto& p : r.vs_length) {
    ASSERT_TRUE(p.computed);
    EXPECT_NEAR(p.total() / p.length_m, r.total.cuts_per_day / r.length_m, 1e-9 * r.total.cuts_per_day / r.length_m);
  }
  // The default trade diameters (0.05-2 mm) all have d_c inside the table [1e-5, 1e-2] m.
  double prev = 0;
  for (const auto& p : r.vs_diameter) {
    ASSERT_TRUE(p.computed) << p.tether_diameter_m;
    // W = D and F ∝ d^-2 for debris: rate ∝ D · D^-2 — falls with diameter.
    if (prev > 0) {
      EXPECT_LT(p.debris_cuts_per_day, prev);
    }
    prev = p.debris_cuts_per_day;
  }
  // Pure function agrees with run().
  EXPECT_NEAR(cuts_per_strand_per_day(parse(kTwoSources, c).sources, parse(kTwoSources, c).rule, 1e-4, 2e4),
              r.total.cuts_per_day, 1e-12);
  // A trade diameter whose lethal size falls below the table is marked, not extrapolated.
  const auto s2 = parse(std::string(kTwoSources).replace(std::string(kTwoSources).find("\"mission_days\""), 0,
                                                         R"("trade": {"diameters_m": [1e-5, 1e-4]}, )"),
                        c);
  const auto r2 = run(s2, c);
  ASSERT_EQ(r2.vs_diameter.size(), 2u);
  EXPECT_FALSE(r2.vs_diameter[0].computed);  // d_c = 3.3e-6 m < 1e-5 m
  EXPECT_TRUE(r2.vs_diameter[1].computed);
}

TEST(Module, ToJsonHasTheCliMembers) {
  const auto c = make_common(1e-4, 2e4);
  const auto r = run(parse(kTwoSources, c), c);
  const auto j = to_json(r);
  for (const char* k : {"lethal_diameter_m", "cuts_per_day", "cuts_per_year", "mean_days_between_cuts",
                        "single_strand_survival", "by_population", "sources", "by_decade", "trade"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_DOUBLE_EQ(j["cuts_per_day"].get<double>(), r.total.cuts_per_day);
  EXPECT_DOUBLE_EQ(j["by_population"]["debris"]["cuts_per_day"].get<double>(), r.debris.cuts_per_day);
  EXPECT_DOUBLE_EQ(j["by_population"]["meteoroid"]["cuts_per_day"].get<double>(), r.meteoroid.cuts_per_day);
  EXPECT_EQ(j["sources"].size(), 2u);
}

TEST(Module, GeneratedTablesRoundTripThroughTheCsvImporter) {
  const auto c = make_common(1e-4, 2e4, 750, 98.18);
  const auto s = parse(R"({"flux":[{"kind":"kessler","year":1997,"f107_sfu":150},{"kind":"grun"}],
      "max_diameter_m":0.01})", c);
  const auto r = run(s, c);
  ASSERT_EQ(r.generated_tables.size(), 2u);
  const auto& g = r.generated_tables[0];
  const auto csv = generated_table_csv(g);
  const auto t = io::parse_csv_table(csv, "generated.csv");
  ASSERT_EQ(t.rows.size(), g.diameter_m.size());
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    EXPECT_NEAR(t.rows[i][0], g.diameter_m[i], 1e-9 * g.diameter_m[i]);
    EXPECT_NEAR(t.rows[i][1], g.cumulative_flux_m2_yr[i], 1e-9 * g.cumulative_flux_m2_yr[i]);
  }
  EXPECT_NE(csv.find("UNCONFIRMED"), std::string::npos);  // the Ψ(i) table is flagged in the written table
  const auto j = to_json(r);
  EXPECT_EQ(j["generated_tables"][0]["diameter_m"].size(), g.diameter_m.size());
  EXPECT_TRUE(j["by_population"].contains("debris"));
  EXPECT_TRUE(j["by_population"].contains("meteoroid"));
}

TEST(Module, ReportSectionHasFluxPlotTablesAndTrades) {
  const auto c = make_common(1e-4, 2e4, 750, 98.18);
  const auto s = parse(R"({"flux":[{"kind":"kessler","year":1997,"f107_sfu":150},{"kind":"grun"}],
      "max_diameter_m":0.01, "mission_days": 10})", c);
  const auto r = run(s, c);
  report::Document doc;
  add_report_section(doc, c, s, r);
  ASSERT_EQ(doc.sections.size(), 1u);
  int figures = 0, tables = 0;
  bool psi_note = false;
  for (const auto& b : doc.sections[0].blocks) {
    if (std::holds_alternative<report::Figure>(b)) ++figures;
    if (std::holds_alternative<report::Table>(b)) ++tables;
    if (auto* n = std::get_if<report::Note>(&b)) psi_note |= n->text.find("UNCONFIRMED") != std::string::npos;
  }
  EXPECT_EQ(figures, 4);   // flux vs size, cuts by source and size, cuts vs diameter, cuts vs length
  // The per-source contributions partition each source's rate over the size decades.
  for (const auto& b : doc.sections[0].blocks)
    if (auto* f = std::get_if<report::Figure>(&b); f && f->id == "debris_cuts_by_source") {
      ASSERT_EQ(f->series.size(), 2u);
      // A few decade totals per source are points, not lines whose crossings were interpolation; each source in its
      // population's colour (debris 1, meteoroids 2), as debris_flux and debris_cuts_vs_diameter draw it.
      for (std::size_t k = 0; k < 2; ++k) {
        EXPECT_TRUE(f->series[k].points) << k;
        EXPECT_EQ(f->series[k].color, s.sources[k].population == Population::debris ? 1 : 2) << k;
      }
      for (const auto& b2 : doc.sections[0].blocks)
        if (auto* flux = std::get_if<report::Figure>(&b2); flux && flux->id == "debris_flux") {
          for (std::size_t k = 0; k < 2; ++k) EXPECT_EQ(flux->series[k].color, f->series[k].color) << k;
        }
      for (std::size_t k = 0; k < 2; ++k) {
        double sum = 0;
        for (double y : f->series[k].y) sum += y;
        EXPECT_NEAR(sum, r.sources[k].rate.cuts_per_day(), 1e-9 * r.sources[k].rate.cuts_per_day()) << k;
      }
    }
  // The diameter trade's axis in the unit of its design line's label ("D = 0.1 mm"), not metres beside it.
  for (const auto& b : doc.sections[0].blocks)
    if (auto* f = std::get_if<report::Figure>(&b); f && f->id == "debris_cuts_vs_diameter") {
      EXPECT_EQ(f->x_label, "tether diameter D [mm]");
      ASSERT_EQ(f->markers.size(), 1u);
      EXPECT_DOUBLE_EQ(f->markers[0].value, 0.1);
      EXPECT_EQ(f->markers[0].label, "design: D = 0.1 mm");
    }
  EXPECT_GE(tables, 5);    // cut rate, decades, two trades, generated tables
  EXPECT_TRUE(psi_note);
  EXPECT_NE(report::to_markdown(doc).find("Cut rate on one strand"), std::string::npos);
  const std::string md = report::to_markdown(doc);
  EXPECT_NE(md.find("survives with probability exp(−N) = "), std::string::npos) << md;
  // A survival below what is printed reads as a bound, and a band whose ends print alike is said once.
  const auto long_s = parse(R"({"flux":[{"kind":"kessler","year":1997,"f107_sfu":150},{"kind":"grun"}],
      "max_diameter_m":0.01, "mission_days": 100})", c);
  report::Document long_doc;
  add_report_section(long_doc, c, long_s, run(long_s, c));
  const std::string long_md = report::to_markdown(long_doc);
  EXPECT_NE(long_md.find("survives with probability exp(−N) < 10⁻¹² (across the band: < 10⁻¹² throughout)"),
            std::string::npos) << long_md;
  EXPECT_EQ(long_md.find("= <"), std::string::npos);
}

// Each bad /debris section is its own test case, so one failure does not hide the rest.
struct BadSection {
  const char* name;     // the test's name
  const char* section;  // the /debris object
  const char* message;  // what the InputError must contain (path and what was expected)
};
void PrintTo(const BadSection& b, std::ostream* os) { *os << b.name; }

class SectionErrors : public ::testing::TestWithParam<BadSection> {};

TEST_P(SectionErrors, NameThePathAndTheExpectation) {
  const auto c = make_common();
  const std::string msg = error_of([&] { parse(GetParam().section, c); });
  EXPECT_NE(msg.find(GetParam().message), std::string::npos) << msg;
}

INSTANTIATE_TEST_SUITE_P(
    Module, SectionErrors,
    ::testing::Values(
        BadSection{"NoFlux", R"({"max_diameter_m":0.01})", "/debris/flux: missing"},
        BadSection{"EmptyFluxList", R"({"flux":[]})", "/debris/flux: expected at least one"},
        BadSection{"NegativeLethalRatio", R"({"flux":{"kind":"grun"},"lethal_ratio":-1})", "/debris/lethal_ratio"},
        BadSection{"MaxDiameterBelowLethal", R"({"flux":{"kind":"grun"},"max_diameter_m":1e-5})",
                   "/debris/max_diameter_m: 1e-05 m is not above"},
        BadSection{"KesslerWithoutYear", R"({"flux":{"kind":"kessler","f107_sfu":70}})", "/debris/flux/year: missing"},
        BadSection{"KesslerInclinationOutsidePsiTable",
                   R"({"flux":{"kind":"kessler","year":2025,"f107_sfu":70,"inclination_deg":10}})",
                   "/debris/flux/inclination_deg: inclination 10 deg is outside the Psi(i) table"},
        BadSection{"UnknownFluxKind", R"({"flux":{"kind":"ordem"}})", "/debris/flux/kind: expected one of"},
        BadSection{"MisspeltKey", R"({"flux":{"kind":"grun"},"mission_day":3})", "/debris/mission_day: unknown key"}),
    [](const ::testing::TestParamInfo<BadSection>& i) { return std::string(i.param.name); });

// Ψ given explicitly lifts the inclination restriction above.
TEST(Module, KesslerWithExplicitPsiAcceptsAnyInclination) {
  EXPECT_NO_THROW(parse(R"({"flux":{"kind":"kessler","year":2025,"f107_sfu":70,"inclination_deg":10,"psi":0.9}})",
                        make_common()));
}
