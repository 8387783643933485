// The registry: one descriptor per analysis of dtes/cli/analysis_list.hpp, in its order. Adding an analysis:
// modules/cli/README.md, "Adding an analysis" (nothing here).
#include "dtes/cli/registry.hpp"

#include <fmt/format.h>

namespace dtes::cli {

namespace {
AnalysisDescriptor registered(AnalysisDescriptor d, Analysis id, const char* name) {
  d.id = id;
  d.name = name;
  return d;
}
}  // namespace

const std::vector<AnalysisDescriptor>& analysis_registry() {
  // Report order: deployment first (it fixes the deployed length), survivability after debris (its input).
#define DTES_CLI_REGISTERED(name, section_type, result_type) registered(name##_descriptor(), Analysis::name, #name),
  static const std::vector<AnalysisDescriptor> registry = {DTES_CLI_ANALYSES(DTES_CLI_REGISTERED)};
#undef DTES_CLI_REGISTERED
  return registry;
}

const AnalysisDescriptor& descriptor(Analysis a) {
  for (const auto& d : analysis_registry())
    if (d.id == a) return d;
  throw std::logic_error("analysis missing from the registry");
}

const AnalysisDescriptor* descriptor_by_name(const std::string& name) {
  for (const auto& d : analysis_registry())
    if (d.name == name) return &d;
  return nullptr;
}

std::string analysis_names(const char* last_separator) {
  const auto& all = analysis_registry();
  std::string out;
  for (std::size_t i = 0; i < all.size(); ++i)
    out += (i == 0 ? "" : i + 1 == all.size() ? last_separator : ", ") + all[i].name;
  return out;
}

void require_section(bool present, const Mission& m, const std::string& section) {
  if (!present) throw InputError(m.source, section, "missing (this analysis needs that section)");
}

const char* name_of(Analysis a) { return descriptor(a).name.c_str(); }

std::optional<Analysis> analysis_from_name(const std::string& name) {
  if (const auto* d = descriptor_by_name(name)) return d->id;
  return std::nullopt;
}

std::vector<Analysis> available_analyses(const Mission& m) {
  std::vector<Analysis> out;
  for (const auto& d : analysis_registry())
    if (d.present(m)) out.push_back(d.id);
  return out;
}

}  // namespace dtes::cli
