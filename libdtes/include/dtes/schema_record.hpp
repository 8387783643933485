#pragma once
// The describe mode of the JSON reader (issue #23 item 1: the schema has one source, the parsers). While a
// SchemaRecorder is alive on a thread, every accessor of JsonObject records the field it reads where it reads it:
// its JSON pointer, type, bound, unit, default, whether it is required, the choice branch it was read on and the
// doc string its call site gives (Doc). Running the real parsers over inputs that together take every branch and
// merging the records gives the schema: `dtes help schema`, the README's field tables and the JSON Schema files are
// generated from it (modules/cli/src/schema_describe.cpp), and unknown keys are checked against it.
#include <nlohmann/json.hpp>

#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "dtes/schema_doc.hpp"

namespace dtes {

// One field of the schema as the readers recorded it, merged over every time it was read.
struct SchemaField {
  std::string path;  // JSON pointer with the array indices dropped: /debris/flux/kind for /debris/flux/0/kind
  std::set<FieldType> types;
  bool every_read_required = true;  // every read used a required accessor with no has() before it
  std::map<std::string, std::size_t> read_visits;  // per branch ("" none, "kind = table"): objects that read it
  nlohmann::json fallback;  // the accessor's default; null when none
  std::string expected;     // the bound in words ("a number > 0", "an integer in [1, 16]")
  std::string unit;
  std::optional<double> minimum, maximum;
  bool exclusive_minimum = false, exclusive_maximum = false;
  bool bound_varies = false;  // reads gave different bounds (they depend on other fields)
  std::vector<std::string> options;                 // a choice's values
  std::map<std::string, std::size_t> value_visits;  // a choice: objects that gave each value
  std::size_t min_items = 0;                        // an array's least length
  std::string meaning, presence, type_words;
  bool array_form = false;   // seen as an array of objects (/debris/flux/0/kind)
  bool object_form = false;  // seen as an object (/debris/flux/kind)
  std::size_t object_visits = 0;  // objects read at this path
  std::size_t last_visit = 0;     // (internal) the object visit of the last read
  std::size_t order = 0;          // first seen as the order-th path (tables list fields in reading order)
  bool probed = false;            // asked with has(): a key of the schema even when no accessor read it
  bool known() const { return !types.empty() || probed; }
};

// One read, as JsonObject::note passes it.
struct FieldRead {
  std::string path;     // the field's JSON pointer, indices included
  FieldType type = FieldType::any;
  bool required = false;
  const nlohmann::json* fallback = nullptr;
  std::string expected, unit;
  NumericLimits limits;
  const std::vector<std::string>* options = nullptr;
  std::string value;    // a choice's value read
  std::size_t min_items = 0;
  std::string branch;   // the object's branch ("kind = table") or ""
  std::size_t visit = 0;  // the object visit it was read in
  const Doc* doc = nullptr;
};

class SchemaRecorder {
 public:
  SchemaRecorder();
  ~SchemaRecorder();
  SchemaRecorder(const SchemaRecorder&) = delete;
  SchemaRecorder& operator=(const SchemaRecorder&) = delete;
  static SchemaRecorder* active();  // the innermost recorder of this thread, or nullptr

  std::size_t visit(const std::string& object_path);  // an object read at this path: its visit number
  void record(const FieldRead& read);
  void probe(const std::string& pointer);  // has(): the key exists in the schema (its type from a read, if any)
  const std::map<std::string, SchemaField>& fields() const { return fields_; }

 private:
  SchemaField& field(const std::string& path);  // created on first use, numbered in reading order
  std::map<std::string, SchemaField> fields_;
  std::size_t visits_ = 0;
  SchemaRecorder* outer_ = nullptr;
};

// The JSON pointer with its array indices dropped ("/debris/flux/0/kind" → "/debris/flux/kind"); `indexed` is set
// when there was one right after a key (that key's value is an array of objects).
std::string schema_path(const std::string& pointer, std::vector<std::string>* array_parents = nullptr);
// The unit the key's suffix states (SI, unit in the key name): "m/s" for *_m_s, "" when none.
std::string unit_of_key(std::string_view key);

// Whether the field must be given: required on every read, and read by every object at its parent path (on each
// branch it was read on: every object of that branch). `fields` is the merged record.
bool field_required(const std::map<std::string, SchemaField>& fields, const SchemaField& f);
// The branches a field is read on ("kind = table"), empty when it is read on every object or on every branch taken.
std::vector<std::string> field_branches(const std::map<std::string, SchemaField>& fields, const SchemaField& f);

// Where unknown-key suggestions come from besides the keys a reader asked: the keys the schema knows at an object
// path (schema_path form). Set by the program that knows the schema (the CLI); unset, only the asked keys are used.
using SchemaKeySource = std::function<std::set<std::string, std::less<>>(const std::string& object_path)>;
void set_schema_key_source(SchemaKeySource source);
std::set<std::string, std::less<>> schema_keys_at(const std::string& object_path);

}  // namespace dtes
