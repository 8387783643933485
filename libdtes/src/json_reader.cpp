#include "dtes/json_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <set>
#include <utility>
#include <vector>
#include <limits>
#include <fstream>
#include <sstream>

#include "dtes/io.hpp"

namespace dtes {

using nlohmann::json;

std::string format_input_error(const std::string& source, const std::string& location, const std::string& message) {
  // A text position joins its file with ':' ("flux.csv:12:"); a JSON pointer is a field of the file ("m.json: /a:").
  const bool text_position = !location.empty() && location.front() != '/';
  std::string out = source;
  if (!location.empty()) out += source.empty() ? location : (text_position ? ":" : ": ") + location;
  return out.empty() ? message : out + ": " + message;
}

namespace {
// "NAME:LINE:" at the start of a bare message (NAME without blanks): the text of throw_file_error (io.cpp), which
// still builds a bare message; such an error already names its file.
bool begins_with_file_position(const std::string& msg) {
  const auto colon = msg.find(':');
  if (colon == std::string::npos || colon == 0 || msg.find_first_of(" \t\n") < colon) return false;
  std::size_t i = colon + 1;
  while (i < msg.size() && msg[i] >= '0' && msg[i] <= '9') ++i;
  return i > colon + 1 && i < msg.size() && msg[i] == ':';
}
}  // namespace

InputError InputError::at_line(std::string file, std::size_t line, std::string message, std::size_t column) {
  std::string where = column ? fmt::format("{}:{}", line, column) : fmt::format("{}", line);
  return InputError(std::move(file), std::move(where), std::move(message));
}

InputError InputError::in_source(const std::string& source) const {
  if (structured_) return source_.empty() ? InputError(source, location_, message_) : *this;
  if (message_.rfind(source + ":", 0) == 0 || begins_with_file_position(message_)) return *this;
  return InputError(source, "", message_);
}

namespace {
thread_local ErrorCollector* active_collector = nullptr;
}
ErrorCollector::ErrorCollector() : outer_(active_collector) { active_collector = this; }
ErrorCollector::~ErrorCollector() { active_collector = outer_; }
ErrorCollector* ErrorCollector::active() { return active_collector; }

bool check_part(const std::function<void()>& part) {
  try {
    part();
    return true;
  } catch (const InputError& e) {
    if (!active_collector) throw;
    active_collector->add(e);
    return false;
  }
}

namespace {
std::string escape_pointer_token(std::string_view key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}
}  // namespace

JsonObject::JsonObject(const json& j, std::string path) : j_(&j), path_(std::move(path)) {
  if (!j.is_object())
    throw InputError::at_pointer(path_.empty() ? "/" : path_, fmt::format("expected an object, got {}", describe(j)));
}

std::string JsonObject::path_of(std::string_view key) const { return path_ + "/" + escape_pointer_token(key); }

bool JsonObject::has(std::string_view key) const {
  asked_.insert(std::string(key));
  return j_->contains(std::string(key));
}

void JsonObject::fail(std::string_view key, const std::string& message) const {
  std::string text = message;
  // A required field that is missing because it is misspelt: name the misspelt key too (it is an unknown key, which
  // finish() would only report after this error).
  if (!key.empty() && message.rfind("missing required field", 0) == 0) {
    std::set<std::string, std::less<>> unread;
    for (auto it = j_->begin(); it != j_->end(); ++it)
      if (!used_.count(it.key())) unread.insert(it.key());
    if (const std::string near = closest_spelling(key, unread); !near.empty())
      text += fmt::format("; {} is an unknown key: did you mean {}?", path_of(near), key);
  }
  throw InputError::at_pointer(key.empty() ? (path_.empty() ? "/" : path_) : path_of(key), text);
}

const json* JsonObject::find(std::string_view key) {
  asked_.insert(std::string(key));
  auto it = j_->find(std::string(key));
  if (it == j_->end()) return nullptr;
  used_.insert(std::string(key));
  return &*it;
}

const json& JsonObject::get(std::string_view key) {
  const json* v = find(key);
  if (!v) fail(key, "missing required field");
  return *v;
}

static double to_number(const JsonObject& o, std::string_view key, const json& v, const Bound& b) {
  if (!v.is_number()) o.fail(key, fmt::format("expected {}, got {}", b.expected, describe(v)));
  double x = v.get<double>();
  if (!b.ok(x))
    o.fail(key, b.unit.empty() ? fmt::format("expected {}, got {}", b.expected, describe(v))
                               : fmt::format("expected {}, got {} {}{}", b.expected, x, b.unit,
                                             b.hint ? b.hint(x) : std::string()));
  return x;
}

double JsonObject::number(std::string_view key, const Bound& b) { return to_number(*this, key, get(key), b); }

double JsonObject::number_or(std::string_view key, double fallback, const Bound& b) {
  const json* v = find(key);
  return v ? to_number(*this, key, *v, b) : fallback;
}

std::optional<double> JsonObject::optional_number(std::string_view key, const Bound& b) {
  const json* v = find(key);
  if (!v) return std::nullopt;
  return to_number(*this, key, *v, b);
}

static long long to_integer(const JsonObject& o, std::string_view key, const json& v, long long lo, long long hi) {
  const std::string expected = fmt::format("an integer in [{}, {}]", lo, hi);
  auto bad = [&] { o.fail(key, fmt::format("expected {}, got {}", expected, describe(v))); };
  // Integers are compared as integers (a double would round above 2^53); a float counts only if it is whole and
  // exactly representable.
  if (v.is_number_unsigned()) {
    const auto u = v.get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(std::numeric_limits<long long>::max())) bad();
    const auto i = static_cast<long long>(u);
    if (i < lo || i > hi) bad();
    return i;
  }
  if (v.is_number_integer()) {
    const auto i = v.get<long long>();
    if (i < lo || i > hi) bad();
    return i;
  }
  if (!v.is_number()) bad();
  const double d = v.get<double>();
  if (!std::isfinite(d) || std::floor(d) != d || std::abs(d) > 9007199254740992.0) bad();
  const auto i = static_cast<long long>(d);
  if (i < lo || i > hi) bad();
  return i;
}

long long JsonObject::integer(std::string_view key, long long lo, long long hi) {
  return to_integer(*this, key, get(key), lo, hi);
}
long long JsonObject::integer_or(std::string_view key, long long fallback, long long lo, long long hi) {
  const json* v = find(key);
  return v ? to_integer(*this, key, *v, lo, hi) : fallback;
}

bool JsonObject::boolean_or(std::string_view key, bool fallback) {
  const json* v = find(key);
  if (!v) return fallback;
  if (!v->is_boolean()) fail(key, fmt::format("expected true or false, got {}", describe(*v)));
  return v->get<bool>();
}

std::string JsonObject::string(std::string_view key) {
  const json& v = get(key);
  if (!v.is_string()) fail(key, fmt::format("expected a string, got {}", describe(v)));
  return v.get<std::string>();
}

std::string JsonObject::string_or(std::string_view key, std::string fallback) {
  return has(key) ? string(key) : fallback;
}

std::string JsonObject::choice(std::string_view key, const std::vector<std::string>& options) {
  const json& v = get(key);
  std::string list;
  for (const auto& o : options) list += (list.empty() ? "\"" : ", \"") + o + "\"";
  if (!v.is_string()) fail(key, fmt::format("expected one of {}, got {}", list, describe(v)));
  std::string s = v.get<std::string>();
  for (const auto& o : options)
    if (o == s) return s;
  fail(key, fmt::format("expected one of {}, got {}", list, describe(v)));
}

std::string JsonObject::choice_or(std::string_view key, const std::vector<std::string>& options,
                                  std::string fallback) {
  return has(key) ? choice(key, options) : fallback;
}

std::vector<double> JsonObject::number_array(std::string_view key, const Bound& b, std::size_t min_size) {
  const json& v = get(key);
  if (!v.is_array() || v.size() < min_size)
    fail(key, fmt::format("expected an array of at least {} numbers, got {}", min_size, describe(v)));
  std::vector<double> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const json& e = v[i];
    if (!e.is_number() || !b.ok(e.get<double>()))
      throw InputError::at_pointer(fmt::format("{}/{}", path_of(key), i),
                                   fmt::format("expected {}, got {}", b.expected, describe(e)));
    out.push_back(e.get<double>());
  }
  return out;
}

std::vector<std::string> JsonObject::string_array(std::string_view key, std::size_t min_size) {
  const json& v = get(key);
  if (!v.is_array() || v.size() < min_size)
    fail(key, fmt::format("expected an array of at least {} strings, got {}", min_size, describe(v)));
  std::vector<std::string> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_string())
      throw InputError::at_pointer(fmt::format("{}/{}", path_of(key), i), "expected a string, got " + describe(v[i]));
    out.push_back(v[i].get<std::string>());
  }
  return out;
}

JsonObject JsonObject::object(std::string_view key) { return JsonObject(get(key), path_of(key)); }

std::optional<JsonObject> JsonObject::optional_object(std::string_view key) {
  const json* v = find(key);
  if (!v) return std::nullopt;
  return JsonObject(*v, path_of(key));
}

const json& JsonObject::raw(std::string_view key) { return get(key); }

void JsonObject::finish() const {
  for (auto it = j_->begin(); it != j_->end(); ++it) {
    if (!used_.count(it.key())) {
      const std::string near = closest_spelling(it.key(), asked_);
      fail(it.key(), near.empty() ? "unknown key (check the spelling and the unit suffix; see the README's mission schema)"
                                  : fmt::format("unknown key: did you mean {}? (check the spelling and the unit "
                                                "suffix; see the README's mission schema)", near));
    }
  }
}

namespace {

// 1-based line and column of byte `at` of `text`.
std::pair<std::size_t, std::size_t> line_column(const std::string& text, std::size_t at) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < at && i < text.size(); ++i) {
    if (text[i] == '\n') { ++line; col = 1; } else { ++col; }
  }
  return {line, col};
}

// A scan of JSON text that the parser has accepted up to the point of interest: where its n-th object key (1-based,
// document order) starts, and where its first number token that overflows a double starts. npos when there is none.
struct JsonScan {
  std::size_t nth_key = 0, key_at = std::string::npos, overflow_at = std::string::npos;
};
JsonScan scan_json(const std::string& text, std::size_t nth_key) {
  JsonScan r;
  r.nth_key = nth_key;
  std::size_t keys = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"') {
      const std::size_t start = i;
      for (++i; i < text.size() && text[i] != '"'; ++i)
        if (text[i] == '\\') ++i;
      std::size_t j = i + 1;
      while (j < text.size() && (text[j] == ' ' || text[j] == '\t' || text[j] == '\n' || text[j] == '\r')) ++j;
      if (j < text.size() && text[j] == ':' && ++keys == nth_key && r.key_at == std::string::npos) r.key_at = start;
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      std::size_t j = i;
      while (j < text.size() && std::strchr("+-0123456789.eE", text[j]) != nullptr) ++j;
      const std::string token = text.substr(i, j - i);
      if (r.overflow_at == std::string::npos && !std::isfinite(std::strtod(token.c_str(), nullptr))) r.overflow_at = i;
      i = j - 1;
    }
  }
  return r;
}


// Byte offset of the first bracket that opens nesting level kMaxJsonDepth + 1 (strings skipped); npos if none.
std::size_t too_deep_at(const std::string& text) {
  std::size_t depth = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"') {
      for (++i; i < text.size() && text[i] != '"'; ++i)
        if (text[i] == '\\') ++i;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) return i;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return std::string::npos;
}

// The parser's events as a path: one entry per open container, its current key or element index, and the keys an
// object has had (for duplicates).
struct OpenContainer {
  bool array = false;
  std::size_t index = 0;
  std::string key;
  std::set<std::string> keys;
};

std::string pointer_of(const std::vector<OpenContainer>& open, const std::string& last_key) {
  std::string out;
  for (std::size_t i = 0; i + 1 < open.size(); ++i)
    out += "/" + (open[i].array ? std::to_string(open[i].index) : escape_pointer_token(open[i].key));
  return out + "/" + escape_pointer_token(last_key);
}

}  // namespace

json parse_json_text(const std::string& text, const std::string& source_name) {
  auto fail_at = [&](std::size_t at, const std::string& what) {
    const auto [line, col] = line_column(text, at);
    throw InputError::at_line(source_name, line, what, col);
  };
  // The parser stops at a NUL byte as at the end of the text: whatever follows would be ignored unseen.
  if (const auto nul = text.find('\0'); nul != std::string::npos)
    fail_at(nul, "a NUL byte (JSON text has none: a binary file, or text appended after a NUL?)");
  // A nesting limit, so that no later step (copying, printing, hashing the document: all recursive) can exhaust
  // the stack on a hostile file; a mission is 5 levels deep.
  if (const auto deep = too_deep_at(text); deep != std::string::npos)
    fail_at(deep, fmt::format("nested deeper than {} arrays/objects (a mission is a few levels deep)", kMaxJsonDepth));
  // Duplicate keys are an error: nlohmann (like most readers) silently keeps the last one, so a mission with two
  // "diameter_m" would run with whichever came later. Found through the parser's callback (the open containers
  // give the JSON path), located afterwards by counting keys in the text.
  std::vector<OpenContainer> open;
  std::size_t key_events = 0, duplicate_key_event = 0, nul_key_event = 0;
  std::string duplicate_path, duplicate, nul_path;
  auto element_done = [&] {
    if (!open.empty() && open.back().array) ++open.back().index;
  };
  const json::parser_callback_t on_event = [&](int, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start: open.push_back({false, 0, {}, {}}); break;
      case json::parse_event_t::array_start: open.push_back({true, 0, {}, {}}); break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        if (!open.empty()) open.pop_back();
        element_done();
        break;
      case json::parse_event_t::key: {
        ++key_events;
        const std::string key = parsed.get<std::string>();
        if (open.empty()) break;
        if (!nul_key_event && key.find('\0') != std::string::npos) {
          nul_key_event = key_events;
          nul_path = pointer_of(open, key);  // written as JSON writes it: a message is a C string
          for (auto at = nul_path.find('\0'); at != std::string::npos; at = nul_path.find('\0', at))
            nul_path.replace(at, 1, "\\u0000");
        }
        if (!duplicate_key_event && !open.back().keys.insert(key).second) {
          duplicate_key_event = key_events;
          duplicate_path = pointer_of(open, key);
          duplicate = key.substr(0, 80);
        }
        open.back().key = key;
        break;
      }
      case json::parse_event_t::value: element_done(); break;
    }
    return true;
  };
  try {
    json doc = json::parse(text, on_event);
    auto fail_at_key = [&](std::size_t event, const std::string& what) {
      const auto at = scan_json(text, event).key_at;
      fail_at(at == std::string::npos ? 0 : at, what);
    };
    if (nul_key_event)
      fail_at_key(nul_key_event, fmt::format("{}: a NUL character (\\u0000) in a key", nul_path));
    if (duplicate_key_event)
      fail_at_key(duplicate_key_event, fmt::format("{}: duplicate key \"{}\" in one object (a JSON reader would "
                                                   "silently keep only one of them)", duplicate_path, duplicate));
    return doc;
  } catch (const json::parse_error& e) {
    // Convert the byte offset into line:column for the message.
    std::size_t line = 1, col = 1;
    std::size_t upto = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
    for (std::size_t i = 0; i < upto; ++i) {
      if (text[i] == '\n') { ++line; col = 1; } else { ++col; }
    }
    std::string what = e.what();
    auto pos = what.find("error: ");
    if (pos != std::string::npos) what = what.substr(pos + 7);
    throw InputError::at_line(source_name, line, "malformed JSON: " + what, col);
  } catch (const json::exception& e) {
    // e.g. out_of_range for a number that overflows a double (5e1001): the parser gives no position, the text does.
    std::string what = e.what();
    auto pos = what.find("] ");
    if (pos != std::string::npos) what = what.substr(pos + 2);
    const auto at = scan_json(text, 0).overflow_at;
    if (at != std::string::npos) {
      const auto [line, col] = line_column(text, at);
      throw InputError::at_line(source_name, line, "malformed JSON: " + what, col);
    }
    throw InputError(source_name, "", "malformed JSON: " + what);
  }
}

json read_json_file(const std::string& file) { return parse_json_text(io::read_file(file), file); }

void apply_override(json& doc, const std::string& assignment) {
  auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0 || assignment[0] != '/')
    throw InputError(fmt::format("--set {}: expected /json/pointer=VALUE", assignment));
  std::string ptr = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  json::json_pointer p;
  try {
    p = json::json_pointer(ptr);
  } catch (const json::exception& e) {
    throw InputError(fmt::format("--set {}: invalid JSON pointer", ptr));
  }
  json v;
  if (too_deep_at(value) != std::string::npos)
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
      const auto [end, ec] = std::from_chars(step->data(), step->data() + step->size(), index);
      if (ec != std::errc() || end != step->data() + step->size() || index >= at->size())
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
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), index);
    if (ec != std::errc() || end != token.data() + token.size() || index >= target.size())
      throw InputError(fmt::format("--set {}: \"{}\" is not an index of the {}-element array {}", ptr, token,
                                   target.size(), parent.to_string()));
    if (v.is_null()) target.erase(index);
    else target[index] = std::move(v);
    return;
  }
  // "PTR=null" removes the field, so that an alternative key can be given instead.
  if (v.is_null()) target.erase(p.back());
  else target[p.back()] = std::move(v);
}

}  // namespace dtes
