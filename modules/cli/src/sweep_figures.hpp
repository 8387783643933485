#pragma once
// The figures of a sweep's "Trade study" section (sweep_figures.cpp), built by sweep_section (sweep.cpp).
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "dtes/cli/sweep.hpp"
#include "dtes/report.hpp"

namespace dtes::cli::detail {

// Whether a sweep gets contour maps: `slices` maps per headline result (0: none), and the sentence saying so.
struct MapPlan {
  std::size_t slices = 0;
  std::string note;  // empty: one swept field (nothing to map)
};
MapPlan plan_maps(const SweepSpec& s, const SweepTable& t);
// Filled contour maps of each headline result over the first two swept fields (ids sweep_map_N), when plan_maps
// allows them and every grid point has its row; the design point from `mission` (null: none).
std::vector<report::Figure> contour_figures(const SweepSpec& s, const SweepTable& t, const nlohmann::json& mission,
                                            const std::vector<std::string>& main_figures, const StudyNotes& notes = {});
// Carpets: each headline result against each of the first two swept fields (ids sweep_N), the design value marked.
// Both state a column's basis (`notes`, study_notes) under the title and in the caption.
std::vector<report::Figure> carpet_figures(const SweepSpec& s, const SweepTable& t, const nlohmann::json& mission,
                                           const std::vector<std::string>& main_figures, const StudyNotes& notes = {});

// The dispersion report's figures (dispersion_figures.cpp), from its summary (dispersion_summary()) alone, for the
// first grid point: the empirical CDF of each headline result with its success threshold (ids distribution_N); the
// success probability of each criterion with its Wilson interval (success_1; none without criteria); Spearman ρ
// of each input with each headline result, inputs named on the axis, the 95 % band of independence marked
// (tornado_N).
std::vector<report::Figure> distribution_figures(const nlohmann::json& summary, const std::vector<std::string>& headline,
                                                 const StudyNotes& notes = {});
std::optional<report::Figure> success_figure(const nlohmann::json& summary);
std::vector<report::Figure> tornado_figures(const nlohmann::json& summary, const std::vector<std::string>& headline);
// "x=1, y=2": a summary group's grid point by its swept values ("all samples" without a grid).
std::string grid_point_name(const nlohmann::json& group);

}  // namespace dtes::cli::detail
