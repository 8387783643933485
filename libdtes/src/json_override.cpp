// `--set /json/pointer=VALUE` (apply_override, json_reader.hpp), split from json_reader.cpp.
#include <fmt/format.h>

#include <charconv>
#include <string>
#include <vector>

#include "dtes/json_reader.hpp"

namespace dtes {

using nlohmann::json;

namespace detail {
std::size_t json_too_deep_at(const std::string& text);  // json_reader.cpp
}

namespace {
// An array index as RFC 6901 writes it: decimal digits, no leading zero ("01" is not an index).
bool parse_index(const std::string& token, std::size_t& index) {
  if (token.empty() || (token.size() > 1 && token[0] == '0')) return false;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), index);
  return ec == std::errc() && end == token.data() + token.size();
}
}  // namespace

bool is_json_pointer(std::string_view text) {
  if (!text.empty() && text[0] != '/') return false;
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '~' && (i + 1 == text.size() || (text[i + 1] != '0' && text[i + 1] != '1'))) return false;
  return true;
}

std::string not_a_json_pointer(std::string_view text) {
  return fmt::format("{} is not a JSON pointer (it starts with \"/\", and \"~\" is written \"~0\", \"/\" in a key "
                     "\"~1\"); e.g. /tether/diameter_m", text);
}

void apply_override(json& doc, const std::string& assignment) {
  auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0 || assignment[0] != '/')
    throw InputError(fmt::format("--set {}: expected /json/pointer=VALUE", assignment));
  std::string ptr = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  if (!is_json_pointer(ptr))
    throw InputError(fmt::format("--set {}: {}", assignment, not_a_json_pointer(ptr)));
  const json::json_pointer p(ptr);
  json v;
  if (detail::json_too_deep_at(value) != std::string::npos)
    throw InputError(fmt::format("--set {}: the value is nested deeper than {} arrays/objects", ptr, kMaxJsonDepth));
  try {
    v = json::parse(value);
  } catch (const json::exception&) {
    v = value;  // not JSON (or a number out of range): taken as a string; validation rejects it where a number is due
  }
  const json::json_pointer parent = p.parent_pointer();
  // Walk to the parent, creating the objects a section leaves out (a defaulted sub-object: the reader fills in its
  // other fields); never through a number, string or missing array element.
  json* at = &doc;
  json::json_pointer walked;
  std::vector<std::string> steps;
  for (json::json_pointer q = parent; !q.empty(); q = q.parent_pointer()) steps.push_back(q.back());
  for (auto step = steps.rbegin(); step != steps.rend(); ++step) {
    const std::string where = walked.to_string().empty() ? "/" : walked.to_string();
    walked /= *step;
    if (at->is_object()) {
      // A section the mission does not have is not created: that would switch on an analysis the mission leaves out.
      if (!at->contains(*step) && at == &doc)
        throw InputError(fmt::format("--set {}: the mission has no section {} (--set fills in objects inside a "
                                     "section; add the section to the mission file)", ptr, walked.to_string()));
      if (!at->contains(*step)) (*at)[*step] = json::object();
      at = &(*at)[*step];
    } else if (at->is_array()) {
      std::size_t index = 0;
      if (!parse_index(*step, index) || index >= at->size())
        throw InputError(fmt::format("--set {}: \"{}\" is not an index of the {}-element array {}", ptr, *step,
                                     at->size(), where));
      at = &(*at)[index];
    } else {
      throw InputError(fmt::format("--set {}: {} is {} in the mission, not an object or array", ptr, where,
                                   describe(*at)));
    }
  }
  if (!(at->is_object() || at->is_array()))
    throw InputError(fmt::format("--set {}: {} is {} in the mission, not an object or array", ptr,
                                 parent.to_string().empty() ? "/" : parent.to_string(), describe(*at)));
  json& target = *at;
  if (target.is_array()) {
    // An array element must exist already (no silent null padding); "null" removes it.
    const std::string& token = p.back();
    std::size_t index = 0;
    if (!parse_index(token, index) || index >= target.size())
      throw InputError(fmt::format("--set {}: \"{}\" is not an index of the {}-element array {}", ptr, token,
                                   target.size(), parent.to_string()));
    if (v.is_null()) target.erase(index);
    else target[index] = std::move(v);
    return;
  }
  // "PTR=null" removes the field, so that an alternative key can be given instead; a field that is not there is
  // a typo to say, not a removal to skip (--set /deployment/stabilty=null would leave the maps running).
  if (v.is_null() && !target.contains(p.back()))
    throw InputError(fmt::format("--set {}=null: the mission has no field {} to remove", ptr, ptr));
  if (v.is_null()) target.erase(p.back());
  else target[p.back()] = std::move(v);
}

}  // namespace dtes
