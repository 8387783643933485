// `--set /json/pointer=VALUE` (apply_override, json_reader.hpp), split from json_reader.cpp.
#include <fmt/format.h>

#include <charconv>
#include <string>
#include <vector>

#include "dtes/input_wording.hpp"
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
  using wording::Input;
  // Each refusal names the --set (the Python module's set["PTR"]) as its source: what() is "--set PTR: WHY", and a
  // caller that writes the field for another input (a sweep's point) can say WHY under that input's name.
  auto refuse = [](const std::string& subject, const std::string& why) { return InputError(subject, "", why); };
  auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0 || assignment[0] != '/')
    throw refuse(wording::entry(Input::set, assignment),
                 wording::pick("expected /json/pointer=VALUE",
                               "expected a JSON pointer as the key (\"/section/field\", e.g. \"/tether/diameter_m\")"));
  std::string ptr = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  if (!is_json_pointer(ptr)) throw refuse(wording::entry(Input::set, assignment), not_a_json_pointer(ptr));
  const std::string field = wording::field(Input::set, ptr);
  const json::json_pointer p(ptr);
  json v;
  if (detail::json_too_deep_at(value) != std::string::npos)
    throw refuse(field, fmt::format("the value is nested deeper than {} arrays/objects", kMaxJsonDepth));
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
        throw refuse(field, fmt::format("the mission has no section {} ({} fills in objects inside a section; add the "
                                        "section to the mission file)", walked.to_string(), wording::name(Input::set)));
      if (!at->contains(*step)) (*at)[*step] = json::object();
      at = &(*at)[*step];
    } else if (at->is_array()) {
      std::size_t index = 0;
      if (!parse_index(*step, index) || index >= at->size())
        throw refuse(field, fmt::format("\"{}\" is not an index of the {}-element array {}", *step, at->size(), where));
      at = &(*at)[index];
    } else {
      throw refuse(field, fmt::format("{} is {} in the mission, not an object or array", where, describe(*at)));
    }
  }
  if (!(at->is_object() || at->is_array()))
    throw refuse(field, fmt::format("{} is {} in the mission, not an object or array",
                                    parent.to_string().empty() ? "/" : parent.to_string(), describe(*at)));
  json& target = *at;
  if (target.is_array()) {
    // An array element must exist already (no silent null padding); "null" removes it.
    const std::string& token = p.back();
    std::size_t index = 0;
    if (!parse_index(token, index) || index >= target.size())
      throw refuse(field, fmt::format("\"{}\" is not an index of the {}-element array {}", token, target.size(),
                                      parent.to_string()));
    if (v.is_null()) target.erase(index);
    else target[index] = std::move(v);
    return;
  }
  // "PTR=null" removes the field, so that an alternative key can be given instead; a field that is not there is
  // a typo to say, not a removal to skip (--set /deployment/stabilty=null would leave the maps running).
  if (v.is_null() && !target.contains(p.back()))
    throw refuse(wording::entry(Input::set, ptr + "=null"), fmt::format("the mission has no field {} to remove", ptr));
  if (v.is_null()) target.erase(p.back());
  else target[p.back()] = std::move(v);
}

}  // namespace dtes
