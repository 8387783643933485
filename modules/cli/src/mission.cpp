#include <fmt/format.h>

#include <filesystem>

#include "dtes/cli/mission.hpp"
#include "dtes/error.hpp"

namespace dtes::cli {

namespace {
std::string prefixed(const std::string& source, const std::string& msg) {
  // Messages that already carry FILE:LINE (malformed JSON, tables) keep it; JSON paths get the mission file name.
  return msg.rfind(source + ":", 0) == 0 || msg.find(".csv:") != std::string::npos ? msg : source + ": " + msg;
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
      std::optional<JsonObject> stab;
      m.deployment = deployment::parse_settings(*d);
      final_length = deployment::final_length_m(*m.deployment);
    }
    m.common = parse_common(root, final_length ? &*final_length : nullptr);
    m.common.mission_dir = mission_dir;
    if (m.deployment && m.deployment->stability) m.stability = *m.deployment->stability;
    if (auto s = root.optional_object("debris")) m.debris = debris::parse_settings(*s, m.common);
    if (auto s = root.optional_object("survivability")) m.survivability = survivability::parse_settings(*s, m.common);
    if (auto s = root.optional_object("lifetime")) m.lifetime = lifetime::parse_settings(*s, m.common);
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
