#pragma once
// The lifetime module's model (MODEL.md §10): settings, results and the physics entry points, free of JSON and of
// the report model, so a caller that computes (a sweep, a benchmark, a test) needs only this header. Parsing
// (settings.cpp), JSON output (output.cpp) and the report section (report.cpp) are declared in lifetime.hpp.
#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dtes/lifetime/atmosphere.hpp"
#include "dtes/lifetime/atmosphere_spec.hpp"
#include "dtes/lifetime/decay.hpp"
#include "dtes/lifetime/nrlmsise00_atmosphere.hpp"
#include "dtes/run_context.hpp"

namespace dtes {
struct Common;  // dtes/mission_common.hpp: the mission's orbit, bodies and tether
}

namespace dtes::lifetime {

// Each choice the mission spells as a string is an enum here with one name table (the JSON spelling, in enum order):
// the parser, the JSON output and the report all read that table. The atmosphere's kinds are a variant instead
// (atmosphere_spec.hpp, registered in atmosphere_kinds.hpp).
enum class LowerBody { sub, main };
inline constexpr std::array<std::string_view, 2> kLowerBodyNames = {"sub", "main"};
inline std::string_view name_of(LowerBody b) { return kLowerBodyNames[static_cast<std::size_t>(b)]; }

struct MonteCarloSettings {
  int cases = 0;  // 0: no Monte Carlo
  std::uint64_t seed = 1;
  SolarCycle cycle;  // its start_phase is replaced by each case's random phase
};

// Post-mission disposal rules (issue #12), one name table: the rule as cited, and its limit on the orbital lifetime
// after the end of the mission.
enum class ComplianceRule { fcc_5_year, iso_25_year };
enum class ComplianceBasis { monte_carlo, space_weather, nominal, esa_essb, forecast };
inline constexpr std::array<std::string_view, 5> kComplianceBasisNames = {"monte_carlo", "space_weather", "nominal",
                                                                          "esa_essb", "forecast"};
// Basis "forecast" (issue #21 item 2, MODEL.md §15; the default when the epoch lies in the space-weather file):
// NRLMSISE-00 on the file from the epoch (history, its predictions, an MSAFE forecast when given), then the
// observed-record cycle; a Monte Carlo over the record cycle's start phase after the files (and, with MSAFE, the
// forecast's quantile position z ~ N(0, 1), one per draw for the whole forecast). Default cases:
inline constexpr int kForecastCases = 40;
// ESA ESSB-ST-U-007's lifetime method (MODEL.md §15): the drag coefficient it prescribes for every surface.
inline constexpr double kEsaDragCoefficient = 2.2;
inline constexpr std::array<std::string_view, 2> kComplianceRuleNames = {
    "FCC 22-74 (5-year rule)", "ISO 24113:2023 / NASA-STD-8719.14 (25 years)"};
// The rules as JSON keys (and so as sweep CSV column names: no blanks), beside their names.
inline constexpr std::array<std::string_view, 2> kComplianceRuleKeys = {"fcc_5_year", "iso_25_year"};
inline constexpr std::array<double, 2> kComplianceLimitYears = {5, 25};
inline constexpr int kComplianceRules = 2;

// Heights the density is read at: above the WGS-84 ellipsoid averaged over the orbit's latitudes (default), or above
// the equatorial radius (the toolkit before issue #11; kept to show the difference).
enum class HeightReference { geodetic, equatorial };

// Which of run()'s optional outputs to compute (issue #24 item 1). The headline (lifetime_days with its basis, the
// solar-cycle Monte Carlo when the settings have one, chosen_atmosphere_days) and the decay history are always
// computed; everything else only when asked. `dtes lifetime` and `dtes report` ask for everything; a sweep, a
// dispersion or an optimization asks for what its columns, success flags, objectives and constraints read
// (outputs_for() in lifetime.hpp maps result names to these flags: the one place that says what a result needs).
struct Outputs {
  bool by_length = true;         // lifetime vs tether length (/lifetime/tether_lengths_m)
  bool bands = true;             // every activity level, at the mission's length and at every tether length
  bool worst_case = true;        // the high short-term level at the mission's length (part of bands)
  bool paper_comparison = true;  // the paper's 450 d / 60 d, and only for the paper's case (is_paper_case())
  bool compliance = true;        // the verdicts on the compliance basis (r.compliance, compliance_monte_carlo)
  bool severed = true;           // the joint draws, the severed bodies and the disposal reliability (r.severed)
  bool matrix = true;            // the large-object collisions and the compliance matrix (need both above)
  static Outputs everything() { return {}; }
  static Outputs headline() { return {false, false, false, false, false, false, false}; }
  // With what each output needs asked for too (matrix → severed → compliance; bands → worst_case): run() computes
  // the closed set.
  Outputs closed() const;
  // Every output either asks for.
  friend Outputs operator|(const Outputs& a, const Outputs& b) {
    return {a.by_length || b.by_length, a.bands || b.bands, a.worst_case || b.worst_case,
            a.paper_comparison || b.paper_comparison, a.compliance || b.compliance, a.severed || b.severed,
            a.matrix || b.matrix};
  }
  bool operator==(const Outputs&) const = default;
};
inline constexpr std::array<std::string_view, 2> kHeightReferenceNames = {"geodetic", "equatorial"};

// The paper's year, the epoch assumed when /orbit/epoch_utc is absent (a stated choice: AAS 97-406 was presented
// in 1997).
inline constexpr const char* kAssumedEpochUtc = "1997-01-01";

struct Settings {
  AtmosphereSpec atmosphere;
  HeightReference height_reference = HeightReference::geodetic;
  // δ_k = geodetic − equatorial height at the orbit's sample latitudes (empty: equatorial); their mean.
  std::vector<double> height_offsets_m;
  double mean_height_offset_m = 0;
  double epoch_unix_s = 0;           // /orbit/epoch_utc, or kAssumedEpochUtc
  std::string epoch_note;            // non-empty when the epoch was assumed
  double end_of_mission_unix_s = 0;  // /lifetime/end_of_mission_utc, else epoch + mission_duration_days
  std::string end_of_mission_source;
  int compliance_cases = 200;        // solar-cycle cases for the compliance basis when there is no monte_carlo;
                                     // esa_essb: the start epochs swept over one cycle (default 24)
  double compliance_percentile = 0.95;
  // /lifetime/compliance/basis: the Monte Carlo's percentile (default), or one deterministic decay under the
  // space-weather file's history and forecast (past the file its synthetic cycle), NRLMSISE-00: the mission's own
  // atmosphere when it is NRLMSISE-00 with a file, else NRLMSISE-00 with its defaults and the shipped SW-All.csv;
  // or "nominal": the verdicts on this mission's own deterministic decay (the decay history, one decay, no
  // solar-cycle Monte Carlo) — the per-sample basis of a dispersion whose samples carry the activity;
  // cut_positions then defaults to 1 (the middle). nominal_compliance_entries() in compliance.cpp.
  ComplianceBasis compliance_basis = ComplianceBasis::monte_carlo;
  std::optional<AtmosphereSpec> compliance_weather_spec;  // space_weather, forecast: the atmosphere of that decay
  std::string compliance_basis_source;  // why this basis (given, or the default from the epoch)
  // /lifetime/compliance/cut_positions: cut draws per atmosphere case of the basis; 0 (absent): 1 per solar-cycle
  // phase (monte_carlo) and for nominal (the median cut), 20 on the one atmosphere of space_weather or of a Monte
  // Carlo basis the activity table cannot cover.
  int severed_cut_positions = 0;
  double drag_coefficient_tether = 2.2;
  double reentry_altitude_m = 120e3;
  LowerBody lower_body = LowerBody::sub;
  bool corotating_atmosphere = false;
  std::vector<double> tether_lengths_m;  // lifetime vs length
  MonteCarloSettings monte_carlo;
  double relative_tolerance = 1e-8;
  double horizon_years = 200;  // /lifetime/horizon_years: decays stop there ("≥ 200 y"), far past every rule
  // Set when the F10.7 of the atmosphere or the Monte Carlo cycle leaves the table's 65–300 sfu (then clamped).
  std::string flux_note;
  Outputs outputs;  // what run() computes besides the headline (not read from the mission file: set by the caller)
  // Set by a caller that reads nothing of the result but the verdicts of the first `verdict_censoring_rules`
  // compliance rules (dtes optimize, issue #26 item 5): the Monte Carlo's decays stop a month past the latest of
  // those limit dates, and r.compliance holds those rules alone (verdict_censoring.cpp, MODEL.md §15). 0: off.
  int verdict_censoring_rules = 0;
};


// The system for one tether length: bodies from `common` (the heavier above unless lower_body says otherwise is
// the mission's choice), tether Cd·D·strands.
TetheredSystem make_system(const Settings& s, const Common& common, double tether_length_m);
DecayOptions decay_options(const Settings& s, const Common& common);

// Pure: lifetime [days] of the system with this tether length under the settings' atmosphere (the sweeps call it).
double lifetime_days(const Settings& s, const Common& common, double tether_length_m);
// The same under another atmosphere specification (bands, Monte Carlo cases).
double lifetime_days(const Settings& s, const Common& common, double tether_length_m, const AtmosphereSpec& atm);

struct LengthLifetime {
  double length_m = 0;
  double lifetime_days = 0;
};

struct ActivityBand {
  ActivityLevel level = ActivityLevel::moderate;
  double lifetime_days = 0;                 // at the mission's tether length
  std::vector<LengthLifetime> by_length;    // at Settings::tether_lengths_m
};

// The paper's statement "450 days with a 20 km tether, 60 days with 100 km" (AAS 97-406, Orbit Lifetime) beside
// the toolkit's result under each activity level, for the mission's bodies; and the same with the tether's drag
// counted for one strand only (the paper's tether model has one φ0.1 mm line, A = 7.85e-9 m²), the assumption
// under which the paper's figures fall between the high short-term and high long-term results.
struct PaperComparison {
  double length_m = 0;
  double paper_days = 0;
  double by_level_days[kActivityLevels] = {};
  double one_strand_by_level_days[kActivityLevels] = {};
};

struct MonteCarloResult {
  int cases = 0;
  std::uint64_t seed = 0;
  SolarCycle cycle;
  std::vector<double> start_phase;    // per case, in case order (case i reruns from seed and i alone)
  std::vector<double> lifetime_days;  // per case
  double median_days = 0, p05_days = 0, p95_days = 0, mean_days = 0, min_days = 0, max_days = 0;
};

struct ComplianceEntry {
  ComplianceRule rule = ComplianceRule::iso_25_year;
  double limit_years = 0;
  double lifetime_years = 0;   // from the end of the mission to the decay date (0 when down before it)
  std::string basis;
  double percentile = 0.95;
  double decay_unix_s = 0;
  bool pass = false;
  double margin_years = 0;     // limit − lifetime_years
  bool down_before_end_of_mission = false;  // re-enters before the end of the mission: said so, not "0 years"
  // Censored for the verdicts (Settings::verdict_censoring_rules): lifetime_years and the decay date are lower
  // bounds, margin_years an upper bound; the verdict (FAIL) is exact.
  bool lower_bound = false;
  // A percentile of random draws: its distribution-free 95 % interval in years after the end of the mission (order
  // statistics, quantile_interval_sorted; ±inf where the draws are too few for that side, NaN when the basis has no
  // draws), and the draws it is over.
  double interval_low_years = std::numeric_limits<double>::quiet_NaN();
  double interval_high_years = std::numeric_limits<double>::quiet_NaN();
  int interval_draws = 0;
  // The limit lies outside the interval: the draws settle the verdict (else more are needed); true without draws.
  bool settled() const { return !(interval_low_years <= limit_years && limit_years <= interval_high_years); }
};

// The distribution-free interval of the p-quantile from n sorted independent draws (order statistics: the ranks
// whose binomial(n, p) tail probabilities are at most (1 − confidence)/2 on each side), in the draws' units;
// −inf / +inf when n is too small for that side (n = 200, p = 0.95: the 184th and 197th values, 96.7 %).
struct QuantileInterval {
  double low = -std::numeric_limits<double>::infinity(), high = std::numeric_limits<double>::infinity();
  int draws = 0;
};
QuantileInterval quantile_interval_sorted(const std::vector<double>& sorted, double p, double confidence = 0.95);
// A verdict's percentile interval as the report writes it ("15.9–17.2 years", an open side said; "—" without draws),
// and what an unsettled verdict's basis adds.
std::string percentile_interval_text(const ComplianceEntry& e);
// A verdict's margin to the decimals its years are shown with (three significant figures): "35" and "−10", not
// "−9.98", so that a row's numbers add up as the reader sees them.
std::string margin_years_text(const ComplianceEntry& e);
inline constexpr const char* kUnsettledNote = "; the limit lies within the percentile's 95 % interval: more draws to "
                                              "decide";
struct Result;
// The field that sets the verdicts' draws: the mission's /lifetime/monte_carlo/cases when the verdicts stand on its
// cases (basis monte_carlo), else /lifetime/compliance/cases (the forecast's and the ESA method's draws, or a Monte
// Carlo basis without the mission's own).
const char* compliance_draws_field(const Result& r);
// kUnsettledNote with that field: " (/lifetime/monte_carlo/cases, or /lifetime/compliance/cases without it)" when
// the draws are the mission's Monte Carlo's, " (/lifetime/compliance/cases)" otherwise.
std::string unsettled_note(const Result& r);

// The tether's severing hazard along a decay (NASA-STD-8719.14 4.8-1, MODEL.md §15), filled by the caller that knows
// the debris flux and the tether's survivability model (the CLI: debris::cut_rates_at_altitude and survivability's
// accumulating-cut model). Rates at centre-of-mass altitudes (ascending), linear between, held at the ends.
struct CutHazard {
  std::string basis;
  std::vector<double> altitude_km;
  std::vector<double> cuts_per_strand_per_day;  // q(h): lethal cuts per strand per day
  std::vector<double> common_cause_per_day;     // λ_c(h): events severing every strand at once (knots, large particles)
  // ln P(not severed) after μ cuts per strand and Λ common-cause events (both integrated along the decay).
  std::function<double(double mu_per_strand, double common_cause)> log_survival;
  bool empty() const { return altitude_km.empty() || !log_survival; }
};

// Objects ≥ min_diameter_m (NASA-STD-8719.14 4.5-1, MODEL.md §15): moments of their differential flux at centre-of-
// mass altitudes (ascending, linear between, held at the ends), M_k(h) = ∫_{d ≥ d_min} d^k f(d) dd [m^k m⁻² day⁻¹],
// f = −dF/dd in the cross-section geometry the tether sees (the source's geometry factor applied). Filled by the
// caller that has the debris model (the CLI); empty: 4.5-1 is not assessed.
struct LargeObjectFlux {
  std::string basis;  // model, inputs and validity range
  double min_diameter_m = 0.1;
  std::vector<double> altitude_km, moment0, moment1, moment2;
  bool empty() const { return altitude_km.empty(); }
};
// The collision cross-section for an object of diameter d: the tether L·(W + d) (W the width of its strand bundle),
// each end body (√A + d)² (A its mean projected area): rate = M0·(L W + ΣA) + M1·(L + 2Σ√A) + M2·n_bodies.
struct CollisionCrossSection {
  double tether_length_m = 0, tether_width_m = 0;
  std::vector<double> body_area_m2;
  double rate_per_day(const LargeObjectFlux& f, double cm_altitude_km) const;
};
// ∫ rate dt along a history (trapezoid, 4 points per step, h linear in t): the expected number of collisions.
double expected_collisions(const LargeObjectFlux& f, const CollisionCrossSection& x, const std::vector<double>& t_days,
                           const std::vector<double>& cm_altitude_km);
struct AtmosphereCase;  // below
struct LargeObjectCollision {
  std::string configuration;
  double expected_collisions = 0, probability = 0;  // P = 1 − e^(−N)
  double exposure_days = 0;                         // from the epoch (intact) or the cut (a piece) to re-entry
  double area_m2 = 0;                               // the cross-section for d → 0 (L W + ΣA)
  bool pass = false;                                // P < 0.001
};

// P(not severed by t) along one decay history (t from the epoch, centre-of-mass altitude): ln S(t) at the history's
// times, with the rates integrated by the trapezoid on `subdivisions` points per history step (h linear in t).
struct SeveringCurve {
  std::vector<double> time_days, log_survival;
  double survival_at(double t_days) const;            // linear in ln S between points, held after the last
  double time_of_log_survival(double log_s) const;    // inverse: the first t with ln S(t) = log_s (log_s ≤ 0)
};
SeveringCurve severing_curve(const CutHazard& h, const std::vector<double>& time_days,
                             const std::vector<double>& cm_altitude_km, int subdivisions = 4);

// One joint draw (MODEL.md §15): the atmosphere's uncertain input (the solar-cycle phase, or none), the time of the
// first cut drawn from the hazard along the intact decay *conditioned on a cut before re-entry*, its position, and
// each piece decayed from the cut time and its altitude then. p_no_cut = P(no cut before the intact re-entry) makes
// the disposal reliability a Rao-Blackwellised mean over the draws.
struct JointDraw {
  double start_phase = 0;          // the solar-cycle phase of this draw (NaN: the basis has no random atmosphere)
  double intact_days = 0;          // intact decay from the epoch
  bool intact_beyond_horizon = false;
  double p_no_cut = 0;             // S(T_intact); 0 without a hazard (the cut then assumed at the epoch)
  double cut_day = 0;              // from the epoch
  double cut_fraction_from_main = 0.5;
  double piece_days[2] = {};       // main, sub: decay from the epoch (cut_day + its own decay)
  bool piece_beyond_horizon[2] = {};
};

// One end body after a cut, with the part of the tether it keeps (NASA-STD-8719.14 4.8-1), over the joint draws.
struct SeveredBody {
  std::string body;                 // "main" or "sub"
  double remnant_length_m = 0;      // at the median cut position (for the table)
  double mass_kg = 0;               // body + that remnant
  double cd_area_m2 = 0;            // body's Cd·A plus the remnant's Cd_t·D·n·length
  double lifetime_days = 0;         // the verdict's percentile of the decay day over the draws (from the epoch)
  bool beyond_horizon = false;      // that decay reached the horizon (/lifetime/horizon_years): at least that long
  double decay_unix_s = 0;
  std::vector<ComplianceEntry> compliance;
  double p05_days = 0, median_days = 0, p95_days = 0;  // over the draws, from the epoch
  double pass_fraction[kComplianceRules] = {};          // share of the draws whose piece passes each rule
};

// P(successful disposal) per rule (NASA 4.8-1, ESA, ISO 24113): over the joint draws,
// P = mean_j [ S_j·1(intact_j complies) + (1 − S_j)·1(every piece of draw j complies) ], with a 95 % Wilson interval
// on the draw count (conservative: each term lies in [0, 1], so its variance is at most P(1 − P)).
struct DisposalReliability {
  double probability = 0, ci_low = 0, ci_high = 0;
  double p_cut_before_reentry = 0;  // mean of 1 − S_j
  int draws = 0;
  bool pass = false;                // probability ≥ 0.9 (ISO: ≥, ESA/NASA: > — checked per rule in the matrix)
  // The interval does not straddle 0.9: the draws settle the verdict (else more are needed).
  bool settled() const { return !(ci_low < 0.9 && ci_high > 0.9); }
};

struct SeveredResult {
  std::string basis;                // the intact rows' basis, with how the cut was drawn
  std::string cut_basis;            // the hazard, or why there is none
  std::vector<JointDraw> draws;
  std::vector<DecayResult> intact_decays;  // per atmosphere case, with histories (draw j: case j / draws_per_case)
  std::vector<SeveredBody> bodies;  // main, sub
  DisposalReliability reliability[kComplianceRules];
};

// One row of the compliance matrix (issue #21 item 7): a requirement's clause for one configuration, its value
// against the limit, the verdict ("PASS", "FAIL" or "not assessed here"), its basis in one short phrase, the margin.
struct MatrixRow {
  std::string requirement, clause, configuration;
  std::string value, limit, verdict, basis, margin;
  std::optional<double> value_number, limit_number, margin_number;  // JSON numbers where the row has them
};

struct Result {
  std::string atmosphere_name;
  double tether_length_m = 0;
  // The headline, on a long-term basis (ECSS-E-ST-10-04C: short-term activity only for analyses of a week or less):
  // the solar-cycle Monte Carlo median, else the high long-term level, else the chosen model's own (mean) value.
  double lifetime_days = 0;
  std::string basis;
  double chosen_atmosphere_days = 0;  // under /lifetime/atmosphere as given
  bool beyond_horizon = false;        // the long-term decay history stopped at /lifetime/horizon_years
  std::optional<double> worst_case_days;  // high short-term activity
  std::string worst_case_basis;
  std::string height_reference;       // how density heights are measured, with the mean offset
  double mean_height_offset_m = 0;
  double epoch_unix_s = 0;
  std::string epoch_note;
  double decay_unix_s = 0;            // epoch + headline lifetime
  double end_of_mission_unix_s = 0;
  std::string end_of_mission_source;
  std::vector<ComplianceEntry> compliance;
  std::optional<MonteCarloResult> compliance_monte_carlo;  // when the mission has no monte_carlo of its own
  SeveredResult severed;
  std::vector<MatrixRow> compliance_matrix;
  std::string compliance_atmosphere;  // the long description of the verdicts' atmosphere, stated once in the report
  bool esa_method = false;  // the verdicts stand on the esa_essb basis (the ESA rows are then the ESA method)
  std::vector<LargeObjectCollision> large_object_collisions;  // intact, main, sub (empty: not assessed)
  std::string large_object_basis;  // compliance_matrix.cpp: FCC, ESA, ISO, NASA 4.5-1 … 4.8-1
  std::string history_basis;
  // Decay history at the mission's tether length, under the headline's deterministic basis (history_basis).
  std::vector<double> time_days, cm_altitude_km, lower_altitude_km;
  // An eccentric orbit only: e, and the centre of mass's perigee and apogee heights (cm_altitude_km is a − R_E,
  // lower_altitude_km the lower end at perigee).
  std::vector<double> eccentricity, cm_perigee_altitude_km, cm_apogee_altitude_km;
  std::vector<LengthLifetime> by_length;
  // Lifetime under each activity level of the table (empty, with bands_note saying why, if the orbit is outside
  // the table's 100–900 km).
  std::vector<ActivityBand> bands;
  std::string bands_note;
  std::vector<PaperComparison> paper;
  std::optional<MonteCarloResult> monte_carlo;
  std::string flux_note;  // Settings::flux_note
  // What this run computed (Settings::outputs, with paper_comparison false outside the paper's case): to_json
  // leaves out the members that were not computed rather than writing empty ones.
  Outputs computed;
  // The Monte Carlo's decays censored for the verdicts (Settings::verdict_censoring_rules): where they stopped and
  // how many had not re-entered by then. Statistics above that point are NaN (JSON null): only known to exceed it.
  struct VerdictCensoring {
    double after_days = 0;  // from the epoch
    int censored_cases = 0;  // decays stopped there
    int cases_run = 0;       // of the Monte Carlo's cases: the rest were not needed for the verdicts
    std::string note;
  };
  std::optional<VerdictCensoring> verdict_censoring;
};

// The atmosphere of `spec` as the decay reads it: wrapped in GeodeticAtmosphere unless the settings say equatorial.
std::unique_ptr<Atmosphere> make_orbit_atmosphere(const Settings& s, const AtmosphereSpec& spec);
// The solar-cycle Monte Carlo (random start phase per case) for a system of tether length L.
MonteCarloResult run_monte_carlo(const Settings& s, const Common& common, const MonteCarloSettings& mc,
                                 const RunContext& ctx = {});
// Case i's random start phase in [0, 1) from (seed, i) alone; the summary statistics of mc.lifetime_days.
double monte_carlo_phase(std::uint64_t seed, std::size_t i);
// Draw i's quantile position z ~ N(0, 1) in an MSAFE forecast on the forecast basis (MODEL.md §15), from (seed, i)
// alone: Box–Muller on two uniforms of its own stream, one z for the whole forecast.
double forecast_quantile_position(std::uint64_t seed, std::size_t i);
void summarise_monte_carlo(MonteCarloResult& mc);
// compliance.cpp: r.compliance, r.compliance_monte_carlo and r.severed on one basis (/lifetime/compliance/basis):
// the joint draws over the basis's atmosphere cases, the cut from `hazard`. `covered`: the activity table covers
// the system (else no solar-cycle Monte Carlo: the headline's basis). `history`: the decay of the history (run()'s),
// which a basis of that one atmosphere reuses as its intact decay rather than running it again.
void run_compliance(Result& r, const Settings& s, const Common& common, bool covered, double history_days,
                    const CutHazard& hazard, const LargeObjectFlux& large, const RunContext& ctx,
                    const DecayResult* history = nullptr);
// large_objects.cpp: r.large_object_collisions for the intact system and each piece, on the draws at the percentile
// (the intact decay and each piece's decay rerun with their histories).
void large_object_collisions(Result& r, const Settings& s, const Common& common, const std::vector<AtmosphereCase>& cases,
                             int draws_per_case, const LargeObjectFlux& f, double percentile);
// compliance_matrix.cpp: the matrix from r.compliance, r.severed (and the large-object collisions when computed).
std::vector<MatrixRow> compliance_matrix(const Result& r);
// Verdicts for a decay at `decay_unix_s`.
// `interval`: the percentile's interval in days from the epoch (quantile_interval_sorted), when the decay is a
// percentile of random draws.
std::vector<ComplianceEntry> compliance_entries(const Settings& s, double decay_unix_s, const std::string& basis,
                                                double percentile, const QuantileInterval* interval = nullptr);
// Basis "nominal": the verdicts for the mission's own decay of `decay_days` under `decay_basis` (percentile 0.5).
std::vector<ComplianceEntry> nominal_compliance_entries(const Settings& s, double decay_days,
                                                        const std::string& decay_basis);
// The joint draws (compliance_draws.cpp): one per atmosphere case of `cases` (each spec with its start phase, NaN
// when the basis has no random atmosphere), the cut drawn from `hazard` (empty: at the epoch), the pieces decayed;
// percentile p over the draws for every configuration. `first_intact`: case 0's intact decay, already run with its
// history (the same decay: it is not run again).
struct AtmosphereCase {
  AtmosphereSpec spec;
  double start_phase = 0;
};
SeveredResult run_severed(const Settings& s, const Common& common, const std::vector<AtmosphereCase>& cases,
                          int draws_per_case, const CutHazard& hazard, const std::string& basis, double percentile,
                          const RunContext& ctx = {}, const DecayResult* first_intact = nullptr);
// The joint draws' intact lifetimes alone (no history, no cut, no pieces: Outputs::severed off), which is all the
// verdicts read: `same_cases`' own lifetimes when `cases` are that Monte Carlo's cases (no decay at all), else one
// decay per case. Draw j is case j / draws_per_case, as in run_severed.
SeveredResult intact_draws(const Settings& s, const Common& common, const std::vector<AtmosphereCase>& cases,
                           int draws_per_case, const MonteCarloResult* same_cases, const RunContext& ctx = {});
// Piece 0 (main) or 1 (sub) of draw w decayed from its cut: the body at its altitude then (from the intact decay's
// history), its remnant, the atmosphere of `spec` moved on by the cut time. Its clock starts at the cut.
DecayResult piece_decay(const Settings& s, const Common& common, const AtmosphereSpec& spec, const DecayResult& intact,
                        const JointDraw& w, int piece, bool record_history);
DisposalReliability disposal_reliability(const Settings& s, const std::vector<JointDraw>& draws, int rule);
// The per-body percentiles, verdicts and shares passing, and the reliability per rule, from out.draws.
// independent_draws: one draw per atmosphere case, or a single case (the percentile's interval is then computed).
void fill_severed_bodies(const Settings& s, const Common& common, SeveredResult& out, double percentile,
                         bool independent_draws);
// The long-term atmosphere of the headline's deterministic basis: the high long-term level when the chosen
// atmosphere is the activity table at the short-term level, else the chosen atmosphere.
AtmosphereSpec long_term_spec(const Settings& s);
// What the headline lifetime (Result::lifetime_days, a study's lifetime.lifetime_days column) stands on, from the
// settings alone: Result::basis without one run's statistics (the Monte Carlo's 5–95 %), "solar-cycle Monte Carlo
// median (200 cases, F10.7 68.7459–199.13 sfu over 33.5 years)", the long-term level's or the model's own; and the
// name of the atmosphere model its decays fly through (the Monte Carlo's cycle-driven one, the long-term level).
struct HeadlineBasis {
  std::string text, atmosphere;
};
HeadlineBasis headline_basis(const Settings& s);

// verdict_censoring.cpp: the headline Monte Carlo and the verdicts with its decays censored at the latest limit date
// read (Settings::verdict_censoring_rules). False, r untouched, when that does not apply (another basis, the severed
// configurations asked for, the horizon first) or a PASS would rest on a censored decay: then run the full analysis.
bool run_censored_verdicts(Result& r, const Settings& s, const Common& common, bool covered, double history_days,
                           const RunContext& ctx);

// Deterministic; the bands, paper comparison and Monte Carlo cases run in parallel (dtes::parallel_for, on
// ctx.threads workers).
Result run(const Settings& s, const Common& common, const RunContext& ctx = {}, const CutHazard& hazard = {},
           const LargeObjectFlux& large_objects = {});


// Quantile of sorted values, linear between order statistics (p in [0, 1]).
double quantile_sorted(const std::vector<double>& sorted, double p);

}  // namespace dtes::lifetime
