// NRLMSISE-00 (nrlmsise00.hpp) against the model's official check cases, analytic limits and its input checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "dtes/error.hpp"
#include "dtes/lifetime/nrlmsise00.hpp"

using namespace dtes;
using namespace dtes::lifetime::nrlmsise00;

namespace {

// The 17 check cases of the reference release, as its test driver runs them (day 172, UT 29000 s, 400 km,
// 60° N, 70° W, LST 16 h, F10.7A = F10.7 = 150, Ap 4, and one variation each; the last two use a 3-hourly ap
// history of 100 throughout, switch 9 = −1), and the printed outputs (7 significant digits, cm⁻³, g/cm³, K):
// He, O, N₂, O₂, Ar, total mass (GTD7: without anomalous O), H, N, anomalous O, T∞, T(z). Source: the
// DOCUMENTATION "Testing Output" of the public-domain C release of NRLMSISE-00 (D. Brodowski, 2007), whose
// values equal the official Fortran package's test output.
struct CheckCase {
  int day;
  double ut_s, altitude_km, latitude_deg, longitude_deg, lst_h, f107a, f107, ap;
  bool history;
  double printed[11];
};

const CheckCase kCases[17] = {
    {172, 29000, 400, 60, -70, 16, 150, 150, 4, false,
     {6.665177E+05, 1.138806E+08, 1.998211E+07, 4.022764E+05, 3.557465E+03, 4.074714E-15, 3.475312E+04, 4.095913E+06,
      2.667273E+04, 1.250540E+03, 1.241416E+03}},
    {81, 29000, 400, 60, -70, 16, 150, 150, 4, false,
     {3.407293E+06, 1.586333E+08, 1.391117E+07, 3.262560E+05, 1.559618E+03, 5.001846E-15, 4.854208E+04, 4.380967E+06,
      6.956682E+03, 1.166754E+03, 1.161710E+03}},
    {172, 75000, 1000, 60, -70, 16, 150, 150, 4, false,
     {1.123767E+05, 6.934130E+04, 4.247105E+01, 1.322750E-01, 2.618848E-05, 2.756772E-18, 2.016750E+04, 5.741256E+03,
      2.374394E+04, 1.239892E+03, 1.239891E+03}},
    {172, 29000, 100, 60, -70, 16, 150, 150, 4, false,
     {5.411554E+07, 1.918893E+11, 6.115826E+12, 1.225201E+12, 6.023212E+10, 3.584426E-10, 1.059880E+07, 2.615737E+05,
      2.819879E-42, 1.027318E+03, 2.068878E+02}},
    {172, 29000, 400, 0, -70, 16, 150, 150, 4, false,
     {1.851122E+06, 1.476555E+08, 1.579356E+07, 2.633795E+05, 1.588781E+03, 4.809630E-15, 5.816167E+04, 5.478984E+06,
      1.264446E+03, 1.212396E+03, 1.208135E+03}},
    {172, 29000, 400, 60, 0, 16, 150, 150, 4, false,
     {8.673095E+05, 1.278862E+08, 1.822577E+07, 2.922214E+05, 2.402962E+03, 4.355866E-15, 3.686389E+04, 3.897276E+06,
      2.667273E+04, 1.220146E+03, 1.212712E+03}},
    {172, 29000, 400, 60, -70, 4, 150, 150, 4, false,
     {5.776251E+05, 6.979139E+07, 1.236814E+07, 2.492868E+05, 1.405739E+03, 2.470651E-15, 5.291986E+04, 1.069814E+06,
      2.667273E+04, 1.116385E+03, 1.112999E+03}},
    {172, 29000, 400, 60, -70, 16, 70, 150, 4, false,
     {3.740304E+05, 4.782720E+07, 5.240380E+06, 1.759875E+05, 5.501649E+02, 1.571889E-15, 8.896776E+04, 1.979741E+06,
      9.121815E+03, 1.031247E+03, 1.024848E+03}},
    {172, 29000, 400, 60, -70, 16, 150, 180, 4, false,
     {6.748339E+05, 1.245315E+08, 2.369010E+07, 4.911583E+05, 4.578781E+03, 4.564420E-15, 3.244595E+04, 5.370833E+06,
      2.667273E+04, 1.306052E+03, 1.293374E+03}},
    {172, 29000, 400, 60, -70, 16, 150, 150, 40, false,
     {5.528601E+05, 1.198041E+08, 3.495798E+07, 9.339618E+05, 1.096255E+04, 4.974543E-15, 2.686428E+04, 4.889974E+06,
      2.805445E+04, 1.361868E+03, 1.347389E+03}},
    {172, 29000, 0, 60, -70, 16, 150, 150, 4, false,
     {1.375488E+14, 0, 2.049687E+19, 5.498695E+18, 2.451733E+17, 1.261066E-03, 0, 0, 0, 1.027318E+03, 2.814648E+02}},
    {172, 29000, 10, 60, -70, 16, 150, 150, 4, false,
     {4.427443E+13, 0, 6.597567E+18, 1.769929E+18, 7.891680E+16, 4.059139E-04, 0, 0, 0, 1.027318E+03, 2.274180E+02}},
    {172, 29000, 30, 60, -70, 16, 150, 150, 4, false,
     {2.127829E+12, 0, 3.170791E+17, 8.506280E+16, 3.792741E+15, 1.950822E-05, 0, 0, 0, 1.027318E+03, 2.374389E+02}},
    {172, 29000, 50, 60, -70, 16, 150, 150, 4, false,
     {1.412184E+11, 0, 2.104370E+16, 5.645392E+15, 2.517142E+14, 1.294709E-06, 0, 0, 0, 1.027318E+03, 2.795551E+02}},
    {172, 29000, 70, 60, -70, 16, 150, 150, 4, false,
     {1.254884E+10, 0, 1.874533E+15, 4.923051E+14, 2.239685E+13, 1.147668E-07, 0, 0, 0, 1.027318E+03, 2.190732E+02}},
    {172, 29000, 400, 60, -70, 16, 150, 150, 4, true,
     {5.196477E+05, 1.274494E+08, 4.850450E+07, 1.720838E+06, 2.354487E+04, 5.881940E-15, 2.500078E+04, 6.279210E+06,
      2.667273E+04, 1.426412E+03, 1.408608E+03}},
    {172, 29000, 100, 60, -70, 16, 150, 150, 4, true,
     {4.260860E+07, 1.241342E+11, 4.929562E+12, 1.048407E+12, 4.993465E+10, 2.914304E-10, 8.831229E+06, 2.252516E+05,
      2.415246E-42, 1.027318E+03, 1.934071E+02}},
};

Inputs inputs_of(const CheckCase& k) {
  Inputs in;
  in.day_of_year = k.day;
  in.ut_s = k.ut_s;
  in.altitude_km = k.altitude_km;
  in.latitude_deg = k.latitude_deg;
  in.longitude_deg = k.longitude_deg;
  in.local_solar_time_h = k.lst_h;
  in.f107a_sfu = k.f107a;
  in.f107_sfu = k.f107;
  in.ap_daily = k.ap;
  if (k.history) in.ap_history = std::array<double, 7>{100, 100, 100, 100, 100, 100, 100};
  return in;
}

// The outputs in the printed order and units (cm⁻³, g/cm³, K).
std::array<double, 11> printed_order(const Output& o) {
  return {o.he_m3 * 1e-6, o.o_m3 * 1e-6,  o.n2_m3 * 1e-6, o.o2_m3 * 1e-6, o.ar_m3 * 1e-6,
          o.mass_density_kg_m3 * 1e-3,    o.h_m3 * 1e-6,  o.n_m3 * 1e-6,  o.anomalous_o_m3 * 1e-6,
          o.exospheric_temperature_K,     o.temperature_K};
}

const char* const kOutputNames[11] = {"He", "O", "N2", "O2", "Ar", "mass", "H", "N", "anomalous O", "T_inf", "T"};

std::string coefficients_path() {
  return std::string(DTES_LIFETIME_TEST_DATA) + "/../../../modules/lifetime/data/nrlmsise00/coefficients.txt";
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

template <class F>
std::string input_error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

}  // namespace

// Every printed digit: the printed values carry 7 significant digits (C's %E), and each computed value must round
// to exactly the printed one (within half a unit of the 7th digit, at most 5e-7 relative).
TEST(Nrlmsise00, OfficialCheckCasesToThePrintedDigits) {
  double worst = 0;
  for (int i = 0; i < 17; ++i) {
    const auto got = printed_order(evaluate(inputs_of(kCases[i])));
    for (int j = 0; j < 11; ++j) {
      const double want = kCases[i].printed[j];
      if (want == 0) {
        EXPECT_EQ(got[j], 0.0) << "case " << i + 1 << " " << kOutputNames[j];
      } else {
        // Half a unit in the 7th significant digit: the value rounds to exactly the printed one.
        const double half_unit = 0.5 * std::pow(10.0, std::floor(std::log10(std::abs(want))) - 6);
        EXPECT_LE(std::abs(got[j] - want), half_unit * (1 + 1e-9))
            << "case " << i + 1 << " " << kOutputNames[j] << ": " << got[j] << " vs printed " << want;
        worst = std::max(worst, std::abs(got[j] / want - 1));
      }
    }
  }
  std::printf("NRLMSISE-00, 17 check cases x 11 outputs: worst relative difference from the printed values %.2e\n",
              worst);
}

// With every variation switched off the model is its global mean: the same atmosphere whatever the day, time,
// place, solar flux or geomagnetic activity (every G(L) term, the turbopause and gravity variations are switched).
TEST(Nrlmsise00, AllSwitchesOffGiveTheGlobalMean) {
  Switches off;
  off.fill(0);
  for (const double z : {30.0, 70.0, 100.0, 400.0}) {
    Inputs a = inputs_of(kCases[0]);
    a.altitude_km = z;
    Inputs b = a;
    b.day_of_year = 81;
    b.ut_s = 70000;
    b.latitude_deg = -10;
    b.longitude_deg = 100;
    b.local_solar_time_h = 3;
    b.f107_sfu = 220;
    b.f107a_sfu = 180;
    b.ap_daily = 50;
    const Output oa = evaluate(a, off), ob = evaluate(b, off);
    EXPECT_DOUBLE_EQ(oa.drag_mass_density_kg_m3, ob.drag_mass_density_kg_m3) << z;
    EXPECT_DOUBLE_EQ(oa.temperature_K, ob.temperature_K) << z;
    EXPECT_GT(oa.drag_mass_density_kg_m3, 0) << z;
    // and differs from the model with its variations on (the switches do act)
    EXPECT_NE(evaluate(b).drag_mass_density_kg_m3, ob.drag_mass_density_kg_m3) << z;
  }
}

// GTD7D: the drag density adds anomalous oxygen at 16 u (the model's 1.66e-27 kg per u); at 1000 km in the check
// case it is a fifth of the drag density, so leaving it out would bias drag there.
TEST(Nrlmsise00, DragDensityIncludesAnomalousOxygen) {
  const Output o = evaluate(inputs_of(kCases[2]));  // 1000 km
  EXPECT_NEAR(o.drag_mass_density_kg_m3 - o.mass_density_kg_m3, 16 * 1.66e-27 * o.anomalous_o_m3,
              1e-12 * o.drag_mass_density_kg_m3);
  // From the printed values: (2.756772e-18 + 16 × 1.66e-24 × 2.374394e4) g/cm³.
  EXPECT_NEAR(o.drag_mass_density_kg_m3 / ((2.756772e-18 + 16 * 1.66e-24 * 2.374394e4) * 1e3), 1.0, 1e-6);
  EXPECT_NEAR(1 - o.mass_density_kg_m3 / o.drag_mass_density_kg_m3, 0.1862, 1e-3);
  EXPECT_DOUBLE_EQ(density_kg_m3(inputs_of(kCases[2])), o.drag_mass_density_kg_m3);
  // Below 72.5 km there is no anomalous oxygen: both totals agree.
  const Output low = evaluate(inputs_of(kCases[12]));  // 30 km
  EXPECT_EQ(low.drag_mass_density_kg_m3, low.mass_density_kg_m3);
}

// Hydrostatic equilibrium: density falls with height at every step from the ground to 1000 km, across the
// 62.5–72.5 km transition, the 120 km lower boundary and the 300 km switch of the node temperatures.
TEST(Nrlmsise00, DensityFallsMonotonicallyWithAltitude) {
  Inputs in = inputs_of(kCases[0]);
  for (const bool history : {false, true}) {
    if (history) in.ap_history = std::array<double, 7>{100, 100, 100, 100, 100, 100, 100};
    in.altitude_km = 0;
    double previous = evaluate(in).drag_mass_density_kg_m3;
    for (int i = 1; i <= 4000; ++i) {
      in.altitude_km = 0.25 * i;
      const double rho = evaluate(in).drag_mass_density_kg_m3;
      ASSERT_LT(rho, previous) << "at " << in.altitude_km << " km, history " << history;
      previous = rho;
    }
  }
}

// Bates-Walker profile: the temperature tends to T∞ high up (within 1e-6 at 2000 km), and the lower atmosphere's
// temperature is independent of F10.7 and Ap where the model holds them constant (below 72.5 km, T∞ is the global
// mean 1027.318 K whatever the activity).
TEST(Nrlmsise00, TemperatureLimits) {
  Inputs in = inputs_of(kCases[0]);
  in.altitude_km = 2000;
  const Output high = evaluate(in);
  EXPECT_NEAR(high.temperature_K / high.exospheric_temperature_K, 1.0, 1e-6);
  in.altitude_km = 50;
  const Output quiet = evaluate(in);
  in.f107_sfu = in.f107a_sfu = 250;
  in.ap_daily = 100;
  const Output active = evaluate(in);
  EXPECT_NEAR(active.exospheric_temperature_K, 1027.318, 1e-3);
  EXPECT_NEAR(active.exospheric_temperature_K, quiet.exospheric_temperature_K, 1e-9);
}

// With the tides off (switches 7, 8, 14), local time drops out of the model; with them on it does not.
TEST(Nrlmsise00, TidalSwitchesRemoveLocalTime) {
  Switches sw = default_switches();
  sw[7] = sw[8] = sw[14] = 0;
  Inputs a = inputs_of(kCases[0]), b = a;
  b.local_solar_time_h = 4.0;
  EXPECT_DOUBLE_EQ(evaluate(a, sw).drag_mass_density_kg_m3, evaluate(b, sw).drag_mass_density_kg_m3);
  EXPECT_GT(std::abs(evaluate(a).drag_mass_density_kg_m3 / evaluate(b).drag_mass_density_kg_m3 - 1), 0.5);
}

// ap = 4 is the model's zero of geomagnetic activity: a quiet history (every 3-hourly ap = 4) gives the same
// atmosphere as a daily Ap of 4, since both activity functions vanish; with switch 9 = 0 the history is ignored.
TEST(Nrlmsise00, QuietApHistoryEqualsQuietDailyAp) {
  const Inputs daily = inputs_of(kCases[0]);
  Inputs history = daily;
  history.ap_history = std::array<double, 7>{4, 4, 4, 4, 4, 4, 4};
  for (const double z : {20.0, 100.0, 400.0}) {
    Inputs d = daily, h = history;
    d.altitude_km = h.altitude_km = z;
    EXPECT_NEAR(evaluate(h).drag_mass_density_kg_m3 / evaluate(d).drag_mass_density_kg_m3, 1.0, 1e-14) << z;
  }
  Switches off = default_switches();
  off[9] = 0;
  Inputs stormy = inputs_of(kCases[15]);  // history of 100
  Inputs plain = stormy;  // the same daily Ap, no history
  plain.ap_history.reset();
  EXPECT_DOUBLE_EQ(evaluate(stormy, off).drag_mass_density_kg_m3, evaluate(plain, off).drag_mass_density_kg_m3);
}

TEST(Nrlmsise00, LocalSolarTimeFromUtAndLongitude) {
  EXPECT_DOUBLE_EQ(local_solar_time_h(43200, 0), 12.0);
  EXPECT_NEAR(local_solar_time_h(29000, -70), 29000 / 3600.0 - 70 / 15.0, 1e-12);  // 3.389 h
  EXPECT_DOUBLE_EQ(local_solar_time_h(0, -90), 18.0);                              // the previous solar day
  EXPECT_DOUBLE_EQ(local_solar_time_h(82800, 30), 1.0);                            // the next solar day
  EXPECT_DOUBLE_EQ(local_solar_time_h(0, 180), 12.0);
  // Without a given local time the model uses the helper's: the same result as passing it explicitly.
  Inputs implicit = inputs_of(kCases[0]);
  implicit.local_solar_time_h.reset();
  Inputs explicit_lst = implicit;
  explicit_lst.local_solar_time_h = local_solar_time_h(implicit.ut_s, implicit.longitude_deg);
  EXPECT_EQ(evaluate(implicit).drag_mass_density_kg_m3, evaluate(explicit_lst).drag_mass_density_kg_m3);
}

TEST(Nrlmsise00, BadInputNamesTheField) {
  auto with = [](auto change) {
    Inputs in = inputs_of(kCases[0]);
    change(in);
    return input_error_of([&] { evaluate(in); });
  };
  EXPECT_NE(with([](Inputs& in) { in.altitude_km = -1; }).find("altitude_km: expected a number in [0, 2500], got -1"),
            std::string::npos);
  EXPECT_NE(with([](Inputs& in) { in.latitude_deg = std::nan(""); }).find("latitude_deg"), std::string::npos);
  EXPECT_NE(with([](Inputs& in) { in.day_of_year = 0; }).find("day_of_year"), std::string::npos);
  EXPECT_NE(with([](Inputs& in) { in.f107_sfu = 0; }).find("f107_sfu"), std::string::npos);
  EXPECT_NE(with([](Inputs& in) { in.ap_history = std::array<double, 7>{4, 4, -1, 4, 4, 4, 4}; })
                .find("ap_history[2]"),
            std::string::npos);
  Switches sw = default_switches();
  sw[9] = -1;
  EXPECT_NE(input_error_of([&] { evaluate(inputs_of(kCases[0]), sw); }).find("needs the 7-element"),
            std::string::npos);
  sw = default_switches();
  sw[3] = 5;
  EXPECT_NE(input_error_of([&] { evaluate(inputs_of(kCases[0]), sw); }).find("switch 3: expected 0, 1 or 2, got 5"),
            std::string::npos);
}

// The shipped (embedded) set is the repository's file, and a file given by path is read the same way.
TEST(Nrlmsise00, CoefficientFileReadByPathEqualsShipped) {
  const Coefficients& shipped = Coefficients::shipped();
  EXPECT_NE(shipped.source.find("embedded"), std::string::npos);
  EXPECT_DOUBLE_EQ(shipped.pt[0], 9.86573E-01);
  EXPECT_DOUBLE_EQ(shipped.pd[8][0], 6.04050E-02);  // anomalous O: first element of its set
  EXPECT_DOUBLE_EQ(shipped.pdl[1][15], 123.435);  // za, the Bates/spline junction [km]
  EXPECT_DOUBLE_EQ(shipped.pavgm[6], 2.86760E+02);
  const Coefficients file = Coefficients::read_file(coefficients_path());
  EXPECT_EQ(file.pt, shipped.pt);
  EXPECT_EQ(file.pd, shipped.pd);
  EXPECT_EQ(file.pma, shipped.pma);
  EXPECT_EQ(file.pavgm, shipped.pavgm);
  const Inputs in = inputs_of(kCases[3]);
  EXPECT_EQ(evaluate(in, default_switches(), file).drag_mass_density_kg_m3, density_kg_m3(in));
}

TEST(Nrlmsise00, MalformedCoefficientFileNamesFileAndLine) {
  const std::string text = read_text(coefficients_path());
  ASSERT_GT(text.size(), 10000u);
  std::vector<std::string> lines;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) lines.push_back(l);
  auto joined = [](const std::vector<std::string>& ls) {
    std::string s;
    for (const auto& l : ls) s += l + "\n";
    return s;
  };
  auto error_of = [](const std::string& t) {
    return input_error_of([&] { Coefficients::parse(t, "msis.txt"); });
  };
  ASSERT_EQ(lines[5].rfind("ARRAY pt 150", 0), 0u);
  auto bad_number = lines;
  bad_number[9] = "1.0 2.0 x3 4.0 5.0";
  EXPECT_NE(error_of(joined(bad_number)).find("msis.txt:10: expected a number, got \"x3\""), std::string::npos);
  auto short_array = lines;
  short_array.erase(short_array.begin() + 10);  // pt loses five values; the next ARRAY line reports it
  EXPECT_NE(error_of(joined(short_array)).find("msis.txt:36: array pt (line 6) has 145 values, expected 150"),
            std::string::npos);
  auto wrong_shape = lines;
  wrong_shape[5] = "ARRAY pt 149";
  EXPECT_NE(error_of(joined(wrong_shape)).find("msis.txt:6: array pt must be '150'"), std::string::npos);
  auto no_pavgm = lines;
  while (no_pavgm.back().rfind("ARRAY pavgm", 0) != 0) no_pavgm.pop_back();
  no_pavgm.pop_back();
  EXPECT_NE(error_of(joined(no_pavgm)).find("msis.txt: array pavgm is missing"), std::string::npos);
  EXPECT_NE(input_error_of([] { Coefficients::read_file("/nonexistent/msis.txt"); }).find("cannot read"),
            std::string::npos);
}

// One shipped set, parsed once, shared by threads: concurrent first use gives identical results.
TEST(Nrlmsise00, ThreadsShareTheShippedCoefficients) {
  const Inputs in = inputs_of(kCases[0]);
  std::vector<double> got(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) threads.emplace_back([&, t] { got[t] = density_kg_m3(in); });
  for (auto& th : threads) th.join();
  for (int t = 1; t < 4; ++t) EXPECT_EQ(got[t], got[0]);
}

// Issue 12: the input check accepts altitudes up to 2500 km (was 2000), and the density keeps falling up there
// (H- and He-dominated diffusive tail); 2500.1 km is still an error naming the field and the range.
TEST(Nrlmsise00, AltitudeRangeReaches2500km) {
  Inputs in = inputs_of(kCases[0]);
  in.altitude_km = 2000;
  const double at_2000 = evaluate(in).drag_mass_density_kg_m3;
  in.altitude_km = 2500;
  const double at_2500 = evaluate(in).drag_mass_density_kg_m3;
  EXPECT_GT(at_2500, 0);
  EXPECT_LT(at_2500, at_2000);
  in.altitude_km = 2500.1;
  EXPECT_NE(input_error_of([&] { evaluate(in); }).find("altitude_km: expected a number in [0, 2500], got 2500.1"),
            std::string::npos);
}

// A Column (the expansions computed once for a time, place and weather) gives at every altitude exactly what
// evaluate() gives there: bit for bit, at each check case's inputs and at altitudes in every regime (below 72.5 km,
// the turbopause, below and above 300 km, the top).
TEST(Nrlmsise00, ColumnEqualsEvaluateAtEveryAltitude) {
  for (int i = 0; i < 17; ++i) {
    Inputs in = inputs_of(kCases[i]);
    const Column column(in);
    for (double z : {0.0, 10.0, 50.0, 72.5, 90.0, 110.0, 125.0, 200.0, 299.0, 300.0, 400.0, 1000.0, 2500.0}) {
      in.altitude_km = z;
      const Output want = evaluate(in), got = column.at(z);
      EXPECT_EQ(got.drag_mass_density_kg_m3, want.drag_mass_density_kg_m3) << "case " << i + 1 << " at " << z;
      EXPECT_EQ(got.temperature_K, want.temperature_K) << "case " << i + 1 << " at " << z;
      EXPECT_EQ(got.exospheric_temperature_K, want.exospheric_temperature_K) << "case " << i + 1 << " at " << z;
      EXPECT_EQ(got.he_m3, want.he_m3) << "case " << i + 1 << " at " << z;
    }
  }
  EXPECT_THROW(Column(inputs_of(kCases[0])).at(2600), dtes::InputError);
}

// Columns from shared parts (a Place, a Day and a Weather, issue #24) equal Column(Inputs) bit for bit at the daily-Ap
// check cases, in every altitude regime, also when one Place and one Day serve other days' and weathers' columns
// (the parts are combined, not cached per column), whichever altitude a column is first asked for; and the bulk
// path checks each part's inputs by name.
TEST(Nrlmsise00, ColumnFromSharedPartsEqualsColumnBitForBit) {
  const double altitudes[] = {0.0, 30.0, 72.5, 100.0, 125.0, 200.0, 299.0, 300.0, 449.0, 451.0, 700.0, 2500.0};
  for (int i = 0; i < 15; ++i) {  // cases 16 and 17 use the 3-hourly history, which the bulk path does not take
    const Inputs in = inputs_of(kCases[i]);
    const Place place(in);
    for (const int day : {in.day_of_year, 1, 366}) {
      const Day season(day);
      for (const double f107 : {in.f107_sfu, 72.0, 240.0}) {
        Inputs each = in;
        each.day_of_year = day;
        each.f107_sfu = f107;
        const Column want(each), got(place, season, Weather(f107, in.f107a_sfu, in.ap_daily));
        for (const double z : altitudes) {
          const Output a = want.at(z), b = got.at(z);
          EXPECT_EQ(b.drag_mass_density_kg_m3, a.drag_mass_density_kg_m3)
              << "case " << i + 1 << " day " << day << " at " << z;
          EXPECT_EQ(b.temperature_K, a.temperature_K) << "case " << i + 1 << " day " << day << " at " << z;
          EXPECT_EQ(b.o_m3, a.o_m3) << "case " << i + 1 << " day " << day << " at " << z;
          EXPECT_EQ(b.n2_m3, a.n2_m3) << "case " << i + 1 << " day " << day << " at " << z;
        }
        // A column builds each altitude regime's profiles on first use: from the top down (other first altitudes
        // in each regime) the values are the same.
        const Column down(place, season, Weather(f107, in.f107a_sfu, in.ap_daily));
        for (int k = static_cast<int>(std::size(altitudes)) - 1; k >= 0; --k) {
          const double z = std::min(altitudes[k] + 0.3, 2500.0);
          EXPECT_EQ(down.at(z).drag_mass_density_kg_m3, want.at(z).drag_mass_density_kg_m3)
              << "case " << i + 1 << " at " << z;
        }
      }
    }
  }
  // The first check case's printed total mass density (4.074714e-15 g/cm³ at 400 km) through the bulk path.
  const Inputs first = inputs_of(kCases[0]);
  EXPECT_NEAR(Column(Place(first), Day(172), Weather(150, 150, 4)).at(400).mass_density_kg_m3 * 1e-3, 4.074714e-15,
              0.5e-21);
  Inputs bad = first;
  bad.latitude_deg = 95;
  EXPECT_NE(input_error_of([&] { Place p(bad); }).find("latitude_deg"), std::string::npos);
  EXPECT_NE(input_error_of([] { Day d(0); }).find("day_of_year"), std::string::npos);
  EXPECT_NE(input_error_of([] { Weather w(0, 150, 4); }).find("f107_sfu"), std::string::npos);
  EXPECT_NE(input_error_of([] { Weather w(150, 150, 500); }).find("ap_daily"), std::string::npos);
}

// An orbit batch (issue #24): the F10.7-free parts computed once for a day and a daily Ap (OrbitParts, sharing what
// equals another day's parts) and the altitude parts once per set of heights (OrbitLevels) give, combined with any
// F10.7, the bits of the separate Columns' densities summed in order — each place at its own height, the heights
// spanning every regime (as the geodetic heights of an orbit's points do) — and the parts refuse another day or Ap.
TEST(Nrlmsise00, OrbitColumnsEqualTheSumOfSeparateColumnsBitForBit) {
  const double altitudes[] = {0.0, 30.0, 72.5, 100.0, 125.0, 200.0, 299.0, 300.0, 449.0, 451.0, 700.0, 2500.0};
  std::vector<Place> places;
  for (int i = 0; i < 15; ++i) places.emplace_back(inputs_of(kCases[i]));
  const OrbitParts winter(places, Day(355), 4.0);  // the parts below share their place-only fields with these
  for (const int day : {172, 1}) {
    const Day season(day);
    for (const double ap : {4.0, 40.0}) {
      const OrbitParts parts(places, season, ap, &winter);  // shared by every weather below
      for (int shift = 0; shift < 3; ++shift) {
        std::vector<double> z(places.size());
        for (std::size_t i = 0; i < z.size(); ++i) z[i] = altitudes[(i + shift * 5) % std::size(altitudes)];
        const OrbitLevels levels(places, z);
        for (const auto& [f107, f107a] : {std::pair{150.0, 150.0}, {72.0, 80.0}, {240.0, 201.5}}) {
          const Weather weather(f107, f107a, ap);
          double want = 0;
          for (std::size_t i = 0; i < places.size(); ++i)
            want += Column(places[i], season, weather).at(z[i]).drag_mass_density_kg_m3;
          EXPECT_EQ(OrbitColumns(places, season, weather, parts).drag_density_sum_kg_m3(levels), want)
              << "day " << day << " Ap " << ap << " F10.7 " << f107 << " shift " << shift;
        }
      }
    }
  }
  const OrbitParts parts(places, Day(172), 4.0);
  EXPECT_THROW(OrbitColumns(places, Day(173), Weather(150, 150, 4), parts), std::invalid_argument);
  EXPECT_THROW(OrbitColumns(places, Day(172), Weather(150, 150, 5), parts), std::invalid_argument);
  std::vector<double> z(places.size(), 400.0);
  z[3] = 2500.5;
  EXPECT_NE(input_error_of([&] { OrbitLevels l(places, z); }).find("altitude_km: expected a number in [0, 2500]"),
            std::string::npos);
}
