#pragma once
// Results renamed after they were published (issue #25 item 6: the per-period survival model was "paper"). A name
// given as input under its old spelling (a sweep column, a JSON pointer into the results, an optimization's result)
// is an error that names the new one: never an alias, never a silently missing column.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace dtes {

// The new spelling of `name` when it names a renamed result or lies below one, else nullopt:
// "survivability.paper.mission_survival" -> "survivability.per_period.mission_survival", and the same JSON pointers.
inline std::optional<std::string> renamed_result(const std::string& name) {
  static constexpr std::array<std::pair<std::string_view, std::string_view>, 6> kRenamed = {{
      {"survivability.paper", "survivability.per_period"},
      {"/survivability/paper", "/survivability/per_period"},
      {"survivability.survival_vs_knots.paper", "survivability.survival_vs_knots.per_period"},
      {"/survivability/survival_vs_knots/paper", "/survivability/survival_vs_knots/per_period"},
      {"survivability.survival_vs_time.paper", "survivability.survival_vs_time.per_period"},
      {"/survivability/survival_vs_time/paper", "/survivability/survival_vs_time/per_period"},
  }};
  for (const auto& [old_name, new_name] : kRenamed) {
    if (name.compare(0, old_name.size(), old_name) != 0) continue;
    const char next = name.size() > old_name.size() ? name[old_name.size()] : '\0';
    if (next == '\0' || next == '.' || next == '/') return std::string(new_name) + name.substr(old_name.size());
  }
  return std::nullopt;
}

// "survivability.paper.mission_survival was renamed: did you mean survivability.per_period.mission_survival?"
inline std::string renamed_result_message(const std::string& name, const std::string& new_name) {
  return name + " was renamed (the per-period model's results are survivability.per_period.*): did you mean " +
         new_name + "?";
}

}  // namespace dtes
