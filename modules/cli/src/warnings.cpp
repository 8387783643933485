// The report's Warnings (issue #15): what a reader must see before the numbers, each with a code, a sentence with
// the numbers, and the mission's JSON path it concerns. Gathered from every analysis that ran (each descriptor's
// `warnings`, src/analyses/); the same list goes to the report's Warnings section and to the JSON (`warnings`).
#include <fmt/format.h>

#include "dtes/cli/registry.hpp"

namespace dtes::cli {

std::vector<report::Warning> mission_warnings(const Mission& m, const Results& r) {
  std::vector<report::Warning> w;
  const Common& c = m.common;
  // The mission's own (no analysis's result needed) first, then each analysis's, in report order.
  if (c.tether.strands == 1 && c.tether.knots > 0)
    w.push_back({"knots_on_single_strand",
                 fmt::format("{} on a single strand: knots join strands, so with one strand they add no "
                             "redundancy (survival is the single strand's)", report::count_of(c.tether.knots, "knot")),
                 "/tether/knots"});
  for (const auto& d : analysis_registry())
    if (d.warnings) d.warnings(m, r, w);
  return w;
}

}  // namespace dtes::cli
