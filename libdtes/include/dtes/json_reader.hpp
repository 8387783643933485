#pragma once
// Validating reader over nlohmann::json: every accessor knows its JSON pointer path, so every error names the
// field and what was expected. Readers record the keys they consumed; finish() rejects any key left over
// (unknown keys are errors, never ignored). Modules build their Settings from a JsonObject.
#include <nlohmann/json.hpp>

#include <functional>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "dtes/error.hpp"
#include "dtes/schema_doc.hpp"

namespace dtes {

// Range checks for numbers: what the value must satisfy, and the words used in the error message.
struct Bound {
  std::function<bool(double)> ok;
  std::string expected;  // e.g. "a number > 0"
  std::string unit = {};  // said after the value given ("got 700000 km"), for a physical bound
  // For a value out of range, the likely unit slip (": did you mean 700 km (700000 m)?"), or "".
  std::function<std::string(double)> hint = {};
  NumericLimits limits = {};  // the same range as numbers, for the JSON Schema (schema_record.hpp)
  // A value given in `unit` instead of the field's unit: `factor` converts it to the field's unit (1e-3 for metres
  // written into a km field).
  struct UnitSlip {
    double factor;
    std::string unit;
  };
  // A physical range, [lo, hi] in `unit`, of `quantity` ("an Earth orbit's altitude"): a value outside it that a
  // slip of `slips` would bring inside is named with that reading.
  static Bound physical(double lo, double hi, std::string quantity, std::string unit, std::vector<UnitSlip> slips = {});
  static Bound any();
  static Bound positive();
  static Bound non_negative();
  static Bound at_least(double lo);
  static Bound greater_than(double lo);
  static Bound in_closed(double lo, double hi);
  static Bound in_open_closed(double lo, double hi);  // (lo, hi]
  static Bound in_open(double lo, double hi, std::string expected);  // (lo, hi), said as `expected`
};

class JsonObject {
 public:
  // `path` is the JSON pointer of `j` ("" for the document root). Throws InputError if `j` is not an object.
  JsonObject(const nlohmann::json& j, std::string path);

  const std::string& path() const { return path_; }
  std::string path_of(std::string_view key) const;
  bool has(std::string_view key) const;

  // Every accessor takes a trailing Doc (what the field means, schema_record.hpp); under a SchemaRecorder it records
  // the field, its type, bound, unit, default and doc where it is read.
  double number(std::string_view key, const Bound& b = Bound::any(), const Doc& doc = {});
  double number(std::string_view key, const Doc& doc) { return number(key, Bound::any(), doc); }
  double number_or(std::string_view key, double fallback, const Bound& b = Bound::any(), const Doc& doc = {});
  double number_or(std::string_view key, double fallback, const Doc& doc) {
    return number_or(key, fallback, Bound::any(), doc);
  }
  std::optional<double> optional_number(std::string_view key, const Bound& b = Bound::any(), const Doc& doc = {});
  std::optional<double> optional_number(std::string_view key, const Doc& doc) {
    return optional_number(key, Bound::any(), doc);
  }
  long long integer(std::string_view key, long long lo, long long hi, const Doc& doc = {});
  long long integer_or(std::string_view key, long long fallback, long long lo, long long hi, const Doc& doc = {});
  bool boolean_or(std::string_view key, bool fallback, const Doc& doc = {});
  std::string string(std::string_view key, const Doc& doc = {});
  std::string string_or(std::string_view key, std::string fallback, const Doc& doc = {});
  // A string that must be one of `options`. A choice of "kind" (or "basis") is the object's branch: the fields
  // read after it are recorded as read on that branch ("kind = table").
  std::string choice(std::string_view key, const std::vector<std::string>& options, const Doc& doc = {});
  std::string choice_or(std::string_view key, const std::vector<std::string>& options, std::string fallback,
                        const Doc& doc = {});
  std::vector<std::string> string_array(std::string_view key, std::size_t min_size = 1, const Doc& doc = {});
  std::vector<std::string> string_array(std::string_view key, const Doc& doc) { return string_array(key, 1, doc); }
  std::vector<double> number_array(std::string_view key, const Bound& b = Bound::any(), std::size_t min_size = 1,
                                   const Doc& doc = {});
  JsonObject object(std::string_view key, const Doc& doc = {});
  std::optional<JsonObject> optional_object(std::string_view key, const Doc& doc = {});
  // Raw access for structured values (arrays of objects, ...); marks the key consumed.
  const nlohmann::json& raw(std::string_view key, const Doc& doc = {});
  // Documents a key this reader reads in a way no accessor above records (or whose default it computes): the doc
  // joins the key's record, and the key is known to the schema (also when the mission leaves it out).
  void document(std::string_view key, FieldType type, const Doc& doc) const;

  // Throws InputError naming the first key that was never consumed, with the closest key the schema knows at this
  // path (schema_keys_at: also a key of a branch not taken) or the reader asked for ("did you mean diameter_m?").
  void finish() const;

  // Throws InputError "PATH/key: MESSAGE" (for cross-field checks). A "missing required field" message also names
  // a key of the object that was not read and is spelt like the missing one (a misspelling of it).
  [[noreturn]] void fail(std::string_view key, const std::string& message) const;

 private:
  const nlohmann::json& get(std::string_view key);  // required key
  const nlohmann::json* find(std::string_view key);  // optional key
  // Records a read under an active SchemaRecorder (no-op otherwise).
  void note(std::string_view key, FieldType type, bool required, const Doc& doc, const nlohmann::json* fallback = nullptr,
            const Bound* bound = nullptr, const std::vector<std::string>* options = nullptr, std::string value = {},
            std::size_t min_items = 0) const;
  const nlohmann::json* j_;
  std::string path_;
  std::set<std::string, std::less<>> used_;
  mutable std::set<std::string, std::less<>> asked_;  // every key looked for, present or not (for suggestions)
  mutable std::set<std::string, std::less<>> probed_;  // keys asked with has(): a read after it is not required
  std::size_t visit_ = 0;   // this object's visit number under a SchemaRecorder
  std::string branch_;      // "kind = table" once the branch choice was read (SchemaRecorder)
};

// The candidate closest to `word` by edit distance, when close enough to be a misspelling of it; "" otherwise.
std::string closest_spelling(std::string_view word, const std::set<std::string, std::less<>>& candidates);

// `dtes validate` reports every error, not only the first (issue #15). A reader stops at the first error of the part
// it reads (its later fields may depend on the bad one); while an ErrorCollector is alive on this thread,
// check_part() runs one independent part (an orbit, a body, a mission section), records its InputError and returns
// false, so the next part is still checked. Without a collector check_part() lets the error through: every run
// command stops at the first error, as before.
class ErrorCollector {
 public:
  ErrorCollector();
  ~ErrorCollector();
  ErrorCollector(const ErrorCollector&) = delete;
  ErrorCollector& operator=(const ErrorCollector&) = delete;
  const std::vector<InputError>& errors() const { return errors_; }
  void add(const InputError& e) { errors_.push_back(e); }
  static ErrorCollector* active();  // the innermost collector of this thread, or nullptr

 private:
  std::vector<InputError> errors_;
  ErrorCollector* outer_ = nullptr;
};
// Runs `part`; true when it threw no InputError. An InputError is recorded by the active collector (false), or
// rethrown when there is none.
bool check_part(const std::function<void()>& part);

// A number for JSON output, null when it is not finite (JSON has no inf or NaN).
nlohmann::json finite_or_null(double v);
nlohmann::json finite_or_null(const std::vector<double>& v);

// Render a JSON value for messages ("-1", "\"abc\"", "an object").
std::string describe(const nlohmann::json& v);

// Deepest nesting of arrays and objects any JSON reader of DTES accepts (mission, trade-study file, --set values,
// Python dicts): a mission is 5 levels deep; the limit keeps every recursive step (copy, dump, hash) on the stack.
inline constexpr std::size_t kMaxJsonDepth = 64;

// Parse JSON text; syntax errors become InputError with "FILE:LINE:COLUMN". Also refused, naming the place: nesting
// deeper than kMaxJsonDepth, a NUL byte anywhere in the text (the parser would stop there and ignore the rest), a
// NUL character (\u0000) in a key, and a duplicate key (with its JSON path).
nlohmann::json parse_json_text(const std::string& text, const std::string& source_name);
nlohmann::json read_json_file(const std::string& file);

// Apply "--set /json/pointer=VALUE". VALUE is parsed as JSON when it parses (numbers, true, [..]), else taken
// as a string; "null" removes the field. Objects inside a section that the mission leaves out (a defaulted
// sub-object such as /survivability/monte_carlo) are created empty, so that the reader fills the rest with its
// defaults; a missing section, a step through a value that is not an object, or an array index that does not exist
// is an error. Unknown keys are caught later by validation.
void apply_override(nlohmann::json& doc, const std::string& assignment);

// Whether TEXT is a JSON pointer RFC 6901 accepts ("" or "/a/b"; "~" only as "~0" or "~1"). Every pointer a user
// writes (--set, --vary, --sample, a band's or an optimizer's variable) is checked with it before nlohmann's
// json_pointer, which throws on a bad one, is built from it.
bool is_json_pointer(std::string_view text);
// "POINTER is not a JSON pointer (…the rule…)", the one wording of that error.
std::string not_a_json_pointer(std::string_view text);

}  // namespace dtes
