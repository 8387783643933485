// The describe pass (schema_help.hpp): the real parsers run over the compiled-in corpus under a SchemaRecorder, and
// the merged record becomes a JSON Schema (draft 2020-12).
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <mutex>

#include "dtes/cli/init.hpp"
#include "dtes/cli/mission.hpp"
#include "dtes/cli/schema_help.hpp"
#include "dtes/cli/sweep.hpp"
#include "dtes/error.hpp"
#include "dtes/io.hpp"
#include "dtes/json_reader.hpp"
#include "dtes/optimize/problem.hpp"

namespace dtes::cli {

namespace {
struct CorpusFile {
  const char* name;
  const char* text;
};
#include "schema_corpus.inc"  // kSchemaCorpus: mission_configs/*.json, examples/*.json, schema/describe/*.json (CMake)

using nlohmann::json;

// The kind of a corpus document, by its "schema" member.
std::string kind_of(const json& doc) {
  const std::string schema = doc.is_object() ? doc.value("schema", std::string()) : std::string();
  if (schema == kMissionSchema) return "mission";
  if (schema == kSweepSchema) return "sweep";
  if (schema == optimize::kSchema) return "optimize";
  return "";
}

// Where the relative file names of a corpus document resolve: a describe input's (schema/describe/README.md) against
// the shipped data, share/dtes/ (`lifetime/space_weather/SW-All.csv`), so the pass reads the files it names from the
// install as from the build tree; the shipped missions' as they always have (bare names of shipped tables).
std::string files_dir_of(const std::string& name) {
  if (name.rfind("schema/describe/", 0) != 0) return "";
  return io::data_file("").string();  // the shipped data's root itself
}

void read_document(const std::string& kind, const json& doc, const std::string& name) {
  if (kind == "mission") parse_mission(doc, name, files_dir_of(name));
  else if (kind == "sweep") read_trade_study(doc, name);
  else optimize::parse_problem(doc, name);
}

SchemaFields describe(const std::string& kind) {
  SchemaRecorder recorder;
  for (const auto& file : kSchemaCorpus) {
    const json doc = parse_json_text(file.text, file.name);
    if (kind_of(doc) == kind) read_document(kind, doc, file.name);
  }
  if (kind == "mission")
    for (const auto& starter : starter_kinds()) read_document(kind, starter_mission(starter).mission, "dtes init");
  return recorder.fields();
}

std::string parent_of(const std::string& path) { return path.substr(0, path.find_last_of('/')); }

std::vector<const SchemaField*> children_of(const SchemaFields& fields, const std::string& path) {
  std::vector<const SchemaField*> out;
  for (const auto& [p, f] : fields)
    if (!p.empty() && p != path && parent_of(p) == path && f.known()) out.push_back(&f);
  std::sort(out.begin(), out.end(), [](const SchemaField* a, const SchemaField* b) { return a->order < b->order; });
  return out;
}

std::string key_of(const std::string& path) { return path.substr(path.find_last_of('/') + 1); }

void add_limits(json& n, const SchemaField& f) {
  if (f.minimum) n[f.exclusive_minimum ? "exclusiveMinimum" : "minimum"] = *f.minimum;
  if (f.maximum) n[f.exclusive_maximum ? "exclusiveMaximum" : "maximum"] = *f.maximum;
}

json node_schema(const SchemaFields& fields, const SchemaField& f);

// The object part of a node: its properties, no others, the required ones (on a branch: if kind is X, then ...).
void add_object(json& n, const SchemaFields& fields, const std::string& path) {
  json props = json::object(), required = json::array();
  std::map<std::string, json> on_branch;  // "kind = table" → keys required on that branch
  for (const SchemaField* c : children_of(fields, path)) {
    props[key_of(c->path)] = node_schema(fields, *c);
    if (field_required(fields, *c)) {
      const auto branches = field_branches(fields, *c);
      if (branches.empty()) required.push_back(key_of(c->path));
      else
        for (const auto& b : branches) on_branch[b].push_back(key_of(c->path));
    }
  }
  n["properties"] = props;
  n["additionalProperties"] = false;
  if (!required.empty()) n["required"] = required;
  for (const auto& [branch, keys] : on_branch) {
    const std::string key = branch.substr(0, branch.find(" = ")), value = branch.substr(branch.find(" = ") + 3);
    n["allOf"].push_back({{"if", {{"properties", {{key, {{"const", value}}}}}, {"required", {key}}}},
                          {"then", {{"required", keys}}}});
  }
}

std::string description_of(const SchemaField& f) {
  std::string d = f.meaning;
  if (!f.unit.empty()) d += (d.empty() ? "" : " ") + fmt::format("[{}]", f.unit);
  if (!f.presence.empty()) d += (d.empty() ? "" : "; ") + f.presence;
  return d;
}

json node_schema(const SchemaFields& fields, const SchemaField& f) {
  json n = json::object();
  if (const std::string d = description_of(f); !d.empty()) n["description"] = d;
  const bool has_children = !children_of(fields, f.path).empty();
  std::vector<std::string> types;
  auto add = [&](const char* t) {
    if (std::find(types.begin(), types.end(), t) == types.end()) types.push_back(t);
  };
  bool scalar = false;
  for (FieldType t : f.types) {
    switch (t) {
      case FieldType::number: add("number"); scalar = true; break;
      case FieldType::integer: add("integer"); scalar = true; break;
      case FieldType::boolean: add("boolean"); scalar = true; break;
      case FieldType::string:
      case FieldType::choice: add("string"); scalar = true; break;
      case FieldType::numbers:
      case FieldType::strings: add("array"); break;
      case FieldType::object: add("object"); break;
      case FieldType::any: break;
    }
  }
  if (has_children && f.object_form) add("object");
  if (f.array_form) add("array");
  // A raw value read as something else too (a number or "from_mu"), or whose call site says its forms in words (a
  // list of lengths or an object): its type is not constrained here (the parser checks it).
  const bool raw = f.types.count(FieldType::any) > 0;
  if (!types.empty() && !(raw && (scalar || !f.type_words.empty())))
    n["type"] = types.size() == 1 ? json(types.front()) : json(types);
  if (f.types.count(FieldType::choice) && f.types.size() == 1) n["enum"] = f.options;
  // A default the call site words (one that depends on the mission) is said in the description, not as a value.
  if (!f.fallback.is_null() && f.presence.empty()) n["default"] = f.fallback;
  add_limits(n, f);
  if (f.types.count(FieldType::numbers) || f.types.count(FieldType::strings)) {
    json items = {{"type", f.types.count(FieldType::numbers) ? "number" : "string"}};
    if (f.types.count(FieldType::numbers)) add_limits(items, f);
    n["items"] = items;
    if (f.min_items > 0) n["minItems"] = f.min_items;
  }
  if (has_children) {
    add_object(n, fields, f.path);
    if (f.array_form) {
      json items = {{"type", "object"}};
      add_object(items, fields, f.path);
      n["items"] = items;
    }
  }
  return n;
}

const std::map<std::string, std::string>& schema_titles() {
  static const std::map<std::string, std::string> titles = {
      {"mission", "DTES mission (dtes-mission/1)"},
      {"sweep", "DTES trade study (dtes-sweep/1)"},
      {"optimize", "DTES design optimization (dtes-optimize/1)"}};
  return titles;
}

}  // namespace

const std::vector<std::string>& schema_kinds() {
  static const std::vector<std::string> kinds = {"mission", "sweep", "optimize"};
  return kinds;
}

const SchemaFields& described_schema(const std::string& kind) {
  static std::mutex mutex;
  static std::map<std::string, SchemaFields> built;
  const std::lock_guard<std::mutex> lock(mutex);
  if (std::find(schema_kinds().begin(), schema_kinds().end(), kind) == schema_kinds().end())
    throw InputError(fmt::format("no schema \"{}\" (expected mission, sweep or optimize)", kind));
  auto it = built.find(kind);
  if (it == built.end()) {
    try {
      it = built.emplace(kind, describe(kind)).first;
    } catch (const InputError& e) {
      // The schema is read off the parsers running over the shipped examples, which name shipped tables: without
      // them the failing example is not the user's file, so say what is missing instead.
      throw InputError(fmt::format("the {} schema is read off the parsers over the built-in examples, and those "
                                   "need the shipped data tables, which were not found ({}): set DTES_DATA_DIR to "
                                   "the share/dtes directory of the installation",
                                   kind, e.what()));
    }
  }
  return it->second;
}

std::vector<std::string> describe_corpus(const std::string& kind) {
  std::vector<std::string> out;
  for (const auto& file : kSchemaCorpus)
    if (kind_of(parse_json_text(file.text, file.name)) == kind) out.push_back(file.name);
  return out;
}

json json_schema(const std::string& kind) {
  const SchemaFields& fields = described_schema(kind);
  json root = {{"$schema", "https://json-schema.org/draft/2020-12/schema"},
               {"$id", fmt::format("https://dtes.invalid/schema/dtes-{}.schema.json", kind)},
               {"title", schema_titles().at(kind)},
               {"description", "Generated from the DTES parsers (dtes help schema --json-schema " + kind +
                               "; scripts/generate-schema): do not edit by hand."},
               {"type", "object"}};
  add_object(root, fields, "");
  return root;
}

void use_described_keys_for_suggestions() {
  static std::once_flag once;
  std::call_once(once, [] {
    set_schema_key_source([](const std::string& object_path) {
      // A describe pass that cannot run (a shipped table not found beside this program) leaves the suggestions to
      // the keys the reader asked: the unknown-key error itself must not change.
      static std::atomic<bool> unavailable{false};
      std::set<std::string, std::less<>> keys;
      if (unavailable) return keys;
      try {
        for (const auto& kind : schema_kinds())
          for (const SchemaField* c : children_of(described_schema(kind), object_path)) keys.insert(key_of(c->path));
      } catch (const std::exception&) {
        unavailable = true;
        keys.clear();
      }
      return keys;
    });
  });
}

}  // namespace dtes::cli
