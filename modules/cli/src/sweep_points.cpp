// The points of a sweep: the checks of the grid that need no run, and each point's mission document (the base with
// its swept and sampled fields written, parsed and validated) with its input cells.
#include <fmt/format.h>

#include <cmath>

#include "dtes/error.hpp"
#include "dtes/input_wording.hpp"
#include "dtes/json_reader.hpp"
#include "sweep_grid.hpp"

namespace dtes::cli::detail {

std::size_t checked_grid_size(const SweepSpec& s) {
  using wording::Input;
  for (std::size_t a = 0; a < s.axes.size(); ++a)
    for (std::size_t b = a + 1; b < s.axes.size(); ++b)
      if (s.axes[a].pointer == s.axes[b].pointer)
        throw InputError(wording::field(Input::vary, s.axes[a].pointer), "",
                         "given twice (each field can be one axis of the grid)");
  const SampleDesign& ds = s.dispersion;
  for (std::size_t a = 0; a < ds.inputs.size(); ++a) {
    for (std::size_t b = a + 1; b < ds.inputs.size(); ++b)
      if (ds.inputs[a].pointer == ds.inputs[b].pointer)
        throw InputError(wording::field(Input::sample, ds.inputs[a].pointer), "", "given twice");
    for (const auto& ax : s.axes)
      if (ax.pointer == ds.inputs[a].pointer)
        throw InputError(wording::field(Input::sample, ax.pointer), "",
                         fmt::format("also a {} axis (a field is swept or dispersed, not both)",
                                     wording::name(Input::vary)));
  }
  if (ds.active() != !ds.inputs.empty())
    throw InputError(ds.active() ? wording::pick("--samples: give the dispersed inputs with --sample PTR=DIST",
                                                 "sample: no input to draw: give {json_pointer: \"DIST\"}")
                                 : wording::pick("--sample: give the number of samples with --samples N",
                                                 "samples: give the number of samples"));
  const std::size_t total = grid_size(s);
  if (total > kMaxSweepPoints)
    throw InputError(wording::name(Input::vary), "",
                     fmt::format("the grid has {} points, more than {}: {}", total, kMaxSweepPoints,
                                 wording::pick("split it with --shard or a coarser grid",
                                               "split it over several calls (part of an axis's values in each) or "
                                               "give a coarser grid")));
  return total;
}

Mission PointMissions::operator()(std::size_t p, SweepRow* in) const {
  nlohmann::json doc = base_;
  if (in) in->emplace_back("point", std::to_string(p));
  const std::vector<std::size_t> idx = grid_index(p / per_grid_point_, s_.axes);
  std::string where;
  auto set_field = [&](wording::Input input, const std::string& ptr, double v) {
    // Integers stay integers so integer fields (knots, strands) validate.
    const nlohmann::json jv = (std::floor(v) == v && std::abs(v) < 9e15) ? nlohmann::json(static_cast<long long>(v))
                                                                           : nlohmann::json(v);
    try {
      apply_override(doc, fmt::format("{}={}", ptr, jv.dump()));
    } catch (const InputError& e) {
      // The field is an axis's or a draw's, not a set's: named by its input (--vary PTR, --sample PTR; vary["PTR"]
      // in Python), not as the --set that apply_override words it as.
      throw InputError(wording::field(input, ptr), "", fmt::format("sweep point {}: {}", p, e.message()));
    }
    where += fmt::format("{}{}={:.10g}", where.empty() ? "" : ", ", ptr, v);
    if (in) in->emplace_back(ptr, swept_cell(v));
  };
  for (std::size_t k = 0; k < s_.axes.size(); ++k)
    set_field(wording::Input::vary, s_.axes[k].pointer, s_.axes[k].values[idx[k]]);
  if (s_.dispersion.active()) {
    const std::size_t j = p % per_grid_point_;
    if (in) in->emplace_back("sample", std::to_string(j));
    for (std::size_t k = 0; k < s_.dispersion.inputs.size(); ++k)
      set_field(wording::Input::sample, s_.dispersion.inputs[k].pointer, plan_.value(j, k));
  }
  try {
    return parse_mission(std::move(doc), source_, dir_);
  } catch (const InputError& e) {
    // A field an axis wrote (or one below it) is that --vary's value, not the mission file's.
    for (std::size_t k = 0; k < s_.axes.size(); ++k) {
      const std::string& ptr = s_.axes[k].pointer;
      if (e.structured() && (e.location() == ptr || e.location().rfind(ptr + "/", 0) == 0))
        throw InputError(k < s_.vary_specs.size() ? wording::entry(wording::Input::vary, s_.vary_specs[k])
                                                  : wording::field(wording::Input::vary, ptr),
                         e.location(),
                         fmt::format("sweep point {} ({}): {}", p, where, e.message()));
    }
    // A field a --sample drew: that --sample's value; a continuous draw of an integer field says how to sample one.
    for (const DispersedInput& d : s_.dispersion.inputs) {
      if (!e.structured() || e.location() != d.pointer) continue;
      const bool fraction = d.distribution.kind != DistributionKind::choice &&
                            e.message().find("expected an integer") != std::string::npos;
      throw InputError(wording::entry(wording::Input::sample, d.spec), e.location(),
                       fmt::format("sweep point {} ({}): {}{}", p, where, e.message(),
                                   fraction ? " (a continuous distribution draws fractions: sample an integer field "
                                              "with choice:[a,b,c])"
                                            : ""));
    }
    throw InputError(fmt::format("sweep point {} ({}): {}", p, where, e.what()));
  }
}

}  // namespace dtes::cli::detail
