// NRLMSISE-00's orbit-batch internals (issue #24; modules/lifetime/src/nrlmsise00_detail.hpp): the thermosphere's
// expansions combined field by field (ThermospherePartsColumns, the vectorised pass that drops the terms zero in
// every column) against the expansion of each column on its own (ThermosphereParts, the path every Column takes),
// to the last bit.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "nrlmsise00_detail.hpp"

using namespace dtes::lifetime::nrlmsise00;
using namespace dtes::lifetime::nrlmsise00::detail;

namespace {

// The F10.7-free parts of every thermosphere set at `n` places spread over latitude, local time, UT and
// longitude (as an orbit's sample points are), on one day with one daily Ap, under `switches`.
std::vector<ColumnParts> parts_at_places(int n, int day_of_year, double ap_daily, const Switches& switches) {
  const Coefficients& c = Coefficients::shipped();
  const SwitchFactors sw = switch_factors(switches);
  const DayPhases day = day_phases(c, day_of_year, false);
  const std::array<double, kThermosphereSets> weather = weather_phases(c, ap_daily);
  std::vector<ColumnParts> out;
  for (int i = 0; i < n; ++i) {
    Inputs in;
    in.day_of_year = day_of_year;
    in.ap_daily = ap_daily;
    in.latitude_deg = -89.0 + 178.0 * i / (n - 1);
    in.ut_s = std::fmod(86400.0 * 0.6180339887498949 * (i + 0.5), 86400.0);
    in.longitude_deg = std::fmod(137.5 * i, 360.0) - 180.0;
    const double lst = std::fmod(24.0 * i / n + 3.0, 24.0);
    const Situation at = make_situation(in, lst, nullptr);
    const std::array<PlaceCosines, kThermosphereSets> place = place_phases(c, at, false);
    out.push_back(column_parts(at, sw, c, Phases{day, place, weather}));
  }
  return out;
}

// Every set's G(L) from its columns' parts field by field equals each column's own expansion bit for bit.
void expect_columns_equal_each_column(const std::vector<ColumnParts>& columns, const Switches& switches,
                                      double f107, double f107a, const char* what) {
  const Coefficients& c = Coefficients::shipped();
  const SwitchFactors sw = switch_factors(switches);
  const std::size_t n = columns.size();
  for (int k = 0; k < kThermosphereSets; ++k) {
    std::vector<ThermosphereParts> set(n);
    for (std::size_t i = 0; i < n; ++i) set[i] = columns[i].thermosphere[k];
    const Coefficients::Row150& p = thermosphere_set(c, k);
    const ThermospherePartsColumns soa(set.data(), n, p[30]);
    std::vector<double> g(n);
    thermosphere_expansions(p, soa, sw, f107 - f107a, f107a - 150.0, g.data());
    for (std::size_t i = 0; i < n; ++i) {
      const double want = thermosphere_expansion(p, set[i], sw, f107 - f107a, f107a - 150.0);
      EXPECT_EQ(std::bit_cast<std::uint64_t>(g[i]), std::bit_cast<std::uint64_t>(want))
          << what << ": set " << k << " column " << i << " F10.7 " << f107 << "/" << f107a << ": " << g[i]
          << " vs " << want;
    }
  }
}

}  // namespace

TEST(Nrlmsise00Batch, FieldByFieldExpansionsEqualEachColumnsBitForBit) {
  const Switches standard = default_switches();
  for (const int day : {1, 172, 300})
    for (const double ap : {4.0, 40.0}) {
      const std::vector<ColumnParts> columns = parts_at_places(97, day, ap, standard);  // (97: an odd tail lane)
      for (const auto& [f107, f107a] : {std::pair{150.0, 150.0}, {72.0, 80.0}, {240.0, 201.5}, {65.0, 250.0}})
        expect_columns_equal_each_column(columns, standard, f107, f107a, "standard switches");
    }
  // Other switches take the column-by-column combination (their weights and gates are not the standard loop's).
  Switches no_diurnal = standard;
  no_diurnal[7] = 0;
  expect_columns_equal_each_column(parts_at_places(20, 172, 4.0, no_diurnal), no_diurnal, 72.0, 80.0,
                                   "diurnal tide off");
}

// The fields dropped are those zero in every column: the pressure-gradient set ps (kSetPs) has only the zonal,
// annual and semidiurnal terms (the coefficient file's other ps coefficients are 0), so most of its 18 fields are
// not stored, while T∞'s set keeps its tides; a −0 constant term keeps every field (the sum could then be −0).
TEST(Nrlmsise00Batch, OnlyFieldsZeroInEveryColumnAreDropped) {
  using Columns = ThermospherePartsColumns;
  constexpr auto& kMember = Columns::kMember;
  const Coefficients& c = Coefficients::shipped();
  const std::vector<ColumnParts> columns = parts_at_places(16, 172, 4.0, default_switches());
  for (int k = 0; k < kThermosphereSets; ++k) {
    std::vector<ThermosphereParts> set;
    for (const ColumnParts& col : columns) set.push_back(col.thermosphere[k]);
    const Columns soa(set.data(), set.size(), thermosphere_set(c, k)[30]);
    EXPECT_TRUE(soa.exact_skips()) << "set " << k;
    for (int f = 0; f < Columns::kFields; ++f) {
      const double* v = soa.field(static_cast<Columns::Field>(f));
      bool zero_everywhere = true;
      for (std::size_t i = 0; i < set.size(); ++i) {
        const double want = set[i].*kMember[f];
        zero_everywhere = zero_everywhere && want == 0.0;
        if (v) {
          EXPECT_EQ(v[i], want) << "set " << k << " field " << f << " column " << i;
        }
        const bool uniform = soa.uniform(static_cast<Columns::Field>(f));
        EXPECT_EQ(soa.column(i).*kMember[f], v || uniform ? want : 0.0)
            << "set " << k << " field " << f << " column " << i;
        if (uniform) {
          EXPECT_EQ(soa.uniform_value(static_cast<Columns::Field>(f)), want);
        }
      }
      EXPECT_EQ(v == nullptr, zero_everywhere || soa.uniform(static_cast<Columns::Field>(f)))
          << "set " << k << " field " << f;
    }
    // The annual term's seasonal cosine depends on the day alone: one value for every column.
    if (soa.field(Columns::kAnnual)) {
      EXPECT_TRUE(soa.uniform(Columns::kAnnualCos)) << "set " << k;
    }
    if (k == kSetPs) {
      int stored = 0;
      for (int f = 0; f < Columns::kFields; ++f) stored += soa.field(static_cast<Columns::Field>(f)) != nullptr;
      EXPECT_LE(stored, 6);
      EXPECT_EQ(soa.field(Columns::kDiurnal), nullptr);
    }
    if (k == kSetPt) {
      EXPECT_NE(soa.field(Columns::kDiurnal), nullptr);
      EXPECT_NE(soa.field(Columns::kSemidiurnal), nullptr);
    }
  }
  std::vector<ThermosphereParts> ps;
  for (const ColumnParts& col : columns) ps.push_back(col.thermosphere[kSetPs]);
  const Columns negative_zero(ps.data(), ps.size(), -0.0);
  EXPECT_FALSE(negative_zero.exact_skips());
  for (int f = 0; f < Columns::kFields; ++f) {  // nothing dropped: each field stored or kept as its one value
    const auto field = static_cast<Columns::Field>(f);
    EXPECT_TRUE(negative_zero.field(field) != nullptr || negative_zero.uniform(field)) << "field " << f;
  }
}

// Parts of the same places on another day share, with `like`, the fields that are equal to the bit (those that
// depend on the place alone: the zonal latitude structure, the UT terms' latitude factors) and store the others,
// and the combination from either gives each column's own expansion bit for bit.
TEST(Nrlmsise00Batch, PartsOfAnotherDayShareThePlaceFields) {
  using Columns = ThermospherePartsColumns;
  const Coefficients& c = Coefficients::shipped();
  const SwitchFactors sw = switch_factors(default_switches());
  const std::vector<ColumnParts> summer = parts_at_places(33, 172, 4.0, default_switches()),
                                 winter = parts_at_places(33, 355, 4.0, default_switches());
  for (const int k : {kSetPt, kSetPd0}) {  // (sets with a zonal structure and a diurnal tide)
    std::vector<ThermosphereParts> a, b;
    for (std::size_t i = 0; i < summer.size(); ++i) {
      a.push_back(summer[i].thermosphere[k]);
      b.push_back(winter[i].thermosphere[k]);
    }
    const Coefficients::Row150& p = thermosphere_set(c, k);
    const Columns first(a.data(), a.size(), p[30]);
    const Columns second(b.data(), b.size(), p[30], &first);
    ASSERT_NE(first.field(Columns::kZonal), nullptr) << "set " << k;
    EXPECT_EQ(second.field(Columns::kZonal), first.field(Columns::kZonal)) << "set " << k;  // shared storage
    ASSERT_NE(second.field(Columns::kDiurnal), nullptr) << "set " << k;
    EXPECT_NE(second.field(Columns::kDiurnal), first.field(Columns::kDiurnal)) << "set " << k;  // the day's own
    std::vector<double> g(b.size());
    thermosphere_expansions(p, second, sw, 240.0 - 201.5, 201.5 - 150.0, g.data());
    for (std::size_t i = 0; i < b.size(); ++i)
      EXPECT_EQ(std::bit_cast<std::uint64_t>(g[i]),
                std::bit_cast<std::uint64_t>(thermosphere_expansion(p, b[i], sw, 240.0 - 201.5, 201.5 - 150.0)))
          << "set " << k << " column " << i;
  }
}
