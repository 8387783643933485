// NRLMSISE-00: the G(L) expansions. Every varying model parameter (T∞, the lower-boundary temperature and
// densities, the node temperatures) is its global mean times 1 + G(L), where G(L) is a sum of spherical harmonics
// in latitude with annual, semiannual and local-time (diurnal, semidiurnal, terdiurnal) variations, F10.7 and
// geomagnetic terms, and longitude/UT terms (Hedin 1987, 1991; Picone et al. 2002, appendix). Each term group is
// weighted by its switch, so a variation can be turned off for tests.
#include <cmath>
#include <initializer_list>

#include "nrlmsise00_detail.hpp"

namespace dtes::lifetime::nrlmsise00::detail {

SwitchFactors switch_factors(const Switches& switches) {
  SwitchFactors f;
  for (int i = 0; i < 24; ++i) {
    if (i == 9) {
      f.main[i] = f.cross[i] = switches[i];
    } else {
      f.main[i] = switches[i] == 1 ? 1.0 : 0.0;
      f.cross[i] = switches[i] > 0 ? 1.0 : 0.0;
    }
  }
  return f;
}

Situation make_situation(const Inputs& in, double lst_h, const std::array<double, 7>* ap_history) {
  Situation at;
  at.day_of_year = in.day_of_year;
  at.ut_s = in.ut_s;
  at.latitude_deg = in.latitude_deg;
  at.longitude_deg = in.longitude_deg;
  at.lst_h = lst_h;
  at.f107_minus_mean = in.f107_sfu - in.f107a_sfu;
  at.mean_minus_150 = in.f107a_sfu - 150.0;
  at.ap_daily = in.ap_daily;
  at.ap_history = ap_history;

  // P_n^m(x), x = sin(latitude), in the reference's (unnormalised, Condon-Shortley-free) convention; the higher
  // degrees by the usual recurrences.
  const double x = std::sin(in.latitude_deg * kDegree), c = std::cos(in.latitude_deg * kDegree);
  const double x2 = x * x, x4 = x2 * x2, c2 = c * c;
  auto& p = at.legendre;
  p[0][1] = x;
  p[0][2] = 0.5 * (3.0 * x2 - 1.0);
  p[0][3] = 0.5 * (5.0 * x * x2 - 3.0 * x);
  p[0][4] = (35.0 * x4 - 30.0 * x2 + 3.0) / 8.0;
  p[0][5] = (63.0 * x2 * x2 * x - 70.0 * x2 * x + 15.0 * x) / 8.0;
  p[0][6] = (11.0 * x * p[0][5] - 5.0 * p[0][4]) / 6.0;
  p[1][1] = c;
  p[1][2] = 3.0 * x * c;
  p[1][3] = 1.5 * (5.0 * x2 - 1.0) * c;
  p[1][4] = 2.5 * (7.0 * x2 * x - 3.0 * x) * c;
  p[1][5] = 1.875 * (21.0 * x4 - 14.0 * x2 + 1.0) * c;
  p[1][6] = (11.0 * x * p[1][5] - 6.0 * p[1][4]) / 5.0;
  p[2][2] = 3.0 * c2;
  p[2][3] = 15.0 * c2 * x;
  p[2][4] = 7.5 * (7.0 * x2 - 1.0) * c2;
  p[2][5] = 3.0 * x * p[2][4] - 2.0 * p[2][3];
  p[2][6] = (11.0 * x * p[2][5] - 7.0 * p[2][4]) / 4.0;
  p[2][7] = (13.0 * x * p[2][6] - 8.0 * p[2][5]) / 5.0;
  p[3][3] = 15.0 * c2 * c;
  p[3][4] = 105.0 * c2 * c * x;
  p[3][5] = (9.0 * x * p[3][4] - 7.0 * p[3][3]) / 2.0;
  p[3][6] = (11.0 * x * p[3][5] - 8.0 * p[3][4]) / 3.0;

  for (int k = 1; k <= 3; ++k) {
    at.cos_lst[k] = std::cos(k * kHourAngle * lst_h);
    at.sin_lst[k] = std::sin(k * kHourAngle * lst_h);
  }
  at.cos_lon = std::cos(kDegree * in.longitude_deg);
  at.sin_lon = std::sin(kDegree * in.longitude_deg);
  return at;
}

namespace {

// True if any of the coefficients p[i] is non-zero: a term group whose coefficients are all zero contributes
// exactly nothing, so its cosine need not be evaluated (many sets leave whole groups unset).
template <std::size_t N>
bool any_nonzero(const std::array<double, N>& p, std::initializer_list<int> indices) {
  for (const int i : indices)
    if (p[i] != 0) return true;
  return false;
}

// Nonlinear response to one 3-hourly ap (Hedin 1987, eq. A24d): linear in (ap − 4) with a saturating correction.
double ap_response(double ap, double p25, double p26) {
  const double k = std::abs(p25);
  return ap - 4.0 + (p26 - 1.0) * (ap - 4.0 + (std::exp(-k * (ap - 4.0)) - 1.0) / k);
}

// The 3-hourly history as an exponentially decaying weighted mean of the responses, with weight ex per 3 hours:
// the last four 3-h values singly, then the two 24-h means as blocks of eight (eq. A24a, normalised by A24c).
double ap_history_activity(const std::array<double, 7>& ap, double ex, double p25, double p26) {
  auto g = [&](int i) { return ap_response(ap[i], p25, p26); };
  const double ex2 = ex * ex, ex3 = ex2 * ex, ex4 = ex2 * ex2, ex8 = ex4 * ex4, ex12 = ex8 * ex4;
  const double ex19 = ex12 * ex4 * ex3;
  const double block = (1.0 - ex8) / (1.0 - ex);  // Σ ex^j, j = 0..7
  const double weights = 1.0 + (1.0 - ex19) / (1.0 - ex) * std::sqrt(ex);
  return (g(1) + (g(2) * ex + g(3) * ex2 + g(4) * ex3 + (g(5) * ex4 + g(6) * ex12) * block)) / weights;
}

using Terms = std::array<double, 14>;  // the term groups, t[i] weighted by switch i + 1

// The time-independent, annual and semiannual terms (t[1]..t[5]) without their F10.7 factors (ThermosphereParts).
void seasonal_parts(const Coefficients::Row150& p, const Situation& at, const SeasonCosines& cs,
                    ThermosphereParts& parts) {
  const auto& plg = at.legendre;
  // The zonal mean latitude structure, t[1] = (zonal + p14·P₂·dfa·swc₁) + zonal_tail.
  parts.zonal = p[1] * plg[0][2] + p[2] * plg[0][4] + p[22] * plg[0][6];
  parts.zonal_solar = p[14] * plg[0][2];
  parts.zonal_tail = p[26] * plg[0][1];
  parts.annual_sym = p[18] * cs.annual_sym;
  parts.semiannual_sym = (p[15] + p[16] * plg[0][2]) * cs.semi_sym;
  parts.annual = p[9] * plg[0][1] + p[10] * plg[0][3];  // t[4] = (solar_annual · annual) · cos(annual phase)
  parts.annual_cos = cs.annual_asym;
  parts.semiannual_asym = p[37] * plg[0][1] * cs.semi_asym;
}

// Tides in local time (t[6], t[7], t[13]) with their own seasonal (asymmetric annual) modulation, before the
// solar modulation multiplies them.
void tide_terms(const Coefficients::Row150& p, const Situation& at, const SwitchFactors& sw, double cos_annual_asym,
                ThermosphereParts& parts) {
  const auto& plg = at.legendre;
  const auto& swc = sw.cross;
  if (sw.main[7] != 0) {
    const double seasonal_c = p[11] * plg[1][2] * cos_annual_asym * swc[5];
    const double seasonal_s = p[12] * plg[1][2] * cos_annual_asym * swc[5];
    parts.diurnal = (p[3] * plg[1][1] + p[4] * plg[1][3] + p[27] * plg[1][5] + seasonal_c) * at.cos_lst[1] +
                    (p[6] * plg[1][1] + p[7] * plg[1][3] + p[28] * plg[1][5] + seasonal_s) * at.sin_lst[1];
  }
  if (sw.main[8] != 0) {
    const double seasonal_c = (p[23] * plg[2][3] + p[35] * plg[2][5]) * cos_annual_asym * swc[5];
    const double seasonal_s = (p[33] * plg[2][3] + p[36] * plg[2][5]) * cos_annual_asym * swc[5];
    parts.semidiurnal = (p[5] * plg[2][2] + p[41] * plg[2][4] + seasonal_c) * at.cos_lst[2] +
                        (p[8] * plg[2][2] + p[42] * plg[2][4] + seasonal_s) * at.sin_lst[2];
  }
  if (sw.main[14] != 0) {
    parts.terdiurnal =
        (p[39] * plg[3][3] + (p[93] * plg[3][4] + p[46] * plg[3][6]) * cos_annual_asym * swc[5]) * at.sin_lst[3] +
        (p[40] * plg[3][3] + (p[94] * plg[3][4] + p[48] * plg[3][6]) * cos_annual_asym * swc[5]) * at.cos_lst[3];
  }
}

// Geomagnetic activity (t[8]): from the 3-hourly history (switch 9 = −1) or the daily Ap; sets `activity`.
void geomagnetic_term(const Coefficients::Row150& p, const Situation& at, const SwitchFactors& sw,
                      const SetPhases& ph, ApActivity& activity, double& term) {
  const auto& plg = at.legendre;
  const auto& swc = sw.cross;
  const double cos_annual_asym = ph.season.annual_asym;
  if (sw.main[9] == -1) {
    if (p[51] != 0) {
      // Decay per 3 hours of the history's weight, faster at high latitude.
      double ex = std::exp(-10800.0 * std::abs(p[51]) / (1.0 + p[138] * (45.0 - std::abs(at.latitude_deg))));
      if (ex > 0.99999) ex = 0.99999;
      const double p25 = p[24] < 1.0e-4 ? 1.0e-4 : p[24];  // the reference floors this rate (no division by 0)
      activity.history = ap_history_activity(*at.ap_history, ex, p25, p[25]);
      term = activity.history *
             (p[50] + p[96] * plg[0][2] + p[54] * plg[0][4] +
              (p[125] * plg[0][1] + p[126] * plg[0][3] + p[127] * plg[0][5]) * cos_annual_asym * swc[5] +
              (any_nonzero(p, {128, 129, 130})
                   ? (p[128] * plg[1][1] + p[129] * plg[1][3] + p[130] * plg[1][5]) * swc[7] * ph.place.local_time
                   : 0.0));
    }
  } else {
    activity.daily = ph.daily_activity;
    if (sw.main[9] != 0) {
      term = activity.daily *
             (p[32] + p[45] * plg[0][2] + p[34] * plg[0][4] +
              (p[100] * plg[0][1] + p[101] * plg[0][3] + p[102] * plg[0][5]) * cos_annual_asym * swc[5] +
              (any_nonzero(p, {121, 122, 123})
                   ? (p[121] * plg[1][1] + p[122] * plg[1][3] + p[123] * plg[1][5]) * swc[7] * ph.place.local_time
                   : 0.0));
    }
  }
}

// The mixed geomagnetic/longitude/UT terms (t[12]).
double mixed_activity_term(const Coefficients::Row150& p, const Situation& at, const SwitchFactors& sw,
                           const SetPhases& ph, const ApActivity& activity) {
  const auto& plg = at.legendre;
  const auto& swc = sw.cross;
  const double cos_annual_asym = ph.season.annual_asym;
  const PlaceCosines& pc = ph.place;
  double term = 0;
  if (sw.main[9] == -1) {
    if (p[51] != 0) {
      const double a = activity.history;
      term = a * swc[11] * (1.0 + p[132] * plg[0][1]) *
                 ((p[52] * plg[1][2] + p[98] * plg[1][4] + p[67] * plg[1][6]) * pc.longitude) +
             a * swc[11] * swc[5] * (p[133] * plg[1][1] + p[134] * plg[1][3] + p[135] * plg[1][5]) *
                 cos_annual_asym * pc.longitude_annual +
             a * swc[12] * (p[55] * plg[0][1] + p[56] * plg[0][3] + p[57] * plg[0][5]) * pc.ut_activity;
    }
  } else {
    const double a = activity.daily;
    if (any_nonzero(p, {60, 61, 62}))
      term += a * swc[11] * (1.0 + p[120] * plg[0][1]) *
              ((p[60] * plg[1][2] + p[61] * plg[1][4] + p[62] * plg[1][6]) * pc.longitude);
    if (any_nonzero(p, {115, 116, 117}))
      term += a * swc[11] * swc[5] * (p[115] * plg[1][1] + p[116] * plg[1][3] + p[117] * plg[1][5]) *
              cos_annual_asym * pc.longitude_annual;
    if (any_nonzero(p, {83, 84, 85}))
      term += a * swc[12] * (p[83] * plg[0][1] + p[84] * plg[0][3] + p[85] * plg[0][5]) * pc.ut_activity;
  }
  return term;
}

// Longitude and UT terms (t[10]..t[12]; switch 10 gates them all), before their F10.7 factors.
void longitude_ut_terms(const Coefficients::Row150& p, const Situation& at, const SwitchFactors& sw,
                        const SetPhases& ph, const ApActivity& activity, ThermosphereParts& parts) {
  const auto& plg = at.legendre;
  const auto& swc = sw.cross;
  const double cos_annual_asym = ph.season.annual_asym;
  if (sw.main[10] == 0) return;
  if (sw.main[11] != 0) {
    parts.longitude = (p[64] * plg[1][2] + p[65] * plg[1][4] + p[66] * plg[1][6] + p[103] * plg[1][1] +
                       p[104] * plg[1][3] + p[105] * plg[1][5] +
                       swc[5] * (p[109] * plg[1][1] + p[110] * plg[1][3] + p[111] * plg[1][5]) * cos_annual_asym) *
                          at.cos_lon +
                      (p[90] * plg[1][2] + p[91] * plg[1][4] + p[92] * plg[1][6] + p[106] * plg[1][1] +
                       p[107] * plg[1][3] + p[108] * plg[1][5] +
                       swc[5] * (p[112] * plg[1][1] + p[113] * plg[1][3] + p[114] * plg[1][5]) * cos_annual_asym) *
                          at.sin_lon;
  }
  if (sw.main[12] != 0 && any_nonzero(p, {68, 69, 70})) {
    parts.has_ut = true;
    parts.ut_latitude = 1.0 + p[95] * plg[0][1];
    parts.ut_seasonal = 1.0 + p[119] * plg[0][1] * swc[5] * cos_annual_asym;
    parts.ut = (p[68] * plg[0][1] + p[69] * plg[0][3] + p[70] * plg[0][5]) * ph.place.ut;
  }
  if (sw.main[12] != 0 && any_nonzero(p, {76, 77, 78})) {
    parts.has_ut_longitude = true;
    parts.ut_longitude = swc[11] * (p[76] * plg[2][3] + p[77] * plg[2][5] + p[78] * plg[2][7]) * ph.place.ut_longitude;
  }
  if (sw.main[13] != 0) parts.mixed_activity = mixed_activity_term(p, at, sw, ph, activity);
}

}  // namespace

SeasonCosines thermosphere_season(const Coefficients::Row150& p, double doy) {
  SeasonCosines cs;
  cs.annual_asym = std::cos(kDayAngle * (doy - p[13]));
  cs.annual_sym = p[18] != 0 ? std::cos(kDayAngle * (doy - p[31])) : 0.0;
  cs.semi_sym = any_nonzero(p, {15, 16}) ? std::cos(2.0 * kDayAngle * (doy - p[17])) : 0.0;
  cs.semi_asym = p[37] != 0 ? std::cos(2.0 * kDayAngle * (doy - p[38])) : 0.0;
  return cs;
}

PlaceCosines thermosphere_place(const Coefficients::Row150& p, const Situation& at, bool history) {
  PlaceCosines pc;
  // The cosines are evaluated only where their coefficients are not all zero (as the reference's terms are).
  if (history) {
    if (any_nonzero(p, {128, 129, 130})) pc.local_time = std::cos(kHourAngle * (at.lst_h - p[131]));
    pc.longitude = std::cos(kDegree * (at.longitude_deg - p[97]));
    pc.longitude_annual = std::cos(kDegree * (at.longitude_deg - p[136]));
    pc.ut_activity = std::cos(kSecondAngle * (at.ut_s - p[58]));
  } else {
    if (any_nonzero(p, {121, 122, 123})) pc.local_time = std::cos(kHourAngle * (at.lst_h - p[124]));
    if (any_nonzero(p, {60, 61, 62})) pc.longitude = std::cos(kDegree * (at.longitude_deg - p[63]));
    if (any_nonzero(p, {115, 116, 117})) pc.longitude_annual = std::cos(kDegree * (at.longitude_deg - p[118]));
    if (any_nonzero(p, {83, 84, 85})) pc.ut_activity = std::cos(kSecondAngle * (at.ut_s - p[75]));
  }
  if (any_nonzero(p, {68, 69, 70})) pc.ut = std::cos(kSecondAngle * (at.ut_s - p[71]));
  if (any_nonzero(p, {76, 77, 78}))
    pc.ut_longitude = std::cos(kSecondAngle * (at.ut_s - p[79]) + 2.0 * kDegree * at.longitude_deg);
  return pc;
}

double daily_ap_activity(const Coefficients::Row150& p, double ap_daily) {
  const double apd = ap_daily - 4.0;
  const double rate = p[43] < 0 ? 1.0e-5 : p[43];
  return apd + (p[44] - 1.0) * (apd + (std::exp(-rate * apd) - 1.0) / rate);
}

ThermosphereParts thermosphere_parts(const Coefficients::Row150& p, const Situation& at, const SwitchFactors& sw,
                                     const SetPhases& phases, ApActivity& activity) {
  ThermosphereParts parts;
  seasonal_parts(p, at, phases.season, parts);
  tide_terms(p, at, sw, phases.season.annual_asym, parts);
  geomagnetic_term(p, at, sw, phases, activity, parts.geomagnetic);
  longitude_ut_terms(p, at, sw, phases, activity, parts);
  return parts;
}

double thermosphere_expansion(const Coefficients::Row150& p, const Situation& at, const SwitchFactors& sw,
                              const SetPhases& phases, ApActivity& activity) {
  return thermosphere_expansion(p, thermosphere_parts(p, at, sw, phases, activity), sw, at.f107_minus_mean,
                                at.mean_minus_150);
}

SeasonCosines lower_atmosphere_season(const Coefficients::Row100& p, double doy) {
  SeasonCosines cs;
  cs.annual_asym = std::cos(kDayAngle * (doy - p[13]));
  if (any_nonzero(p, {18, 47, 29})) cs.annual_sym = std::cos(kDayAngle * (doy - p[31]));
  if (any_nonzero(p, {15, 16, 30})) cs.semi_sym = std::cos(2.0 * kDayAngle * (doy - p[17]));
  if (p[37] != 0) cs.semi_asym = std::cos(2.0 * kDayAngle * (doy - p[38]));
  // The longitude terms' seasonal modulation: (amplitude, frequency, phase) of each of the four.
  constexpr int kAmplitude[4] = {80, 85, 83, 87}, kPhase[4] = {81, 86, 84, 88};
  constexpr double kFrequency[4] = {1, 2, 1, 2};
  for (int k = 0; k < 4; ++k)
    if (p[kAmplitude[k]] != 0)
      cs.longitude_seasonal[k] = std::cos(kFrequency[k] * kDayAngle * (doy - p[kPhase[k]]));
  return cs;
}

LowerParts lower_atmosphere_parts(const Coefficients::Row100& p, const Situation& at, const SwitchFactors& sw,
                                  const SeasonCosines& cs, const ApActivity& activity) {
  const auto& plg = at.legendre;
  const auto& swc = sw.cross;
  LowerParts parts;
  auto& t = parts.t;
  const double cos_annual_asym = cs.annual_asym;

  t[1] = p[1] * plg[0][2] + p[2] * plg[0][4] + p[22] * plg[0][6] + p[26] * plg[0][1] + p[14] * plg[0][3] +
         p[59] * plg[0][5];
  if (any_nonzero(p, {18, 47, 29})) t[2] = (p[18] + p[47] * plg[0][2] + p[29] * plg[0][4]) * cs.annual_sym;
  if (any_nonzero(p, {15, 16, 30})) t[3] = (p[15] + p[16] * plg[0][2] + p[30] * plg[0][4]) * cs.semi_sym;
  t[4] = (p[9] * plg[0][1] + p[10] * plg[0][3] + p[20] * plg[0][5]) * cos_annual_asym;
  if (p[37] != 0) t[5] = p[37] * plg[0][1] * cs.semi_asym;

  if (sw.main[7] != 0) {
    const double seasonal_c = p[11] * plg[1][2] * cos_annual_asym * swc[5];
    const double seasonal_s = p[12] * plg[1][2] * cos_annual_asym * swc[5];
    t[6] = (p[3] * plg[1][1] + p[4] * plg[1][3] + seasonal_c) * at.cos_lst[1] +
           (p[6] * plg[1][1] + p[7] * plg[1][3] + seasonal_s) * at.sin_lst[1];
  }
  if (sw.main[8] != 0) {
    const double seasonal_c = (p[23] * plg[2][3] + p[35] * plg[2][5]) * cos_annual_asym * swc[5];
    const double seasonal_s = (p[33] * plg[2][3] + p[36] * plg[2][5]) * cos_annual_asym * swc[5];
    t[7] = (p[5] * plg[2][2] + p[41] * plg[2][4] + seasonal_c) * at.cos_lst[2] +
           (p[8] * plg[2][2] + p[42] * plg[2][4] + seasonal_s) * at.sin_lst[2];
  }
  if (sw.main[14] != 0) t[13] = p[39] * plg[3][3] * at.sin_lst[3] + p[40] * plg[3][3] * at.cos_lst[3];

  if (sw.main[9] == 1) t[8] = activity.daily * (p[32] + p[45] * plg[0][2] * swc[2]);
  if (sw.main[9] == -1) t[8] = p[50] * activity.history + p[96] * plg[0][2] * activity.history * swc[2];

  if (sw.main[10] != 0 && sw.main[11] != 0 && any_nonzero(p, {64, 65, 66, 74, 75, 76, 90, 91, 92, 77, 78, 79})) {
    auto seasonal_term = [&](int amplitude, int k, double gate) {
      return p[amplitude] != 0 ? p[amplitude] * gate * cs.longitude_seasonal[k] : 0.0;
    };
    const double seasonal = 1.0 + plg[0][1] * (seasonal_term(80, 0, swc[5]) + seasonal_term(85, 1, swc[6])) +
                            seasonal_term(83, 2, swc[3]) + seasonal_term(87, 3, swc[4]);
    t[10] = seasonal * ((p[64] * plg[1][2] + p[65] * plg[1][4] + p[66] * plg[1][6] + p[74] * plg[1][1] +
                         p[75] * plg[1][3] + p[76] * plg[1][5]) *
                            at.cos_lon +
                        (p[90] * plg[1][2] + p[91] * plg[1][4] + p[92] * plg[1][6] + p[77] * plg[1][1] +
                         p[78] * plg[1][3] + p[79] * plg[1][5]) *
                            at.sin_lon);
  }
  return parts;
}

namespace {

inline double combine_lower(const LowerParts& parts, double t0, const std::array<double, 14>& weight) {
  std::array<double, 14> t = parts.t;
  t[0] = t0;
  double g = 0;
  for (int i = 0; i < 14; ++i) g += weight[i] * t[i];
  return g;
}

std::array<double, 14> switch_weights(const SwitchFactors& sw) {
  std::array<double, 14> w;
  for (int i = 0; i < 14; ++i) w[i] = std::abs(sw.main[i + 1]);
  return w;
}

}  // namespace

double lower_atmosphere_expansion(const Coefficients::Row100& p, const LowerParts& parts, const SwitchFactors& sw,
                                  double mean_minus_150) {
  return combine_lower(parts, p[21] * mean_minus_150, switch_weights(sw));  // t[0], the only F10.7 term
}

void lower_atmosphere_expansions(const Coefficients::Row100& p, const LowerParts* parts, std::size_t n,
                                 const SwitchFactors& sw, double mean_minus_150, double* __restrict g) {
  const std::array<double, 14> weight = switch_weights(sw);
  const double t0 = p[21] * mean_minus_150;
  for (std::size_t i = 0; i < n; ++i) g[i] = combine_lower(parts[i], t0, weight);
}

double lower_atmosphere_expansion(const Coefficients::Row100& p, const Situation& at, const SwitchFactors& sw,
                                  const SeasonCosines& cs, const ApActivity& activity) {
  return lower_atmosphere_expansion(p, lower_atmosphere_parts(p, at, sw, cs, activity), sw, at.mean_minus_150);
}

}  // namespace dtes::lifetime::nrlmsise00::detail
