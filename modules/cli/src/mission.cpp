#include <fmt/format.h>

#include <filesystem>
#include <limits>

#include "dtes/cli/mission.hpp"
#include "dtes/cli/registry.hpp"
#include "dtes/cli/schema_help.hpp"
#include "dtes/error.hpp"
#include "dtes/input_wording.hpp"

namespace dtes::cli {

Mission parse_mission(nlohmann::json document, const std::string& source, const std::string& mission_dir) {
  use_described_keys_for_suggestions();  // unknown keys: "did you mean" from the described schema
  Mission m;
  m.source = source;
  m.document = std::move(document);
  m.common.mission_dir = mission_dir;
  const auto& registry = analysis_registry();
  // Without an ErrorCollector (every run command) the first error throws; under one (dtes validate) each section
  // is checked on its own (check_part) and every section's first error is recorded.
  ErrorCollector* collector = ErrorCollector::active();
  auto errors = [&] { return collector ? collector->errors().size() : std::size_t{0}; };
  try {
    JsonObject root(m.document, "");
    // Analyses that may fix the deployed length come first; the common parts take that length from them.
    std::optional<DeployedLength> deployed;
    for (const auto& d : registry)
      if (d.parse_before_common) {
        const bool ok = check_part([&] {
          d.parse(m, root);
          if (d.deployed_length && !deployed) deployed = d.deployed_length(m);
        });
        // A section that fixes the length but could not be read: the tether is checked without comparing lengths
        // (NaN compares unequal to nothing), rather than asking for /tether/length_m.
        if (!ok && d.deployed_length && !deployed && root.has(d.section.substr(1)))
          deployed = DeployedLength{std::numeric_limits<double>::quiet_NaN(), d.section};
      }
    m.common = parse_common(root, deployed);
    m.common.mission_dir = mission_dir;
    // The other analyses read the orbit, the bodies and the tether, and the cross-section checks read every
    // section: after an error above they are not checked (they would report its consequences, not new errors).
    if (errors() > 0) {
      for (const auto& d : registry)
        if (!d.parse_before_common && root.has(d.section.substr(1))) m.unchecked_sections.push_back(d.section);
      return m;
    }
    for (const auto& d : registry)
      if (!d.parse_before_common) check_part([&] { d.parse(m, root); });
    check_part([&] { root.finish(); });
    if (errors() > 0) return m;
    for (const auto& d : registry)
      if (d.validate) check_part([&] { d.validate(m); });
  } catch (const InputError& e) {
    // Errors name a JSON path of this file (or their own file:line, which they keep).
    throw e.in_source(source);
  }
  return m;
}

MissionCheck check_mission(const std::string& file, const std::vector<std::string>& overrides) {
  MissionCheck check;
  nlohmann::json doc = read_mission_document(file);  // malformed JSON: one error, thrown
  for (const auto& o : overrides) apply_override(doc, o);
  ErrorCollector collector;
  try {
    Mission m = parse_mission(std::move(doc), file, std::filesystem::path(file).parent_path().string());
    check.unchecked_sections = m.unchecked_sections;
    if (collector.errors().empty()) check.mission = std::move(m);
  } catch (const InputError& e) {
    check.errors.push_back(blame_overrides(e, file, overrides));
  }
  for (const auto& e : collector.errors()) check.errors.push_back(blame_overrides(e.in_source(file), file, overrides));
  return check;
}

Mission load_mission(const std::string& file, const std::vector<std::string>& overrides) {
  nlohmann::json doc = read_mission_document(file);
  for (const auto& o : overrides) apply_override(doc, o);
  try {
    return parse_mission(std::move(doc), file, std::filesystem::path(file).parent_path().string());
  } catch (const InputError& e) {
    throw blame_overrides(e, file, overrides);
  }
}

std::optional<std::size_t> blamed_override(const InputError& e, const std::string& file,
                                           const std::vector<std::string>& overrides) {
  // Only an error about a JSON path of the mission itself can be an override's (a table keeps its own file:line).
  if (!e.structured() || e.source() != file || e.location().empty() || e.location().front() != '/') return {};
  auto pointer_of = [&](std::size_t i) { return overrides[i].substr(0, overrides[i].find('=')); };
  for (std::size_t i = overrides.size(); i-- > 0;) {
    const std::string ptr = pointer_of(i);
    if (e.location() == ptr || e.location().rfind(ptr + "/", 0) == 0) return i;
  }
  // An error at an object a --set created on its way to the field (--set /tether/typo/x=1 makes /tether/typo, whose
  // "unknown key" the file does not have): the last --set under it, when the file itself has no such field. The
  // file is read again only here, on the way to the message.
  std::optional<std::size_t> under;
  for (std::size_t i = overrides.size(); i-- > 0 && !under;)
    if (pointer_of(i).rfind(e.location() + "/", 0) == 0) under = i;
  if (!under) return {};
  try {
    const nlohmann::json file_doc = read_mission_document(file);
    if (file_doc.contains(nlohmann::json::json_pointer(e.location()))) return {};
  } catch (const std::exception&) {
    return {};
  }
  return under;
}

InputError blame_overrides(const InputError& e, const std::string& file, const std::vector<std::string>& overrides) {
  const auto i = blamed_override(e, file, overrides);
  return i ? InputError(wording::entry(wording::Input::set, overrides[*i]), e.location(), e.message()) : e;
}

}  // namespace dtes::cli
