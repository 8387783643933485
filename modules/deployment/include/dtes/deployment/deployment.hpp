#pragma once
// Tethered-satellite deployment (MODEL.md §1–5): two point masses joined by a massless visco-elastic tether that
// can go slack, full nonlinear gravity in the paper's rotating frame (X along track, Z toward the Earth, origin O
// on the reference orbit), free length from a deployment law (law.hpp). 2-D (the paper) or 3-D.
//
// Equations (MODEL.md §2, the paper's eq. 9–10 with signs restored), body i of mass M_i:
//   ẍ − 2ω ż + ω²(τ−1) x = F_x/M,   ÿ + ω² τ y = F_y/M,   z̈ + 2ω ẋ + ω²(τ−1)(z−R) = F_z/M,   τ = R³/ρ³
// Tether (MODEL.md §3, eq. 11–12): ξ = (l − l0)/l0, ξ̇ = (l̇ l0 − l l̇0)/l0², T = max(0, EAξ + cAξ̇) if ξ > 0 else 0.
#include <nlohmann/json.hpp>

#include <string>

#include "dtes/deployment/model.hpp"
#include "dtes/deployment/stability.hpp"
#include "dtes/json_reader.hpp"
#include "dtes/mission_common.hpp"
#include "dtes/report.hpp"

namespace dtes::deployment {

// Reads the mission's /deployment object (ends with finish()). `mission_dir` resolves a law table's "file".
// The documented signature (modules/README.md). Parsed before the rest of Common (its law fixes the deployed length
// Common takes): it reads only common.mission_dir, against which a table law's "file" resolves.
Settings parse_settings(JsonObject& section, const Common& common);
// The bounds run() and run_stability() would meet mid-run, checked before any computation (InputError naming the
// field): the on-station record count (on_station_s with E), the stability maps' horizon_s and law kind (when
// `stability_maps`), the bead model's tether mass and tether model. Called by the mission loader after parsing.
void check_run_bounds(const Settings& s, const Common& common, bool stability_maps);
// The length the deployment puts on station, for parse_common (every other analysis uses it), with its JSON path.
DeployedLength deployed_length(const Settings& s);
nlohmann::json to_json(const Result& r);  // the "deployment" member of `dtes deploy --json`
nlohmann::json to_json(const LinearTheory& lt);  // deployment.linear_theory
nlohmann::json to_json(const Verdict& v);         // deployment.verdict: level, reasons, every check
nlohmann::json to_json(const VerdictCriteria& c);  // deployment.verdict_criteria
// "nominal", or "marginal: slack_events (marginal); ..." — the level and every criterion not met.
std::string verdict_summary(const Verdict& v);
// A criterion's key (final_libration, as in the JSON and /deployment/verdict) as prose: "final libration".
std::string verdict_criterion_prose(const std::string& key);
// Time series with header row (t_s, x1_m, z1_m, x2_m, z2_m, vx1_m_s, vz1_m_s, vx2_m_s, vz2_m_s, free_length_m,
// length_m, tension_N, theta_rad); 3-D adds y1_m, y2_m, vy1_m_s, vy2_m_s, phi_rad at the end.
std::string time_series_csv(const Result& r);
void add_report_section(report::Document& doc, const Common& common, const Settings& s, const Result& r);
// The closed-loop part of the Deployment section (law, actuator limits, linear theory) and the flight comparison.
void add_closed_loop_report(report::Section& sec, const Settings& s, const Result& r);
// Flight facts against the model's numbers (run() fills Result::flight_comparison with this).
std::vector<FlightComparison> compare_with_flight(const ObservedDeployment& ob, const Result& r);

}  // namespace dtes::deployment
