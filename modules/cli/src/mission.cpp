#include <fmt/format.h>

#include <filesystem>
#include <regex>

#include "dtes/cli/mission.hpp"
#include "dtes/error.hpp"

namespace dtes::cli {

namespace {
std::string prefixed(const std::string& source, const std::string& msg) {
  // Messages that already carry FILE:LINE (malformed JSON, tables) keep it; JSON paths get the mission file name.
  static const std::regex file_line(R"(^[^\s:]+:[0-9]+:)");
  return msg.rfind(source + ":", 0) == 0 || std::regex_search(msg, file_line) ? msg : source + ": " + msg;
}
}  // namespace

Mission parse_mission(nlohmann::json document, const std::string& source, const std::string& mission_dir) {
  Mission m;
  m.source = source;
  m.document = std::move(document);
  try {
    JsonObject root(m.document, "");
    // The deployment law fixes the deployed length every other analysis uses, so it is parsed first.
    std::optional<double> final_length;
    if (auto d = root.optional_object("deployment")) {
      m.deployment = deployment::parse_settings(*d, mission_dir);
      m.stability = d->has("stability");
      final_length = deployment::final_length_m(*m.deployment);
    }
    m.common = parse_common(root, final_length ? &*final_length : nullptr);
    m.common.mission_dir = mission_dir;
    if (auto s = root.optional_object("debris")) m.debris = debris::parse_settings(*s, m.common);
    if (auto s = root.optional_object("survivability")) m.survivability = survivability::parse_settings(*s, m.common);
    if (auto s = root.optional_object("lifetime")) m.lifetime = lifetime::parse_settings(*s, m.common);
    if (m.survivability && !m.survivability->cuts_per_strand_per_day && !m.debris)
      throw InputError("/survivability/cuts_per_strand_per_day: missing required field (the mission has no /debris "
                       "section to compute it from)");
    root.finish();
  } catch (const InputError& e) {
    throw InputError(prefixed(source, e.what()));
  }
  return m;
}

Mission load_mission(const std::string& file, const std::vector<std::string>& overrides) {
  nlohmann::json doc = read_json_file(file);
  for (const auto& o : overrides) apply_override(doc, o);
  return parse_mission(std::move(doc), file, std::filesystem::path(file).parent_path().string());
}

}  // namespace dtes::cli
