// The describe mode's records (schema_record.hpp): one field per JSON path, merged over every read.
#include "dtes/schema_record.hpp"

#include <algorithm>
#include <mutex>
#include <utility>

namespace dtes {

namespace {
thread_local SchemaRecorder* active_recorder = nullptr;

bool all_digits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}
}  // namespace

SchemaRecorder::SchemaRecorder() : outer_(active_recorder) { active_recorder = this; }
SchemaRecorder::~SchemaRecorder() { active_recorder = outer_; }
SchemaRecorder* SchemaRecorder::active() { return active_recorder; }

std::string schema_path(const std::string& pointer, std::vector<std::string>* array_parents) {
  std::string out;
  for (std::size_t a = 1; a <= pointer.size();) {
    const std::size_t b = std::min(pointer.find('/', a), pointer.size());
    const std::string token = pointer.substr(a, b - a);
    if (all_digits(token)) {
      if (array_parents) array_parents->push_back(out);
    } else {
      out += "/" + token;
    }
    a = b + 1;
  }
  return out;
}

SchemaField& SchemaRecorder::field(const std::string& path) {
  auto [it, added] = fields_.try_emplace(path);
  if (added) {
    it->second.path = path;
    it->second.order = fields_.size();
  }
  return it->second;
}

std::size_t SchemaRecorder::visit(const std::string& object_path) {
  std::vector<std::string> arrays;
  const std::string path = schema_path(object_path, &arrays);
  SchemaField& f = field(path);
  ++f.object_visits;
  for (const auto& a : arrays) field(a).array_form = true;
  if (arrays.empty() || arrays.back() != path) f.object_form = true;
  return ++visits_;
}

void SchemaRecorder::record(const FieldRead& r) {
  std::vector<std::string> arrays;
  const std::string path = schema_path(r.path, &arrays);
  SchemaField& f = field(path);
  f.types.insert(r.type);
  if (!r.required) f.every_read_required = false;
  if (r.visit != f.last_visit) {
    ++f.read_visits[r.branch];
    f.last_visit = r.visit;
  }
  if (f.fallback.is_null() && r.fallback) f.fallback = *r.fallback;
  if (f.unit.empty()) f.unit = r.unit;
  // A bound that differs between reads depends on other fields (max > min): no fixed limits, and words that say so.
  const bool numeric = r.type == FieldType::number || r.type == FieldType::integer || r.type == FieldType::numbers;
  if (numeric && !r.expected.empty()) {
    const bool same = f.expected == r.expected && f.minimum == r.limits.minimum && f.maximum == r.limits.maximum;
    if (f.expected.empty() && !f.bound_varies) {
      f.expected = r.expected;
      f.minimum = r.limits.minimum;
      f.maximum = r.limits.maximum;
      f.exclusive_minimum = r.limits.exclusive_minimum;
      f.exclusive_maximum = r.limits.exclusive_maximum;
    } else if (!same && !f.bound_varies) {
      f.bound_varies = true;
      f.expected = r.type == FieldType::integer ? "an integer (its bounds depend on other fields)"
                                                : "a number (its bounds depend on other fields)";
      f.minimum.reset();
      f.maximum.reset();
    }
  }
  if (r.options)
    for (const auto& o : *r.options)
      if (std::find(f.options.begin(), f.options.end(), o) == f.options.end()) f.options.push_back(o);
  if (!r.value.empty()) ++f.value_visits[r.value];
  f.min_items = std::max(f.min_items, r.min_items);
  if (r.doc) {
    if (f.meaning.empty()) f.meaning = r.doc->meaning;
    if (f.presence.empty()) f.presence = r.doc->presence;
    if (f.type_words.empty()) f.type_words = r.doc->type;
  }
  for (const auto& a : arrays) field(a).array_form = true;
}

void SchemaRecorder::probe(const std::string& pointer) {
  std::vector<std::string> arrays;
  field(schema_path(pointer, &arrays)).probed = true;
  for (const auto& a : arrays) field(a).array_form = true;
}

std::string unit_of_key(std::string_view key) {
  static const std::vector<std::pair<std::string, std::string>> suffixes = {
      {"_per_day", "1/day"}, {"_rad_s", "rad/s"}, {"_m_s", "m/s"},   {"_kg_m3", "kg/m³"}, {"_Pa_s", "Pa·s"}, {"_N_s_m", "N·s/m"},
      {"_N_m", "N/m"},     {"_m2", "m²"},     {"_kg_m", "kg/m"},   {"_m3_s2", "m³/s²"}, {"_km", "km"},
      {"_m", "m"},         {"_kg", "kg"},     {"_s", "s"},         {"_Pa", "Pa"},       {"_N", "N"},
      {"_deg", "deg"},     {"_rad", "rad"},   {"_days", "days"},   {"_h", "h"},         {"_sfu", "sfu (10⁻²² W m⁻² Hz⁻¹)"},
      {"_tex", "tex (g/km)"}, {"_utc", "UTC"}, {"_years", "years"}};
  for (const auto& [suffix, unit] : suffixes)
    if (key.size() > suffix.size() && key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0) return unit;
  return "";
}

bool field_required(const std::map<std::string, SchemaField>& fields, const SchemaField& f) {
  if (!f.every_read_required || f.read_visits.empty()) return false;
  const std::string parent = f.path.substr(0, f.path.find_last_of('/'));
  const auto p = fields.find(parent);
  if (p == fields.end()) return false;
  for (const auto& [branch, n] : f.read_visits) {
    std::size_t due = p->second.object_visits;
    if (!branch.empty()) {
      // "kind = table": every object whose `kind` was "table".
      const std::string key = branch.substr(0, branch.find(" = ")), value = branch.substr(branch.find(" = ") + 3);
      const auto k = fields.find(parent + "/" + key);
      due = k == fields.end() || !k->second.value_visits.count(value) ? 0 : k->second.value_visits.at(value);
    }
    if (n != due) return false;
  }
  return true;
}

std::vector<std::string> field_branches(const std::map<std::string, SchemaField>& fields, const SchemaField& f) {
  std::vector<std::string> out;
  for (const auto& [branch, n] : f.read_visits) {
    if (branch.empty()) return {};
    out.push_back(branch);
  }
  // Read on every branch the corpus took ("percentile" of every environment basis): not a branch's key.
  if (out.empty()) return out;
  const std::string key = out.front().substr(0, out.front().find(" = "));
  const auto k = fields.find(f.path.substr(0, f.path.find_last_of('/')) + "/" + key);
  if (k == fields.end()) return out;
  for (const auto& [value, visits] : k->second.value_visits)
    if (!f.read_visits.count(key + " = " + value)) return out;
  return {};
}

namespace {
std::mutex key_source_mutex;
SchemaKeySource key_source;
}  // namespace

void set_schema_key_source(SchemaKeySource source) {
  const std::lock_guard<std::mutex> lock(key_source_mutex);
  key_source = std::move(source);
}

std::set<std::string, std::less<>> schema_keys_at(const std::string& object_path) {
  SchemaKeySource source;
  {
    const std::lock_guard<std::mutex> lock(key_source_mutex);
    source = key_source;
  }
  // Not while describing: the schema is being built from this very reading.
  if (!source || SchemaRecorder::active()) return {};
  return source(object_path);
}

}  // namespace dtes
