#pragma once
// The deployment module's model: settings, results and the physics entry points, free of JSON and report
// includes (parse_settings, to_json, time_series_csv and the report sections are in deployment.hpp/stability.hpp).
//
// Tethered-satellite deployment (MODEL.md §1–5): two point masses joined by a massless visco-elastic tether that
// can go slack, full nonlinear gravity in the paper's rotating frame (X along track, Z toward the Earth, origin O
// on the reference orbit), free length from a deployment law (law.hpp). 2-D (the paper) or 3-D.
//
// Equations (MODEL.md §2, the paper's eq. 9–10 with signs restored), body i of mass M_i:
//   ẍ − 2ω ż + ω²(τ−1) x = F_x/M,   ÿ + ω² τ y = F_y/M,   z̈ + 2ω ẋ + ω²(τ−1)(z−R) = F_z/M,   τ = R³/ρ³
// Tether (MODEL.md §3, eq. 11–12): ξ = (l − l0)/l0, ξ̇ = (l̇ l0 − l l̇0)/l0², T = max(0, EAξ + cAξ̇) if ξ > 0 else 0.
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dtes/deployment/closed_loop.hpp"
#include "dtes/deployment/law.hpp"
#include "dtes/deployment/reel.hpp"
#include "dtes/deployment/verdict.hpp"
#include "dtes/run_context.hpp"

namespace dtes {
struct Common;  // dtes/mission_common.hpp
struct Orbit;
}  // namespace dtes

namespace dtes::deployment {

// Stability maps (the paper's Fig. 4 and Fig. 6; MODEL.md §6, stability.hpp).
struct StabilitySettings {
  double swing_rate_from_rad_s = -0.01, swing_rate_to_rad_s = 0.01;
  int swing_rate_points = 41;
  double exit_velocity_min_m_s = 0.001, exit_velocity_max_m_s = 1.0;  // bisection bracket
  double exit_velocity_tolerance_m_s = 1e-3;
  double horizon_s = 10000;
  // Brake lengths l1 to scan; absent: the mission's l1 and lf − (lf − l1)/5 (19 500 and 19 900 m, the paper's
  // pair); empty: no scan.
  std::optional<std::vector<double>> brake_lengths_m;
  // Paper's law vs a closed-loop law on the same mission (issue #13): reference_tracking with the mission's law as
  // its reference and Rupp gains (a, b) on an ideal tension actuator, at these initial swing rates ([] = none).
  std::vector<double> comparison_swing_rates_rad_s{-0.01, 0.0, 0.01};
  double comparison_gain_length = 4, comparison_gain_rate = 2;
};

// One law at one initial swing rate (StabilityResult::law_comparison).
struct LawComparisonPoint {
  std::string law;  // "paper" (the mission's open-loop law) or "reference_tracking"
  double swing_rate_rad_s = 0;
  double t_deployed_s = -1, max_tension_N = 0, max_libration_rad = 0, libration_amplitude_rad = 0;
  double final_length_rate_m_s = 0;
  bool stable = true;
};

// End damper (MODEL.md §7): spring k_d and dashpot c_d in parallel, in series with the tether at the main body
// (massless junction: k_d d + c_d ḋ = T), active from the start (it preloads while the tension builds up).
struct EndDamper {
  bool enabled = false;
  double stiffness_N_m = 0;
  double damping_N_s_m = 0;
  bool compare_without = true;  // run() also runs without the damper and reports that decay time
};

// Lumped-mass tether (MODEL.md §7): give `count` (l_s = l_f/(count + 1), count beads at the end of deployment) or
// `segment_length_m`; a bead is inserted when the deployer segment's free length reaches insert_at_segments·l_s.
struct BeadSettings {
  int count = 0;
  double segment_length_m = 0;
  double insert_at_segments = 1.5;
};

// /deployment/tether_model: the massless two-body tether or the lumped-mass bead chain (MODEL.md §7).
enum class TetherModel { massless, beads };
const char* tether_model_name(TetherModel m);  // the JSON name: "massless", "beads"

struct Settings {
  DeploymentLaw law{ConstantThenBrakeLaw{}};  // the paper's baseline (laws/constant_then_brake.hpp)
  // Initial separation rate along the tether; default: the law's exit velocity at t = 0 (the spring's v0, §4).
  double initial_separation_rate_m_s = 0.5;
  double initial_swing_rate_rad_s = 0;          // W about +Y (MODEL.md §5); > 0 pushes the subsatellite forward
  double initial_out_of_plane_rate_rad_s = 0;   // 3-D only: rate of φ at t = 0 (subsatellite toward +Y if > 0)
  double initial_out_of_plane_angle_rad = 0;    // 3-D only: φ at t = 0
  int dimensions = 2;                            // 2 (y ≡ 0, the paper) or 3
  TetherModel tether_model = TetherModel::massless;
  BeadSettings beads;
  double on_station_s = 20000;                   // run length after the end of deployment
  double output_interval_s = 10;                 // time-series sampling (dense output)
  double relative_tolerance = 1e-8;
  double absolute_tolerance = 1e-8;              // m and m/s
  EndDamper damper;                              // /deployment/end_damper (absent: none)
  StabilitySettings stability;                   // /deployment/stability (defaults if absent)
  // A closed-loop law or the passive deployer (/deployment/law/kind, closed_loop.hpp); absent: the open-loop `law`
  // (which then holds the initial length, or the reference of reference_tracking).
  std::optional<ClosedLoopSettings> closed_loop;
  std::optional<ObservedDeployment> observed;    // /deployment/observed: flight facts for the report
  VerdictCriteria verdict;                       // /deployment/verdict (defaults if absent)
  // Not in the JSON (tests, stability maps):
  double initial_strain = 0;        // start with the tether stretched by this strain (e.g. the on-station value)
  double horizon_s = -1;            // if > 0: stop at this time instead of deployment end + on_station_s
  bool stop_when_unstable = false;  // end the run at the first violation of the paper's criterion
  bool keep_samples = true;         // false: diagnostics only (maps)
  // The reel (reel.hpp); empty: OpenLoopReel(law). A closed-loop law or deployer model plugs in here.
  std::function<std::unique_ptr<ReelModel>(const Settings&)> reel_factory;
};

// The deployed (final free) length of the mission's law.
double final_length_m(const Settings& s);
// The mission's /deployment/law/kind: the closed-loop kind (controllers.hpp) or the open-loop law's
// (open_loop_laws.hpp).
const char* law_kind_name(const Settings& s);

// One output sample (paper frame, origin on the reference orbit). y ≡ 0 in 2-D.
struct Sample {
  double t_s;
  double x1_m, y1_m, z1_m, x2_m, y2_m, z2_m;
  double vx1_m_s, vy1_m_s, vz1_m_s, vx2_m_s, vy2_m_s, vz2_m_s;
  double free_length_m, length_m, tension_N;
  double exit_velocity_m_s;  // l̇₀, the tether's speed at the deployer
  double theta_rad;  // in-plane angle atan2(x2 − x1, z2 − z1), > 0 subsatellite ahead (MODEL.md §6)
  double phi_rad;    // out-of-plane angle asin((y2 − y1)/l)
  double damper_extension_m;  // end damper extension d (0 without a damper)
};

// Bead model: a segment going slack (taut → slack, located in time; segment 0 at the subsatellite … n at the
// deployer, n the beads then) and a bead insertion (time, free length l0 paid out then).
struct BeadSlackEvent {
  double t_s;
  int segment;
};
struct BeadInsertion {
  double t_s;
  double free_length_m;
};

struct Result {
  int dimensions = 2;
  double t_decel_start_s = 0, t_deploy_end_s = 0, t_end_s = 0;
  double max_tension_N = 0, t_max_tension_s = 0;
  double libration_amplitude_rad = 0;   // max |θ| for t >= t_deploy_end_s
  double max_libration_rad = 0;         // max |θ| over the whole run, deployment included
  double final_length_rate_m_s = 0;     // l̇ (body distance rate) at t_deploy_end_s
  double final_exit_velocity_m_s = 0;   // l̇₀ (tether speed at the deployer) at t_deploy_end_s
  // Measured end of deployment: the spool locking (deployer), else the first time the free length is within
  // 0.5 % of its value at the end of the run (from the samples; −1 without samples).
  double t_deployed_s = -1;
  std::optional<ClosedLoopReport> closed_loop;  // closed-loop laws and the deployer only
  std::vector<FlightComparison> flight_comparison;  // with /deployment/observed
  // With /deployment/observed/outcome: the verdict against the flight on the criteria the flight informs.
  std::optional<FlightVerdictComparison> flight_verdict;
  double out_of_plane_amplitude_rad = 0;  // max |φ| for t >= t_deploy_end_s
  // 3-D: max angle between the tether and the local vertical for t >= t_deploy_end_s, acos(cos θ cos φ) (≥ |θ| and
  // |φ| while |θ| ≤ 90°, ≥ 90° beyond; the verdict's final libration in 3-D). 2-D: the in-plane amplitude.
  double vertical_amplitude_rad = 0;
  // The same angle's maximum over the whole run, deployment included (2-D: max |θ|): the large-libration warning's.
  double max_vertical_angle_rad = 0;
  double max_swing_m = 0;               // max |x2 − x_cm| over the run
  double final_length_m = 0;            // actual (stretched) length at the end of the run
  double final_free_length_m = 0;
  int slack_events = 0;                 // taut → slack transitions (massless: resolved ones only, below)
  double longest_slack_s = 0;           // longest slack interval (from the located switches and samples)
  double max_slack_depth_m = 0;         // massless: deepest slack l₀ − (l − d) over the counted intervals
  // Massless model: slack intervals whose depth l₀ − (l − d) never exceeded the integration's length tolerance
  // atol + rtol·l are below what the run resolves (near-zero tension chattering at the error level: they vanish
  // at a tighter tolerance, MODEL.md §6.1). Not counted in slack_events, the longest slack or the snap load.
  int unresolved_slack_switches = 0;
  double unresolved_slack_max_depth_m = 0, unresolved_slack_first_s = -1, unresolved_slack_last_s = -1;
  // Snap load: the peak tension within one axial period after the tether came taut again (0: never slack).
  double snap_load_N = 0, t_snap_load_s = -1;
  double spool_lock_speed_m_s = -1;     // deployer: exit speed l̇₀ just before the spool locked (−1: never locked)
  double orbital_period_s = 0;          // 2π/ω of the reference orbit (the slack-time criterion's scale)
  Verdict verdict;                      // the deployment verdict (verdict.hpp, MODEL.md §6.1)
  bool stable = true;                   // paper's criterion: z2 never below its initial value (and no collision)
  double t_unstable_s = -1;             // first violation, −1 if none
  bool collided = false;                // the bodies came within 1e-3·l_init of each other (run ended)
  bool taut_at_end = false;             // tether taut at the end of the run (not left slack behind the law)
  // On station (t >= t_deploy_end_s): mean tension, tension and length oscillation half-ranges (Fig. 6).
  double on_station_mean_tension_N = 0;
  double on_station_tension_half_range_N = 0;
  double on_station_length_half_range_m = 0;
  double gravity_gradient_tension_N = 0;  // 3ω² m_r l_f (MODEL.md §6)
  // Axial (length) oscillation on station: l minus its running mean over one axial period 2π√(m_r/k), with k the
  // tether stiffness EA/l_f in series with the damper spring. Its 1/e decay time from the cycle half-ranges (none if
  // it does not decay), and its amplitude in the first and the last axial period of the run.
  double axial_period_s = 0;
  std::optional<double> length_decay_time_s;
  double axial_amplitude_start_m = 0, axial_amplitude_end_m = 0;
  double final_damper_extension_m = 0;
  // With a damper: the same run without it (EndDamper::compare_without).
  std::optional<double> undamped_length_decay_time_s;
  double undamped_axial_amplitude_start_m = 0, undamped_axial_amplitude_end_m = 0;
  double undamped_length_half_range_m = 0, undamped_tension_half_range_N = 0;
  double breaking_load_N = 0;             // every strand: n × one strand's (they share the load, MODEL.md §3)
  long steps = 0, rhs_evaluations = 0;
  // Bead model only: beads at the end, nominal segment length, bead mass; total mass and momentum at the end.
  int bead_count = 0;
  double bead_segment_length_m = 0, bead_mass_kg = 0;
  double total_mass_kg = 0;
  std::array<double, 3> total_momentum_kg_m_s{0, 0, 0};  // (x, y, z)
  std::vector<BeadSlackEvent> bead_slack_events;         // every taut → slack switch, in time order
  std::vector<BeadInsertion> bead_insertions;             // every insertion, in time order
  std::vector<Sample> samples;
};

Result run(const Settings& s, const Common& common);  // dispatches on tether_model, then assesses the verdict
// The verdict of a finished run against the criteria (run() fills Result::verdict with it).
// `paper_case`: the mission reproduces AAS 97-406 (/reference_case), so the reel-out criterion is named as the paper's.
// `on_spool`: the law pays out from a spool (passive deployer, reference tracking on a deployer): the spool criterion.
Verdict assess_deployment(const Result& r, const VerdictCriteria& c, bool on_spool, bool paper_case = false);
Result run_beads(const Settings& s, const Common& common);

struct SwingRatePoint {
  double swing_rate_rad_s = 0;
  std::optional<double> min_exit_velocity_m_s;  // none: unstable even at exit_velocity_max_m_s
  bool at_bracket_minimum = false;              // stable already at exit_velocity_min_m_s (true minimum <= it)
  int runs = 0;                                 // deployments simulated for this point
};

struct BrakeLengthPoint {
  double brake_length_m = 0;
  double t_decel_start_s = 0, t_deploy_end_s = 0;
  double max_tension_N = 0;
  double on_station_tension_half_range_N = 0;  // the tension oscillation after the stop (Fig. 6)
  double on_station_length_half_range_m = 0;
  double libration_amplitude_rad = 0;
  std::vector<double> t_s, tension_N;  // thinned time series for the figure
};

struct StabilityResult {
  StabilitySettings settings;
  double mission_exit_velocity_m_s = 0;
  std::vector<SwingRatePoint> swing_rate_map;
  std::vector<BrakeLengthPoint> brake_scan;
  std::vector<LawComparisonPoint> law_comparison;  // paper's law and reference_tracking, W by W
};
// The law comparison alone (run_stability calls it).
std::vector<LawComparisonPoint> compare_laws(const Settings& s, const Common& common, const RunContext& ctx = {});

// Throws InputError if the mission's law is not constant_then_brake (the map varies its v0 and l1).
StabilityResult run_stability(const Settings& s, const Common& common, const RunContext& ctx = {});
// Numerically stable τ − 1 = (1 + u)^(−3/2) − 1 with u = (ρ² − R²)/R² (MODEL.md §2): no cancellation near O.
double tau_minus_one(double u);
// Acceleration of a free body (F = 0) in the rotating frame, MODEL.md §2; r, v = (x, y, z) relative to O.
std::array<double, 3> free_body_acceleration(const Orbit& orbit, const std::array<double, 3>& r_m,
                                             const std::array<double, 3>& v_m_s);

}  // namespace dtes::deployment
