#include "dtes/json_reader.hpp"
#include "json_pointer_token.hpp"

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
#include "dtes/schema_record.hpp"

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

using detail::escape_pointer_token;

JsonObject::JsonObject(const json& j, std::string path) : j_(&j), path_(std::move(path)) {
  if (!j.is_object())
    throw InputError::at_pointer(path_.empty() ? "/" : path_, fmt::format("expected an object, got {}", describe(j)));
  if (SchemaRecorder* r = SchemaRecorder::active()) visit_ = r->visit(path_);
}

std::string JsonObject::path_of(std::string_view key) const { return path_ + "/" + escape_pointer_token(key); }

bool JsonObject::has(std::string_view key) const {
  asked_.insert(std::string(key));
  probed_.insert(std::string(key));
  if (SchemaRecorder* r = SchemaRecorder::active()) r->probe(path_of(key));
  return j_->contains(std::string(key));
}

void JsonObject::note(std::string_view key, FieldType type, bool required, const Doc& doc, const json* fallback,
                      const Bound* bound, const std::vector<std::string>* options, std::string value,
                      std::size_t min_items) const {
  SchemaRecorder* r = SchemaRecorder::active();
  if (!r) return;
  FieldRead read;
  read.path = path_of(key);
  read.type = type;
  read.required = required && !probed_.count(key);
  read.fallback = fallback;
  if (bound) {
    read.expected = bound->expected;
    read.unit = bound->unit;
    read.limits = bound->limits;
  }
  if (read.unit.empty()) read.unit = unit_of_key(key);
  read.options = options;
  read.value = std::move(value);
  read.min_items = min_items;
  read.branch = branch_;
  read.visit = visit_;
  read.doc = &doc;
  r->record(read);
}

void JsonObject::document(std::string_view key, FieldType type, const Doc& doc) const {
  note(key, type, false, doc);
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

double JsonObject::number(std::string_view key, const Bound& b, const Doc& doc) {
  note(key, FieldType::number, true, doc, nullptr, &b);
  return to_number(*this, key, get(key), b);
}

double JsonObject::number_or(std::string_view key, double fallback, const Bound& b, const Doc& doc) {
  const json given = fallback;
  note(key, FieldType::number, false, doc, &given, &b);
  const json* v = find(key);
  return v ? to_number(*this, key, *v, b) : fallback;
}

std::optional<double> JsonObject::optional_number(std::string_view key, const Bound& b, const Doc& doc) {
  note(key, FieldType::number, false, doc, nullptr, &b);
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

namespace {
Bound integer_bound(long long lo, long long hi) {
  Bound b{nullptr, fmt::format("an integer in [{}, {}]", lo, hi)};
  b.limits = {static_cast<double>(lo), static_cast<double>(hi), false, false};
  return b;
}
}  // namespace

long long JsonObject::integer(std::string_view key, long long lo, long long hi, const Doc& doc) {
  const Bound b = integer_bound(lo, hi);
  note(key, FieldType::integer, true, doc, nullptr, &b);
  return to_integer(*this, key, get(key), lo, hi);
}
long long JsonObject::integer_or(std::string_view key, long long fallback, long long lo, long long hi,
                                 const Doc& doc) {
  const Bound b = integer_bound(lo, hi);
  const json given = fallback;
  note(key, FieldType::integer, false, doc, &given, &b);
  const json* v = find(key);
  return v ? to_integer(*this, key, *v, lo, hi) : fallback;
}

bool JsonObject::boolean_or(std::string_view key, bool fallback, const Doc& doc) {
  const json given = fallback;
  note(key, FieldType::boolean, false, doc, &given);
  const json* v = find(key);
  if (!v) return fallback;
  if (!v->is_boolean()) fail(key, fmt::format("expected true or false, got {}", describe(*v)));
  return v->get<bool>();
}

std::string JsonObject::string(std::string_view key, const Doc& doc) {
  note(key, FieldType::string, true, doc);
  const json& v = get(key);
  if (!v.is_string()) fail(key, fmt::format("expected a string, got {}", describe(v)));
  return v.get<std::string>();
}

std::string JsonObject::string_or(std::string_view key, std::string fallback, const Doc& doc) {
  const json given = fallback;
  note(key, FieldType::string, false, doc, &given);
  return has(key) ? string(key) : fallback;
}

std::string JsonObject::choice(std::string_view key, const std::vector<std::string>& options, const Doc& doc) {
  const json* given = j_->contains(std::string(key)) ? &(*j_)[std::string(key)] : nullptr;
  const bool listed = given && given->is_string() &&
                      std::find(options.begin(), options.end(), given->get<std::string>()) != options.end();
  note(key, FieldType::choice, true, doc, nullptr, nullptr, &options, listed ? given->get<std::string>() : "");
  const json& v = get(key);
  std::string list;
  for (const auto& o : options) list += (list.empty() ? "\"" : ", \"") + o + "\"";
  if (!v.is_string()) fail(key, fmt::format("expected one of {}, got {}", list, describe(v)));
  std::string s = v.get<std::string>();
  for (const auto& o : options)
    if (o == s) {
      if (key == "kind" || key == "basis") branch_ = fmt::format("{} = {}", key, s);
      return s;
    }
  fail(key, fmt::format("expected one of {}, got {}", list, describe(v)));
}

std::string JsonObject::choice_or(std::string_view key, const std::vector<std::string>& options,
                                  std::string fallback, const Doc& doc) {
  const json given = fallback;
  note(key, FieldType::choice, false, doc, &given, nullptr, &options);
  return has(key) ? choice(key, options) : fallback;
}

std::vector<double> JsonObject::number_array(std::string_view key, const Bound& b, std::size_t min_size,
                                             const Doc& doc) {
  note(key, FieldType::numbers, true, doc, nullptr, &b, nullptr, {}, min_size);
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

std::vector<std::string> JsonObject::string_array(std::string_view key, std::size_t min_size, const Doc& doc) {
  note(key, FieldType::strings, true, doc, nullptr, nullptr, nullptr, {}, min_size);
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

JsonObject JsonObject::object(std::string_view key, const Doc& doc) {
  note(key, FieldType::object, true, doc);
  return JsonObject(get(key), path_of(key));
}

std::optional<JsonObject> JsonObject::optional_object(std::string_view key, const Doc& doc) {
  note(key, FieldType::object, false, doc);
  const json* v = find(key);
  if (!v) return std::nullopt;
  return JsonObject(*v, path_of(key));
}

const json& JsonObject::raw(std::string_view key, const Doc& doc) {
  note(key, FieldType::any, true, doc);
  return get(key);
}

void JsonObject::finish() const {
  for (auto it = j_->begin(); it != j_->end(); ++it) {
    if (!used_.count(it.key())) {
      // The schema's keys at this path (every branch, read or not) and the keys this reader asked for.
      std::set<std::string, std::less<>> known = schema_keys_at(schema_path(path_));
      known.insert(asked_.begin(), asked_.end());
      const std::string near = closest_spelling(it.key(), known);
      fail(it.key(), near.empty() ? "unknown key (check the spelling and the unit suffix; see the README's mission schema)"
                                  : fmt::format("unknown key: did you mean {}? (check the spelling and the unit "
                                                "suffix; see the README's mission schema)", near));
    }
  }
}

}  // namespace dtes
