// MASTER-8 size spectra (*.dia + *.dia.sigm) and ORDEM-style range-bin tables, on files written here from the
// layout of MODEL.md §16: sources picked by header name, differential vs cumulative from the header or the user,
// Fortran D exponents, a missing column (file:line), the 1-σ file, per-source rates against closed forms.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "test_util.hpp"

using namespace dtes;
using namespace dtes::debris;
using dtes::test::error_of;

namespace {

// Sources of the synthetic spectrum: F_expl = 60 (d/1e-4)^-2, F_coll = 40 (d/1e-4)^-2, F_met = 10 (d/1e-4)^-1.
double F_expl(double d) { return 60 * std::pow(d / 1e-4, -2.0); }
double F_coll(double d) { return 40 * std::pow(d / 1e-4, -2.0); }
double F_met(double d) { return 10 * std::pow(d / 1e-4, -1.0); }
const double kDiameters[] = {1e-5, 3e-5, 1e-4, 3e-4, 1e-3, 3e-3, 1e-2};

struct TempDir {
  std::filesystem::path path;
  TempDir() {
    path = std::filesystem::temp_directory_path() /
           ("dtes_master_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  void write(const std::string& name, const std::string& text) const { std::ofstream(path / name) << text; }
};

// A cumulative or differential spectrum of the three sources, with `exp` as the exponent letter of every value.
std::string spectrum(bool differential, char exp = 'E', bool say_quantity = true, double sigma_fraction = 0) {
  std::string s = "# MASTER-8 (synthetic test spectrum), target: sphere, 750 km, 98 deg\n";
  if (say_quantity) s += differential ? "# Differential flux vs diameter\n" : "# Cumulative flux vs diameter\n";
  s += "# Diameter     EXPL          COLL          MET           TOTAL\n";
  const std::size_t n = std::size(kDiameters);
  for (std::size_t i = 0; i < n; ++i) {
    const double d = kDiameters[i];
    auto value = [&](double (*F)(double)) {
      double v = differential && i + 1 < n ? F(d) - F(kDiameters[i + 1]) : F(d);
      if (sigma_fraction > 0) v *= sigma_fraction;
      std::string t = fmt::format("{:.10E}", v);
      std::replace(t.begin(), t.end(), 'E', exp);
      return t;
    };
    const double tot = (differential && i + 1 < n)
                           ? F_expl(d) + F_coll(d) + F_met(d) - F_expl(kDiameters[i + 1]) - F_coll(kDiameters[i + 1]) -
                                 F_met(kDiameters[i + 1])
                           : F_expl(d) + F_coll(d) + F_met(d);
    std::string t = fmt::format("{:.10E}", tot * (sigma_fraction > 0 ? sigma_fraction : 1));
    std::replace(t.begin(), t.end(), 'E', exp);
    s += fmt::format("  {:.4E}  {}  {}  {}  {}\n", d, value(F_expl), value(F_coll), value(F_met), t);
  }
  return s;
}

Common common_in(const TempDir& dir) {
  Common c = dtes::debris::test::make_common();  // D = 0.1 mm, L = 20 km
  c.mission_dir = dir.path.string();
  return c;
}

Settings parse_in(const TempDir& dir, const std::string& source, const std::string& extra = "") {
  return dtes::debris::test::parse(
      R"({"flux": [)" + source + R"(], "max_diameter_m": 0.01, "collision_width": "diameter")" + extra + "}",
      common_in(dir));
}

// Closed form with W = D: cuts per year = L · k_geom · D · (F(d_c) − F(d_max)), d_c = D/3.
double per_year(double (*F)(double)) {
  const double D = 1e-4, L = 2e4;
  return L * D * (F(D / 3) - F(0.01));
}

}  // namespace

TEST(MasterSpectrum, CumulativeSourcesPickedByHeaderNameWithRatesPerSource) {
  TempDir dir;
  dir.write("run.dia", spectrum(false));
  const auto s = parse_in(dir, R"({"kind":"master","file":"run.dia","geometry":"cross_section",
                                   "sources":["EXPL","met"]})");
  ASSERT_EQ(s.sources.size(), 2u);
  EXPECT_EQ(s.sources[0].label, "run.dia: EXPL");
  EXPECT_EQ(s.sources[0].population, Population::debris);
  EXPECT_EQ(s.sources[1].label, "run.dia: MET");
  EXPECT_EQ(s.sources[1].population, Population::meteoroid);  // its name starts with MET
  EXPECT_DOUBLE_EQ(s.sources[1].geometry_factor, 1.0);         // cross_section, as declared
  const auto r = run(s, common_in(dir));
  // Power laws through the nodes are exact: each source's rate is its closed form (10 significant digits written).
  EXPECT_NEAR(r.sources[0].rate.cuts_per_year, per_year(F_expl), 1e-8 * per_year(F_expl));
  EXPECT_NEAR(r.sources[1].rate.cuts_per_year, per_year(F_met), 1e-8 * per_year(F_met));
  EXPECT_NEAR(r.meteoroid.cuts_per_day, per_year(F_met) / 365.25, 1e-8 * per_year(F_met) / 365.25);
}

TEST(MasterSpectrum, DifferentialWithFortranDExponentsFromTheHeader) {
  TempDir dir;
  dir.write("run.dia", spectrum(true, 'D'));
  const auto s = parse_in(dir, R"({"kind":"master","file":"run.dia","geometry":"cross_section"})");
  ASSERT_EQ(s.sources.size(), 3u);  // every source column by default, the total left out
  // Bin sums rebuild the cumulative flux exactly at every node.
  for (double d : kDiameters) EXPECT_NEAR(s.sources[1].table.cumulative(d), F_coll(d), 1e-9 * F_coll(d)) << d;
  const auto r = run(s, common_in(dir));
  const double expect = per_year(F_expl) + per_year(F_coll) + per_year(F_met);
  EXPECT_NEAR(r.total.cuts_per_year(), expect, 1e-8 * expect);
}

TEST(MasterSpectrum, QuantityStatedByTheUserWhenTheHeaderIsSilentAndCheckedWhenItSpeaks) {
  TempDir dir;
  dir.write("silent.dia", spectrum(false, 'E', false));
  const std::string err = error_of([&] { parse_in(dir, R"({"kind":"master","file":"silent.dia","geometry":"cross_section"})"); });
  EXPECT_NE(err.find("/debris/flux/0/quantity"), std::string::npos) << err;
  EXPECT_NE(err.find("does not say"), std::string::npos) << err;
  const auto s = parse_in(dir, R"({"kind":"master","file":"silent.dia","geometry":"cross_section",
                                   "quantity":"cumulative","sources":["COLL"]})");
  EXPECT_NEAR(s.sources[0].table.cumulative(2e-4), F_coll(2e-4), 1e-9 * F_coll(2e-4));

  dir.write("cum.dia", spectrum(false));
  const std::string contra = error_of([&] {
    parse_in(dir, R"({"kind":"master","file":"cum.dia","geometry":"cross_section","quantity":"differential"})");
  });
  EXPECT_NE(contra.find("contradicts"), std::string::npos) << contra;
  EXPECT_NE(contra.find("cum.dia:2"), std::string::npos) << contra;  // the header line that says "Cumulative"
}

TEST(MasterSpectrum, MissingColumnIsAnErrorNamingFileAndLine) {
  TempDir dir;
  std::string text = spectrum(false);
  // Drop the last value of the fourth data row (line 7: two comment lines, the names, then rows from line 4).
  std::vector<std::string> lines;
  for (std::size_t a = 0, b; (b = text.find('\n', a)) != std::string::npos; a = b + 1) lines.push_back(text.substr(a, b - a));
  lines[6] = lines[6].substr(0, lines[6].rfind(' '));
  std::string cut;
  for (const auto& l : lines) cut += l + "\n";
  dir.write("cut.dia", cut);
  const std::string err = error_of([&] { parse_in(dir, R"({"kind":"master","file":"cut.dia","geometry":"cross_section"})"); });
  EXPECT_NE(err.find("cut.dia:7"), std::string::npos) << err;
  EXPECT_NE(err.find("expected 5 columns, found 4"), std::string::npos) << err;

  // Every row one short of the names: the header names a column the rows do not have.
  dir.write("short.dia", "# Cumulative\n# Diameter EXPL COLL TOTAL\n1e-5 1 2\n1e-4 0.5 1\n");
  const std::string err2 = error_of([&] { parse_in(dir, R"({"kind":"master","file":"short.dia","geometry":"cross_section"})"); });
  EXPECT_NE(err2.find("short.dia:3"), std::string::npos) << err2;
  EXPECT_NE(err2.find("names 4 columns but this row has 3"), std::string::npos) << err2;

  // A source the header does not name: the header's line, with the names it has.
  dir.write("run.dia", spectrum(false));
  const std::string err3 = error_of([&] {
    parse_in(dir, R"({"kind":"master","file":"run.dia","geometry":"cross_section","sources":["NAKD"]})");
  });
  EXPECT_NE(err3.find("run.dia:3"), std::string::npos) << err3;
  EXPECT_NE(err3.find("EXPL, COLL, MET, TOTAL"), std::string::npos) << err3;
}

TEST(MasterSpectrum, TotalWithItsSourcesCountsTwiceAndAWrongTotalIsWarned) {
  TempDir dir;
  dir.write("run.dia", spectrum(false));
  const std::string err = error_of([&] {
    parse_in(dir, R"({"kind":"master","file":"run.dia","geometry":"cross_section","sources":["EXPL","TOTAL"]})");
  });
  EXPECT_NE(err.find("counts them twice"), std::string::npos) << err;
  const auto total = parse_in(dir, R"({"kind":"master","file":"run.dia","geometry":"cross_section","sources":["TOTAL"]})");
  ASSERT_EQ(total.sources.size(), 1u);
  dir.write("bad_total.dia", "# Cumulative\n# Diameter A B TOTAL\n1e-5 2 1 4\n1e-2 1 0.5 1.5\n");
  const auto s = parse_in(dir, R"({"kind":"master","file":"bad_total.dia","geometry":"cross_section"})");
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("bad_total.dia:3"), std::string::npos) << s.warnings[0];
}

TEST(MasterSpectrum, SourceWithNoFluxAboveASizeEndsThere) {
  // A cumulative column that is zero from 1 mm up: all its particles are below 1 mm; rate = F(d_c) − F(1 mm)·0.
  TempDir dir;
  dir.write("tail.dia",
            "# Cumulative\n# Diameter NAKD EMPTY TOTAL\n"
            "1e-5 1.0D+02 0 1e2\n1e-4 1.0D+01 0 1e1\n1e-3 0 0 0\n1e-2 0 0 0\n");
  const auto s = parse_in(dir, R"({"kind":"master","file":"tail.dia","geometry":"cross_section"})");
  ASSERT_EQ(s.sources.size(), 1u);  // EMPTY has no flux: left out, with a note
  EXPECT_NE(s.sources[0].notes.back().find("EMPTY"), std::string::npos);
  const auto r = run(s, common_in(dir));
  // F = 1000 (d/1e-5)^-1 ... here F(≥d) = 100 (d/1e-5)^-1 up to 1e-4; with W = D the rate is L D F(d_c) (to 1e-12).
  const double F_dc = 100 * std::pow((1e-4 / 3) / 1e-5, -1.0);
  EXPECT_NEAR(r.total.cuts_per_year(), 2e4 * 1e-4 * F_dc, 1e-9 * 2e4 * 1e-4 * F_dc);
}

TEST(MasterSpectrum, SigmaFileGivesTheOneSigmaHighFlux) {
  TempDir dir;
  dir.write("run.dia", spectrum(false));
  dir.write("run.dia.sigm", spectrum(false, 'E', true, 0.5));  // σ = half of every value
  const auto s = parse_in(dir, R"({"kind":"master","file":"run.dia","geometry":"cross_section","uncertainty":true,
                                   "sources":["COLL"]})");
  ASSERT_TRUE(s.sources[0].sigma_high.has_value());
  for (double d : kDiameters) EXPECT_NEAR(s.sources[0].sigma_high->cumulative(d), 1.5 * F_coll(d), 1e-9 * F_coll(d));

  // A .sigm whose diameters differ from the spectrum's: its own file:line.
  std::string bad = spectrum(false, 'E', true, 0.5);
  bad.replace(bad.find("3.0000E-04"), 10, "4.0000E-04");
  dir.write("run.dia.sigm", bad);
  const std::string err = error_of([&] {
    parse_in(dir, R"({"kind":"master","file":"run.dia","geometry":"cross_section","uncertainty":true})");
  });
  EXPECT_NE(err.find("run.dia.sigm:7"), std::string::npos) << err;
}

TEST(OrdemRangeBins, MaterialClassesKeptApartThroughTheColumnMapping) {
  // ORDEM-style range bins: lower edge, upper edge, then one flux column per material class (per bin, m⁻² yr⁻¹).
  // Class c has F_c(≥d) = A_c (d/1e-5)^-2 inside [1e-5, 1e-2) and nothing above 1 cm.
  TempDir dir;
  const double edges[] = {1e-5, 1e-4, 1e-3, 1e-2};
  const double A[] = {50, 20, 5};  // low, medium, high density
  auto F = [&](int c, double d) { return d >= 1e-2 ? 0.0 : A[c] * std::pow(d / 1e-5, -2.0); };
  std::string text = "! ORDEM-style range-bin flux (synthetic)\n# lower[m] upper[m] LD MD HD\n";
  for (int i = 0; i < 3; ++i)
    text += fmt::format("{:.6e} {:.6e} {:.10e} {:.10e} {:.10e}\n", edges[i], edges[i + 1],
                        F(0, edges[i]) - F(0, edges[i + 1]), F(1, edges[i]) - F(1, edges[i + 1]),
                        F(2, edges[i]) - F(2, edges[i + 1]));
  dir.write("ordem.txt", text);
  std::string sources;
  const char* names[] = {"LD", "MD", "HD"};
  for (int c = 0; c < 3; ++c)
    sources += fmt::format(R"({}{{"kind":"table","file":"ordem.txt","format":"whitespace","quantity":"per_bin",
        "upper_edge_column":2,"flux_column":{},"geometry":"cross_section","source":"debris","label":"ORDEM {}"}})",
                           c ? "," : "", c + 3, names[c]);
  const auto s = parse_in(dir, sources);
  const auto r = run(s, common_in(dir));
  ASSERT_EQ(r.sources.size(), 3u);
  // The top bin [1 mm, 1 cm) counts: rate = L D (F(d_c) − 0) to 10⁻¹².
  for (int c = 0; c < 3; ++c) {
    const double expect = 2e4 * 1e-4 * F(c, 1e-4 / 3);
    EXPECT_EQ(r.sources[c].label, std::string("ORDEM ") + names[c]);
    EXPECT_NEAR(r.sources[c].rate.cuts_per_year, expect, 1e-9 * expect) << names[c];
  }
  // Gapped bins are an error naming the row.
  dir.write("gap.txt", "# lo hi LD\n1e-5 1e-4 1\n2e-4 1e-3 1\n");
  const std::string err = error_of([&] {
    parse_in(dir, R"({"kind":"table","file":"gap.txt","format":"whitespace","quantity":"per_bin",
        "upper_edge_column":2,"flux_column":3,"geometry":"cross_section","source":"debris"})");
  });
  EXPECT_NE(err.find("gap.txt:2"), std::string::npos) << err;
  EXPECT_NE(err.find("contiguous"), std::string::npos) << err;
}

TEST(MasterSpectrum, SigmaBasisIsTheLognormalWithTheSigmasCoefficientOfVariation) {
  // σ = half of every value: the 1-σ high rate is 1.5 × the rate, r = 0.5, σ(ln K) = √ln(1 + r²) (MODEL.md §16).
  TempDir dir;
  dir.write("run.dia", spectrum(false));
  dir.write("run.dia.sigm", spectrum(false, 'E', true, 0.5));
  const auto s = parse_in(dir, R"({"kind":"master","file":"run.dia","geometry":"cross_section","uncertainty":true})",
                          R"(, "environment": {"basis":"master_sigma"})");
  const auto r = run(s, common_in(dir));
  ASSERT_TRUE(r.environment);
  const double sigma = std::sqrt(std::log(1.25));
  EXPECT_NEAR(r.environment->factor[2], std::exp(1.6448536269514722 * sigma), 1e-9);
  EXPECT_NEAR(r.environment->factor[1], 1.0, 1e-12);
  EXPECT_NEAR(r.environment->cuts_per_day[0], r.cuts_per_strand_per_day * std::exp(-1.6448536269514722 * sigma),
              1e-9 * r.cuts_per_strand_per_day);
}

// A spectrum file that is not there (issue #25 item 3): the error names the JSON path of the key and the file as the
// user wrote it, not only where the shipped tables were looked for.
TEST(MasterSpectrum, MissingFileNamesItsJsonPathAndTheGivenName) {
  TempDir dir;
  const std::string err =
      error_of([&] { parse_in(dir, R"({"kind":"master","file":"nowhere.dia","geometry":"cross_section"})"); });
  EXPECT_NE(err.find("/debris/flux/0/file: \"nowhere.dia\": "), std::string::npos) << err;
  dir.write("run.dia", spectrum(false));
  const std::string sigma = error_of([&] {
    parse_in(dir, R"({"kind":"master","file":"run.dia","geometry":"cross_section","sigma_file":"run_sigma.dia"})");
  });
  EXPECT_NE(sigma.find("/debris/flux/0/sigma_file: \"run_sigma.dia\": "), std::string::npos) << sigma;
}
