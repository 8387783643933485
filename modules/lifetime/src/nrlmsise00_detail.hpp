#pragma once
// Internal pieces of NRLMSISE-00 shared by the nrlmsise00_*.cpp sources (not a public header).
//
// Units inside the model are the reference release's: km, K, cm⁻³, g/cm³, gravity in cm/s²; evaluate() converts
// to SI at the end. The angular constants below are the rounded values the model was fitted and checked with;
// the published check values are reproduced only with these, not with exact π/180 etc.
#include <array>
#include <cstddef>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "dtes/lifetime/nrlmsise00.hpp"

namespace dtes::lifetime::nrlmsise00::detail {

// The coefficient file's text, embedded by modules/lifetime/nrlmsise00.cmake, and its name for messages.
extern const std::string_view kShippedCoefficientsText;
extern const std::string_view kShippedCoefficientsName;

inline constexpr double kDegree = 1.74533e-2;        // rad per degree
inline constexpr double kDayAngle = 1.72142e-2;      // rad per day of a 365-day year
inline constexpr double kHourAngle = 0.2618;         // rad per hour of local time
inline constexpr double kSecondAngle = 7.2722e-5;    // rad per second of UT
inline constexpr double kGasConstant = 831.4;        // R such that the scale height R·T/(g·m) is in km (g in cm/s²)
inline constexpr double kAtomicMassGram = 1.66e-24;  // the model's mass unit for the total mass density

// Switches turned into the multipliers the expansions use: `main` is 1 only for a switch set to 1 (main effect),
// `cross` is 1 for 1 or 2 (cross terms). Switch 9 keeps its value (−1, 0, 1) in both.
struct SwitchFactors {
  std::array<double, 24> main{};
  std::array<double, 24> cross{};
};
SwitchFactors switch_factors(const Switches& switches);

// Everything about where and when that the G(L) expansions need and that does not depend on the coefficient set,
// computed once per evaluation.
struct Situation {
  double day_of_year = 0, ut_s = 0, latitude_deg = 0, longitude_deg = 0, lst_h = 0;
  double f107_minus_mean = 0;  // F10.7(previous day) − F10.7A: the short-term solar term
  double mean_minus_150 = 0;   // F10.7A − 150: the long-term solar term
  double ap_daily = 4;
  const std::array<double, 7>* ap_history = nullptr;  // set when switch 9 is −1
  // Associated Legendre functions of sin(latitude), legendre[m][n] = P_n^m (the reference's normalisation).
  std::array<std::array<double, 9>, 4> legendre{};
  std::array<double, 4> cos_lst{}, sin_lst{};  // cos(k·h·LST), sin(k·h·LST) for k = 1, 2, 3
  double cos_lon = 0, sin_lon = 0;
};
Situation make_situation(const Inputs& in, double lst_h, const std::array<double, 7>* ap_history);

// The geomagnetic-activity function of the most recent thermospheric expansion: `daily` from the daily Ap,
// `history` from the 3-hourly history. The lower-atmosphere expansion (glob7s) has no ap parameters of its own and
// uses the last computed value, as in the reference; globe7 updates it.
struct ApActivity {
  double daily = 0;
  double history = 0;
};

// The expansions' parts by what they depend on (issue #24). Every cosine of G(L) depends on the day of year alone
// (the annual and semiannual phases) or on the place alone (local time, UT, longitude), and the daily-Ap response
// on the weather alone: an orbit average evaluates many places on one day with one weather, and the same places
// every day, so these are computed once per day, per place or per weather and shared. The combination that remains
// (expansion_*) evaluates the published formula's arithmetic in the reference's order, so a shared part gives the
// same bits as one computed on the spot.
struct SeasonCosines {
  double annual_asym = 0, annual_sym = 0, semi_sym = 0, semi_asym = 0;
  std::array<double, 4> longitude_seasonal{};  // lower atmosphere only: its longitude terms' seasonal modulation
};
struct PlaceCosines {
  double local_time = 0;  // the geomagnetic term's diurnal phase
  double ut = 0, ut_longitude = 0;
  double longitude = 0, longitude_annual = 0, ut_activity = 0;  // the mixed ap/UT/longitude terms
};
SeasonCosines thermosphere_season(const Coefficients::Row150& p, double day_of_year);
SeasonCosines lower_atmosphere_season(const Coefficients::Row100& p, double day_of_year);
// `history`: the phases of the 3-hourly-ap terms (switch 9 = −1), else the daily-Ap terms'.
PlaceCosines thermosphere_place(const Coefficients::Row150& p, const Situation& at, bool history);
// The nonlinear response to the daily Ap (Hedin 1987, eq. A24e), which the thermosphere's expansions leave in
// ApActivity::daily.
double daily_ap_activity(const Coefficients::Row150& p, double ap_daily);

// The coefficient sets in a fixed order, so the shared parts can be tabulated: the thermosphere's pt, ps, pd[0..8]
// and the lower atmosphere's ptl[0..3], pma[0..9].
inline constexpr int kThermosphereSets = 11, kLowerSets = 14;
inline constexpr int kSetPt = 0, kSetPs = 1, kSetPd0 = 2, kSetPtl0 = 0, kSetPma0 = 4;
const Coefficients::Row150& thermosphere_set(const Coefficients& c, int k);
const Coefficients::Row100& lower_set(const Coefficients& c, int k);

// A day's seasonal cosines of every set (the middle-atmosphere sets pma[0..7] only when asked: they serve
// altitudes below 72.5 km).
struct DayPhases {
  std::array<SeasonCosines, kThermosphereSets> thermosphere{};
  std::array<SeasonCosines, kLowerSets> lower{};
};
DayPhases day_phases(const Coefficients& c, double day_of_year, bool middle_atmosphere);
// A place's cosines of every thermosphere set.
std::array<PlaceCosines, kThermosphereSets> place_phases(const Coefficients& c, const Situation& at, bool history);
// One weather's daily-Ap responses of every thermosphere set.
std::array<double, kThermosphereSets> weather_phases(const Coefficients& c, double ap_daily);

// Everything shared that one expansion of set k needs.
struct SetPhases {
  const SeasonCosines& season;
  const PlaceCosines& place;
  double daily_activity;
};

// G(L) of the thermosphere (the reference's GLOBE7): the relative variation given by one 150-coefficient set.
double thermosphere_expansion(const Coefficients::Row150& p, const Situation& at, const SwitchFactors& sw,
                              const SetPhases& phases, ApActivity& activity);
// G(L) of the lower atmosphere (GLOB7S): one 100-coefficient set, no longitude/UT cross terms of its own.
double lower_atmosphere_expansion(const Coefficients::Row100& p, const Situation& at, const SwitchFactors& sw,
                                  const SeasonCosines& season, const ApActivity& activity);

// The expansions split by what depends on the solar activity (issue #24): F10.7 enters G(L) only through a few
// factors (the solar term t[0], the solar modulation of the annual term and of the tides, the F10.7 factors of the
// zonal, longitude and UT terms); everything else depends on the place, the day and the daily Ap alone. The parts
// hold each term before its F10.7 factor enters, exactly as the expansion computes it (the same operations in the
// same order), so part + F10.7 gives the same bits as the whole expansion — and the parts computed once serve
// every solar-cycle case on that day and orbit.
struct ThermosphereParts {
  double annual_sym = 0, semiannual_sym = 0, semiannual_asym = 0;  // t[2], t[3], t[5]: free of F10.7
  double geomagnetic = 0, mixed_activity = 0;                       // t[8], t[12]: free of F10.7
  double zonal = 0, zonal_solar = 0, zonal_tail = 0;  // t[1] = zonal + zonal_solar·dfa·swc₁ + zonal_tail
  double annual = 0, annual_cos = 0;                    // t[4] = solar_annual · annual · annual_cos
  double diurnal = 0, semidiurnal = 0, terdiurnal = 0;  // t[6], t[7], t[13] = solar_tides · each
  double longitude = 0;                                 // t[10] = (1 + p80·dfa·swc₁) · longitude
  bool has_ut = false, has_ut_longitude = false;
  double ut_latitude = 0, ut_seasonal = 0, ut = 0;  // t[11] = ut_latitude · (1 + p81·dfa·swc₁) · ut_seasonal · ut
  double ut_longitude = 0;                          //     + ut_longitude · (1 + p137·dfa·swc₁)
};
struct LowerParts {
  std::array<double, 14> t{};  // every term but the solar t[0] = p21·dfa
};
// The parts, with the same effect on `activity` as the whole expansion.
ThermosphereParts thermosphere_parts(const Coefficients::Row150& p, const Situation& at, const SwitchFactors& sw,
                                     const SetPhases& phases, ApActivity& activity);
LowerParts lower_atmosphere_parts(const Coefficients::Row100& p, const Situation& at, const SwitchFactors& sw,
                                  const SeasonCosines& season, const ApActivity& activity);
// G(L) from the parts and the F10.7 departures (Situation::f107_minus_mean, mean_minus_150).
double thermosphere_expansion(const Coefficients::Row150& p, const ThermosphereParts& parts, const SwitchFactors& sw,
                              double f107_minus_mean, double mean_minus_150);
double lower_atmosphere_expansion(const Coefficients::Row100& p, const LowerParts& parts, const SwitchFactors& sw,
                                  double mean_minus_150);
// The same for n columns with one weather (g[i] from parts[i]): a loop over the columns, each column's arithmetic
// in the same order (so the same bits), that the compiler keeps in flight together (or vectorises).
void lower_atmosphere_expansions(const Coefficients::Row100& p, const LowerParts* parts, std::size_t n,
                                 const SwitchFactors& sw, double mean_minus_150, double* g);
// One thermosphere set's parts of n columns field by field (structure of arrays; the orbit batch's, issue #24): the
// combination with F10.7 is then one pass over the columns that vectorises. Fewer bytes to stream per time node
// (the batch's cost is reading the parts): a field that is ±0 in every column (the set's coefficients of that term
// are zero: 2 to 14 of the 18 fields, by set) is not stored and its term not added — exact (the bits of the whole
// expansion, nrlmsise00_expansion_columns.cpp says why) when p30 (the set's constant term, the sum's first addend)
// is not −0 and every part is finite, which the constructor checks (else every field is kept); a field with one
// value in every column (one that depends on the day alone) is kept as that value; and a field equal to the bit to
// `like`'s (the same set at the same places on another day: the fields that depend on the place alone) is shared
// with it, not stored again.
class ThermospherePartsColumns {
 public:
  enum Field {
    kZonal, kZonalSolar, kZonalTail, kAnnualSym, kSemiannualSym, kAnnual, kAnnualCos, kSemiannualAsym, kDiurnal,
    kSemidiurnal, kGeomagnetic, kLongitude, kUtLatitude, kUtSeasonal, kUt, kUtLongitude, kMixedActivity,
    kTerdiurnal, kFields
  };
  // ThermosphereParts' member of each Field, in Field order.
  static constexpr double ThermosphereParts::*kMember[kFields] = {
      &ThermosphereParts::zonal,        &ThermosphereParts::zonal_solar,     &ThermosphereParts::zonal_tail,
      &ThermosphereParts::annual_sym,   &ThermosphereParts::semiannual_sym,  &ThermosphereParts::annual,
      &ThermosphereParts::annual_cos,   &ThermosphereParts::semiannual_asym, &ThermosphereParts::diurnal,
      &ThermosphereParts::semidiurnal,  &ThermosphereParts::geomagnetic,     &ThermosphereParts::longitude,
      &ThermosphereParts::ut_latitude,  &ThermosphereParts::ut_seasonal,     &ThermosphereParts::ut,
      &ThermosphereParts::ut_longitude, &ThermosphereParts::mixed_activity,  &ThermosphereParts::terdiurnal};
  ThermospherePartsColumns() = default;
  // parts[0..n) of set p (its p[30]); std::logic_error if their UT flags differ (they depend on the set alone).
  ThermospherePartsColumns(const ThermosphereParts* parts, std::size_t n, double p30,
                           const ThermospherePartsColumns* like = nullptr);
  std::size_t size() const { return n_; }
  bool exact_skips() const { return exact_skips_; }
  // Field f of every column; nullptr where it is not stored: ±0 in every column (dropped), or uniform.
  const double* field(Field f) const { return field_[f]; }
  bool uniform(Field f) const { return uniform_[f]; }  // one value in every column: uniform_value(f)
  double uniform_value(Field f) const { return uniform_value_[f]; }
  ThermosphereParts column(std::size_t i) const;  // column i (a dropped field as +0)
  bool has_ut = false, has_ut_longitude = false;

 private:
  std::size_t n_ = 0;
  bool exact_skips_ = false;
  std::array<const double*, kFields> field_{};
  std::array<bool, kFields> uniform_{};
  std::array<double, kFields> uniform_value_{};
  std::shared_ptr<const std::vector<double>> values_;               // the fields stored here
  std::vector<std::shared_ptr<const std::vector<double>>> shared_;  // `like`'s, holding the fields shared with it
};
void thermosphere_expansions(const Coefficients::Row150& p, const ThermospherePartsColumns& parts,
                             const SwitchFactors& sw, double f107_minus_mean, double mean_minus_150, double* g);

// Gravity at the surface and the effective Earth radius that makes g(z) = g_s / (1 + z/R)² fit the latitude
// (the reference's GLATF).
struct Gravity {
  double surface_cm_s2 = 0;
  double radius_km = 0;
};
Gravity gravity_at_latitude(double latitude_deg);
// Geopotential height of z above zl [km].
inline double geopotential_km(const Gravity& g, double z, double zl) {
  return (z - zl) * (g.radius_km + zl) / (g.radius_km + z);
}
inline double gravity_cm_s2(const Gravity& g, double z) {
  const double r = 1.0 + z / g.radius_km;
  return g.surface_cm_s2 / (r * r);
}
inline double scale_height_km(const Gravity& g, double z, double mass_amu, double temperature_K) {
  return kGasConstant * temperature_K / (gravity_cm_s2(g, z) * mass_amu);
}

// Temperature through up to five nodes, top node first (descending altitude): a cubic spline of 1/T in
// geopotential height normalised to [0, 1] over the nodes, with the end gradients dT/dz given. It also gives the
// hydrostatic exponent ∫ m g / (R T) dz from the top node down to z.
class NodeProfile {
 public:
  NodeProfile() = default;
  NodeProfile(const Gravity& g, const double* altitude_km, const double* temperature_K, int nodes,
              double top_gradient_K_km, double bottom_gradient_K_km);
  struct Point {
    double temperature_K;
    double exponent_per_amu;  // multiply by the mass [amu] for the hydrostatic exponent
  };
  // z is normally within the nodes; outside, the end cubic is extrapolated (as the reference does).
  Point at(double z_km) const;
  double top_temperature_K() const { return 1.0 / inverse_t_[0]; }

 private:
  int n_ = 0;
  double top_km_ = 0, span_ = 0, gravity_factor_ = 0;  // span_ = geopotential(bottom) − geopotential(top) < 0
  Gravity g_{};
  std::array<double, 5> x_{}, inverse_t_{}, second_{};
};

// The thermosphere's temperature and diffusive-equilibrium density for one set of Bates parameters: above the
// junction za, T(z) = T∞ − (T∞ − Tlb)·exp(−s·ζ(z, zlb)) (Bates-Walker); below it, the node spline joined to the
// Bates profile in value and gradient at za, down to 72.5 km (the reference's DENSU).
class ThermosphereProfile {
 public:
  // node_altitude_km[0] is za; node_temperature_K[0] is ignored (the Bates temperature at za is used).
  // with_spline false: only altitudes at or above za will be asked for, and the spline below za (a third of an
  // evaluation's cost above the turbopause) is not built; asking below za is then a logic_error.
  ThermosphereProfile(const Gravity& g, double t_inf, double t_lb, double z_lb, double s,
                      const std::array<double, 5>& node_altitude_km, const std::array<double, 5>& node_temperature_K,
                      double bottom_gradient_K_km, bool with_spline = true);
  // What every species' density at one altitude shares: computed once per altitude, then used for each species.
  struct Level {
    double z_km, temperature_K;
    double zeta;              // ζ(max(z, za), zlb)
    double log_tlb_over_t;    // ln(Tlb / T_Bates(max(z, za)))
    double log_ta_over_t;     // below za: ln(T(za) / T(z))
    double exponent_per_amu;  // below za: the spline's hydrostatic exponent per amu from za down to z
  };
  Level level(double z_km) const;
  double temperature_K(double z_km) const { return level(z_km).temperature_K; }
  // Density at z of a species of mass m [amu] (m may be a mass difference for the mixing calculation) with
  // thermal-diffusion coefficient alpha, given its density at zlb.
  double density(const Level& at, double density_at_lb, double mass_amu, double alpha) const;
  double density(double z_km, double density_at_lb, double mass_amu, double alpha) const {
    return density(level(z_km), density_at_lb, mass_amu, alpha);
  }

 private:
  Gravity g_;
  double t_inf_, t_lb_, z_lb_, s_, z_a_, t_a_, zeta_a_, log_tlb_over_ta_, g_lb_;
  double bottom_km_;
  bool with_spline_;
  NodeProfile lower_;
};

// Blending of the diffusive and fully mixed densities across the turbopause (DNET): scale length zhm, mean mass
// xmm, species mass xm.
double turbopause_blend(double diffusive, double mixed, double zhm, double xmm, double xm);
// Chemistry/dissociation correction factors (CCOR, CCOR2): exp(r / (1 + e^((z − zh)/h))), and the two-scale form.
double chemistry_correction(double z, double r, double h, double zh);
double chemistry_correction2(double z, double r, double h1, double zh, double h2);
// CCOR2's part that depends on the altitude alone (not on r): the transition's arguments and e^e1 + e^e2.
struct ChemistryTransition {
  double e1 = 0, e2 = 0, sum = 0;
};
ChemistryTransition chemistry_transition(double z, double h1, double zh, double h2);
double chemistry_correction2(const ChemistryTransition& t, double r);

// The thermosphere above 72.5 km (GTS7), in the reference's units. `d` is ordered He, O, N₂, O₂, Ar, mass, H, N,
// anomalous O (cm⁻³, mass in g/cm³, without anomalous O).
struct Thermosphere {
  std::array<double, 9> d{};
  double exospheric_temperature_K = 0, temperature_K = 0;
  double mixed_n2_cm3 = 0;  // fully mixed N₂ density at the altitude, up to 160 km (the lower atmosphere's anchor)
  double bottom_node_temperature_K = 0, bottom_node_gradient_K_km = 0;  // at 72.5 km, where the mesosphere joins
};
// The altitude-independent part of the thermosphere: every expansion G(L) (they depend on time, place and weather
// only), computed once per horizontal point; `need` says which variations to evaluate (an altitude's regime: T∞
// above za, the gradient above 72.5 km, the lower-thermosphere nodes below 300 km), the rest keep their means.
struct DriverNeeds {
  bool t_inf = true, gradient = true, lower_nodes = true;
};
struct ThermosphereDrivers {
  double t_inf_mean = 0, t_inf_varied = 0, gradient_mean = 0, gradient_varied = 0, t_lb = 0;
  std::array<double, 5> node_t_mean{}, node_t_varied{};
  double bottom_gradient_mean = 0, bottom_gradient_varied = 0;
  double turbopause = 0;
  std::array<double, 8> lower_boundary{};  // N₂, He, O, O₂, Ar, H, N, anomalous O at zlb
};
// The shared parts the drivers use: the day's, the place's and the weather's (see SeasonCosines).
struct Phases {
  const DayPhases& day;
  const std::array<PlaceCosines, kThermosphereSets>& place;
  const std::array<double, kThermosphereSets>& weather;
};
ThermosphereDrivers thermosphere_drivers(const Situation& at, const SwitchFactors& sw, const Coefficients& c,
                                         const Phases& phases, ApActivity& activity, const DriverNeeds& need);
// Every expansion's parts of one column (all of them: any altitude's regime can be served), in the order the drivers
// evaluate them (which the ap activity depends on), and the activity they leave (what the column keeps).
inline constexpr int kLowerNodeSets = 5;  // ptl[0..3] and pma[8]: the lower thermosphere's nodes and gradient
struct ColumnParts {
  std::array<ThermosphereParts, kThermosphereSets> thermosphere{};
  std::array<LowerParts, kLowerNodeSets> lower{};
  ApActivity activity;
};
ColumnParts column_parts(const Situation& at, const SwitchFactors& sw, const Coefficients& c, const Phases& phases);
// Every G(L) the drivers use, in ColumnParts' order.
struct Expansions {
  std::array<double, kThermosphereSets> thermosphere{};
  std::array<double, kLowerNodeSets> lower{};
};
Expansions expansions(const ColumnParts& parts, const Situation& at, const SwitchFactors& sw, const Coefficients& c);
// The drivers from the expansions: the same bits as thermosphere_drivers() with every variation needed.
ThermosphereDrivers thermosphere_drivers(const Expansions& g, const Situation& at, const SwitchFactors& sw,
                                         const Coefficients& c, const DayPhases& day);
// The vertical profile's parameters at one altitude (its regime: which drivers vary there, whether the spline below
// za is needed). Altitudes in one regime share them.
struct ThermosphereRegime {
  double t_inf = 0, gradient = 0, shape = 0, bottom_gradient = 0;
  std::array<double, 5> node_z{}, node_t{};
  bool spline = true, hot_spline = true;
  bool operator==(const ThermosphereRegime&) const = default;
};
ThermosphereRegime thermosphere_regime(double z_km, const ThermosphereDrivers& drivers, const Coefficients& c);
// Anomalous oxygen's isothermal profile at its own temperature.
inline double hot_oxygen_temperature_K(const Coefficients& c) { return c.pdm[7][9] * c.pdl[0][6]; }
// What of the thermosphere's vertical structure depends on the regime and not on the altitude: the Bates profiles
// (the thermosphere's and anomalous O's), N₂'s mixed density at its turbopause (b28) and each minor species' mixed
// density at its own turbopause with the log ratio of its mixing-ratio correction. A column builds these once per
// regime (nrlmsise00::Column); they are a third to a half of an evaluation's transcendental functions.
struct RegimeProfiles {
  ThermosphereRegime regime;
  ThermosphereProfile profile, hot;
  double b28 = 0;
  std::array<double, 6> anchor{};     // He, O, O₂, Ar, H, N
  std::array<double, 6> ratio_log{};  // ln(b28·pdm[row][1]·scale / anchor) (not for O, whose correction is solar)
};
// For altitudes z ≥ lowest_km of regime r: the anchors of the species mixed at lowest_km (mixing: switch 15).
RegimeProfiles regime_profiles(const ThermosphereRegime& r, const ThermosphereDrivers& drivers, const Coefficients& c,
                               const Gravity& g, double lowest_km, bool mixing);
// What of the thermosphere at one place and altitude depends on neither the day nor the weather (issue #24): O₂'s
// chemistry transition (at every altitude) and anomalous oxygen's removal factor below its reference altitude, a
// third of the exponentials above 450 km. An orbit average evaluates the same places at the same altitude nodes
// on every time node, so it computes these once per node (nrlmsise00::OrbitLevels).
struct AltitudeParts {
  ChemistryTransition o2;
  double hot_oxygen_removal = 0;  // exp(−zsht/zsho·(exp(−(z − zmho)/zsht) − 1))
  double zeta = 0;                // ζ(z, zlb): the Bates profile's geopotential height (the level's, at z ≥ za)
};
AltitudeParts altitude_parts(double altitude_km, const Coefficients& c, const Gravity& g);
// The thermosphere above the highest mixing top (kUpperRegimeBottomKm; above za and 300 km too) for many columns at
// once (the orbit batch, issue #24). There no species is blended or corrected for its mixing ratio and no spline is
// needed: each density is the Bates profile's closed form n_lb·exp((1 + α + γ)·ln(TLB/T) + min(−s·γ·ζ, ln 50)) with
// T = T∞ − (T∞ − TLB)·e^(−s·ζ), γ = m·g(zlb)/(s·R·T∞), O₂ times its CCOR2 departure, anomalous O isothermal at its own
// temperature times its removal factor. What depends on the column alone (T∞, TLB, s, each species' γ-factors and
// lower-boundary density) is computed once per column (UpperColumns), ζ once per place and altitude node
// (AltitudeParts), and the points' arithmetic runs as loops over the points (structure of arrays), each value with
// thermosphere()'s operations in its order: the same bits.
inline constexpr double kUpperRegimeBottomKm = 450.0;  // the regime holds for z > this
inline constexpr int kUpperSpecies = 7;                // ThermosphereDrivers::lower_boundary[0..6]: N₂ … N
struct UpperColumns {
  std::size_t n = 0;
  std::span<double> t_inf, t_span, t_lb, minus_s;  // T∞, T∞ − TLB, TLB, −s
  // Per species k (lower_boundary order): 1 + α + γ, −s·γ, and the density at zlb [cm⁻³]; anomalous O's likewise.
  std::array<std::span<double>, kUpperSpecies> power, decay, boundary;
  std::span<double> hot_decay, hot_boundary;
  std::vector<char> closed_form;  // false: T∞ = TLB (isothermal), left to thermosphere()
  double o2_ratio = 0;            // O₂'s CCOR2 amplitude (its solar factor: the weather's alone)
  // The arrays above are slices of one allocation (one per time node's batch, not 27): movable, not copyable.
  // (Not zeroed: set_upper_columns writes every entry.)
  explicit UpperColumns(std::size_t columns = 0)
      : n(columns), storage_(std::make_unique_for_overwrite<double[]>(kArrays * columns)) {
    std::size_t next = 0;
    auto slice = [&](std::span<double>& s) {
      s = std::span<double>(storage_.get() + next, columns);
      next += columns;
    };
    for (auto* v : {&t_inf, &t_span, &t_lb, &minus_s, &hot_decay, &hot_boundary}) slice(*v);
    for (int k = 0; k < kUpperSpecies; ++k)
      for (auto* v : {&power[k], &decay[k], &boundary[k]}) slice(*v);
    closed_form.resize(columns);
  }
  UpperColumns(const UpperColumns&) = delete;
  UpperColumns& operator=(const UpperColumns&) = delete;
  UpperColumns(UpperColumns&&) = default;  // (the move keeps the buffer: the slices stay valid)
  UpperColumns& operator=(UpperColumns&&) = default;

 private:
  static constexpr std::size_t kArrays = 6 + 3 * kUpperSpecies;
  std::unique_ptr<double[]> storage_;
};
// x[i] = e^x[i] for i < n, n a multiple of 4 (kUpperChunk's padding): a vectorised exponential (glibc's libmvec on
// x86-64: within 2 ulp of std::exp, not always its bits; nrlmsise00_vector_exp.cpp).
void exp_in_place(double* x, std::size_t n);
#if defined(__x86_64__)
// Whether this processor runs the batch loops' 4-lane copies: each is its 2-lane loop compiled again with
// target("avx2") — AVX2 without FMA, so every operation rounds as in the 2-lane build: the same bits — and chosen
// here at run time.
inline bool cpu_has_avx2() {
  static const bool avx2 = __builtin_cpu_supports("avx2");
  return avx2;
}
#endif
// Sets every column of `columns` from its thermosphere expansions (set k's G(L) of column i at g[k·n + i]) and its
// gravity at zlb [cm/s²]: the drivers an altitude above 450 km uses (T∞ and the gradient varied, TLB, the
// lower-boundary densities) with drivers()' arithmetic, the lower-boundary exponentials through exp_in_place
// (round-off: within 4 ulp of thermosphere_drivers()), then each species' profile constants with
// ThermosphereProfile's; `solar` as thermosphere()'s: 1 + s₁·pdl[0][23]·(F10.7A − 150). Loops over the columns.
void set_upper_columns(UpperColumns& columns, const double* g, const double* gravity_lb, const SwitchFactors& sw,
                       const Coefficients& c, double solar);
// The drag mass density [kg/m³] of points [first, first + count) of `columns`, point i at the altitude node whose
// parts are level[i] (each above kUpperRegimeBottomKm; the caller checks and falls back to thermosphere()).
void upper_drag_densities(const UpperColumns& columns, const AltitudeParts* level, std::size_t first,
                          std::size_t count, double* kg_m3);

// `shared`: a column's profiles for the regime of altitude_km, used if it is that regime (else built here);
// `level`: altitude_parts(altitude_km, c, g) if at hand (else computed here).
Thermosphere thermosphere(double altitude_km, const ThermosphereDrivers& drivers, const Situation& at,
                          const SwitchFactors& sw, const Coefficients& c, const Gravity& g,
                          const RegimeProfiles* shared = nullptr, const AltitudeParts* level = nullptr);

}  // namespace dtes::lifetime::nrlmsise00::detail
