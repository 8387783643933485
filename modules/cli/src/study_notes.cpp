// What a study's figures say of its headline columns beside the CSV's numbers (AnalysisDescriptor::column_notes):
// the swept mission's own notes, checked against the missions of its points, so that a basis or a limit that a
// swept or dispersed field moves is not stated as if it held at every point.
#include <algorithm>

#include "dtes/cli/registry.hpp"
#include "dtes/cli/sweep.hpp"
#include "sweep_grid.hpp"

namespace dtes::cli {

namespace {

// Grid points whose missions are compared with the swept mission's own (every one of a trade up to this many), and
// samples of a dispersion's first grid point (its inputs are drawn the same way at every point).
constexpr std::size_t kGridPointsChecked = 1024, kSamplesChecked = 16;

std::vector<std::pair<std::string, ColumnNotes>> notes_of(const Mission& m) {
  std::vector<std::pair<std::string, ColumnNotes>> out;
  for (const auto& d : analysis_registry())
    if (d.column_notes && d.present && d.present(m))
      for (auto& n : d.column_notes(m)) out.push_back(std::move(n));
  return out;
}

}  // namespace

StudyNotes study_notes(const nlohmann::json& mission, const std::string& source, const std::string& mission_dir,
                       const SweepSpec& spec) {
  StudyNotes out;
  for (auto& [column, n] : notes_of(parse_mission(mission, source, mission_dir))) out[column].notes = std::move(n);
  if (out.empty()) return out;
  std::size_t grid = 1;
  for (const auto& a : spec.axes) grid *= a.values.size();
  const std::size_t per_grid = spec.dispersion.active() ? spec.dispersion.samples : 1;
  std::vector<std::size_t> points;
  for (std::size_t g = 0; g < std::min(grid, kGridPointsChecked); ++g) points.push_back(g * per_grid);
  for (std::size_t j = 1; j < std::min(per_grid, kSamplesChecked); ++j) points.push_back(j);
  const detail::PointMissions point_mission(mission, source, mission_dir, spec);
  for (std::size_t p : points)
    for (const auto& [column, n] : notes_of(point_mission(p, nullptr))) {
      const auto own = out.find(column);
      if (own == out.end()) continue;
      StudyColumnNotes& s = own->second;
      s.basis_varies = s.basis_varies || n.basis != s.notes.basis || n.basis_detail != s.notes.basis_detail;
      s.limits_vary = s.limits_vary || n.limits != s.notes.limits;
    }
  return out;
}

}  // namespace dtes::cli
