#pragma once
// What the /deployment/law fields mean: the doc strings the law parsers register where they read each field
// (JsonObject's trailing Doc, dtes/schema_doc.hpp). `dtes help schema`, the README tables and
// schema/dtes-mission.schema.json are generated from them. Here: the keys several kinds share; a key of one
// open-loop kind has its doc in that kind's source (src/law_<kind>.cpp), the /deployment/law doc is made from the
// registrations (settings.cpp).
#include "dtes/schema_doc.hpp"

namespace dtes::deployment::doc {

inline const Doc kind{"the law; its keys are listed with their kind"};
inline const Doc initial_length_m{"tether length at t = 0 (every law)"};
inline const Doc exit_velocity_m_s{"v₀, the constant exit velocity before the brake"};
inline const Doc final_length_m{"l_f, the deployed length (initial < brake < final)"};
inline const Doc brake_length_m{"l₁, where the braking starts: t₁ = (l₁ − l_init)/v₀, t₂ = t₁ + 2(l_f − l₁)/v₀",
                                "this or `brake_distance_m`"};
inline const Doc brake_distance_m{"l_f − l₁, the brake point before the stop (keeps the braking the same when a trade "
                                  "study varies the final length)", "this or `brake_length_m`"};
inline const Doc reference_length_m{"the length the controller deploys to"};
inline const Doc gain_length{"the length gain (tension control: a > 3 for stability)"};
inline const Doc gain_rate{"the rate gain b > 0"};
inline const Doc gain_angle{"the libration-angle gain (unstable gains are an error naming the gain)"};
inline const Doc gain_angle_rate{"the libration-rate gain"};
inline const Doc deployment_time_s{"how long the deployment runs"};
inline const Doc min_tension_N{"the least tension the controller commands"};
inline const Doc max_reel_speed_m_s{"the reel's speed limit"};
inline const Doc tension_loop_time_s{"time constant of the tension loop"};
inline const Doc note{"free text carried into the report (assumptions)"};
inline const Doc reference{"the open-loop law the controller tracks (any open-loop kind)"};
inline const Doc deployer{"the barberpole deployer: brake e^(2πμn)(T₀ + Cρv²g(L))", "none (`passive_deployer`: required)"};
inline const Doc brake_schedule{"brake turns n: a number, or [[paid_out_length_m, turns], ...] with increasing lengths",
                                "", "a number or an array of pairs"};
inline const Doc spool_length_m{"tether wound on the spool"};
inline const Doc friction_coefficient{"μ of the brake post"};
inline const Doc static_tension_N{"T₀, the spool's static tension"};
inline const Doc dynamic_coefficient{"C of the aerodynamic-like term Cρv²"};
inline const Doc linear_density_kg_m{"ρ of the wound tether", "from /tether (0: the tether's)"};
inline const Doc core_radius_ratio_squared{"(core radius / full spool radius)²: g(L) of the unwinding"};
inline const Doc brake_turns_max{"the most brake turns the schedule may ask"};
inline const Doc observed{"flight facts: the report prints flight, model and difference"};
inline const Doc max_libration_deg{"the flight's largest libration after deployment, compared with the model's "
                                   "(informs the verdict's final_libration)"};
inline const Doc final_speed_m_s{"the flight's exit speed at the end of deployment (informs spool_exhaustion)"};
inline const Doc swing_deg{"the flight's swing angle at the end of deployment (informs final_libration)"};
inline const Doc observed_value{"the flight's figure, in the quantity's unit", "this or `upper_bound`"};
inline const Doc observed_tolerance{"± the precision the source states for the figure (same unit; \"within ~20 m\": "
                                    "20); the table says whether the model lies within it", "none stated"};
inline const Doc observed_upper_bound{"the source's \"less than\" figure (\"< 4°\": 4); the table says whether the "
                                      "model meets it", "this or `value`"};
inline const Doc observed_reading{"how the precision was read from the source's words (printed under the table)"};
inline const Doc source{"where the flight facts come from"};
inline const Doc outcome{"the flight in the verdict's terms, compared with the model's verdict on the criteria the "
                         "flight informs (MODEL.md §6.1)"};
inline const Doc outcome_basis{"why the flight is judged so"};
inline const Doc outcome_informs{"verdict criteria (/deployment/verdict keys: final_libration, recontact, ...) the "
                                 "outcome speaks for beyond those its quantities measure; the model's other criteria "
                                 "not met are reported as not observed in flight", "none"};

}  // namespace dtes::deployment::doc
