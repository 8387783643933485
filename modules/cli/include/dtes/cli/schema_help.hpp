#pragma once
// The schema of DTES's input files as its parsers read it (issue #23 item 1): a describe pass runs the real parsers
// under a SchemaRecorder (dtes/schema_record.hpp) over a corpus that takes every branch — every shipped mission,
// trade-study and optimization file, the `dtes init` starters and the describe inputs in schema/describe/ (compiled
// in) — and merges what they read. From that one record come `dtes help schema PTR`, the README's and the module
// READMEs' generated field tables (`dtes help schema --markdown PTR`, scripts/generate-schema), the JSON Schema
// files in schema/ (`dtes help schema --json-schema KIND`) and the unknown-key suggestions ("did you mean").
#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

#include "dtes/schema_record.hpp"

namespace dtes::cli {

// The three files DTES reads: "mission" (dtes-mission/1), "sweep" (dtes-sweep/1), "optimize" (dtes-optimize/1).
const std::vector<std::string>& schema_kinds();
using SchemaFields = std::map<std::string, SchemaField>;
// The merged record of one kind (built once, on first use). InputError if a corpus file does not parse: the corpus
// must be valid input.
const SchemaFields& described_schema(const std::string& kind);
// The corpus files that were read for `kind` (their names), for the coverage test.
std::vector<std::string> describe_corpus(const std::string& kind);

// The JSON Schema (draft 2020-12) of `kind`, as committed in schema/dtes-KIND.schema.json.
nlohmann::json json_schema(const std::string& kind);
// The text `dtes help schema PTR` prints (type, unit, default or required, bounds, meaning; an object's keys);
// InputError when no parser reads PTR. Looked up in the mission, then the sweep and optimization files.
std::string schema_help(const std::string& pointer);
// The Markdown table of the fields below PTR ("/" the whole file): `depth` levels (0: all), rows sorted as read.
std::string schema_markdown(const std::string& kind, const std::string& pointer, int depth);

// `dtes help schema ARGS`: PTR (schema_help), `--markdown PTR [--kind KIND] [--depth N]` (schema_markdown),
// `--json-schema KIND` (json_schema, as committed). UsageError for other arguments.
std::string schema_help_command(const std::vector<std::string>& args);

// The doc of an analysis's mission section ("/lifetime"), where the registry's descriptor reads it.
Doc section_doc(const std::string& section);

// Makes the JsonObject unknown-key suggestions use the described keys (set_schema_key_source); idempotent.
void use_described_keys_for_suggestions();

}  // namespace dtes::cli
