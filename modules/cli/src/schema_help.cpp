// `dtes help schema PTR` and the generated Markdown tables, from the parsers' described schema (schema_describe.cpp).
#include "dtes/cli/schema_help.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "app_options.hpp"
#include "dtes/error.hpp"
#include "dtes/json_reader.hpp"

namespace dtes::cli {

namespace {

std::string parent_of(const std::string& path) { return path.substr(0, path.find_last_of('/')); }

std::string quoted_list(const std::vector<std::string>& options) {
  std::string out;
  for (const auto& o : options) out += (out.empty() ? "\"" : ", \"") + o + "\"";
  return out;
}

bool has_children(const SchemaFields& fields, const std::string& path) {
  return std::any_of(fields.begin(), fields.end(), [&](const auto& e) {
    return e.second.known() && e.first != path && parent_of(e.first) == path;
  });
}

// The type in words: the call site's words, else the accessor's and its bound's.
std::string type_words(const SchemaFields& fields, const SchemaField& f) {
  if (!f.type_words.empty()) return f.type_words;
  std::vector<std::string> words;
  for (FieldType t : f.types) {
    switch (t) {
      case FieldType::number:
      case FieldType::integer: words.push_back(f.expected.empty() ? "a number" : f.expected); break;
      case FieldType::boolean: words.push_back("true or false"); break;
      case FieldType::string: words.push_back("a string"); break;
      case FieldType::choice: words.push_back("one of " + quoted_list(f.options)); break;
      case FieldType::numbers:
        words.push_back(fmt::format("an array of {}numbers{}", f.min_items > 1 ? fmt::format("≥ {} ", f.min_items) : "",
                                    f.expected.empty() || f.expected == "a finite number" ? "" : " (each " + f.expected + ")"));
        break;
      case FieldType::strings: words.push_back(f.min_items == 0 ? "an array of strings" : "a non-empty array of strings"); break;
      case FieldType::object: words.push_back("an object"); break;
      case FieldType::any: break;
    }
  }
  if (words.empty()) words.push_back(has_children(fields, f.path) ? "an object" : "a JSON value");
  if (f.array_form) words.push_back("an array of such objects");
  std::string out;
  for (const auto& w : words)
    if (out.find(w) == std::string::npos) out += (out.empty() ? "" : ", or ") + w;
  return out;
}

std::string branches_text(const SchemaFields& fields, const SchemaField& f) {
  std::string out;
  for (const auto& b : field_branches(fields, f)) out += (out.empty() ? "" : " or ") + b;
  return out;
}

// "required", "default 0.9", "optional", or the call site's words; with the branch it belongs to.
std::string presence_words(const SchemaFields& fields, const SchemaField& f) {
  std::string out;
  if (!f.presence.empty()) out = f.presence.rfind("default ", 0) == 0 ? f.presence.substr(8) : f.presence;
  else if (f.fallback.is_number_float()) out = fmt::format("{}", f.fallback.get<double>());
  else if (!f.fallback.is_null()) out = f.fallback.is_string() ? "`" + f.fallback.dump() + "`" : f.fallback.dump();
  else out = field_required(fields, f) ? "required" : "optional";
  if (const std::string b = branches_text(fields, f); !b.empty()) out += fmt::format(" (with {})", b);
  return out;
}

const SchemaField* find_field(const std::string& kind, const std::string& path) {
  const SchemaFields& fields = described_schema(kind);
  const auto it = fields.find(path);
  return it == fields.end() || (!it->second.known() && !has_children(fields, path)) ? nullptr : &it->second;
}

std::string cell(std::string s) {
  for (std::size_t at = s.find('|'); at != std::string::npos; at = s.find('|', at + 2)) s.replace(at, 1, "\\|");
  return s;
}

}  // namespace

std::string schema_help(const std::string& pointer) {
  if (!is_json_pointer(pointer)) throw InputError("help schema: " + not_a_json_pointer(pointer));
  const std::string path = schema_path(pointer == "/" ? "" : pointer);
  for (const auto& kind : schema_kinds()) {
    const SchemaField* f = find_field(kind, path);
    if (!f) continue;
    const SchemaFields& fields = described_schema(kind);
    std::string out = pointer + "\n";
    out += fmt::format("  unit:     {}\n", f->unit.empty() ? "none (a count, a ratio, a name or an object)" : f->unit);
    out += fmt::format("  type:     {}\n", type_words(fields, *f));
    out += fmt::format("  default:  {}\n", presence_words(fields, *f));
    if (!f->meaning.empty()) out += fmt::format("  meaning:  {}\n", f->meaning);
    std::vector<const SchemaField*> children;
    for (const auto& [p, c] : fields)
      if (c.known() && p != path && parent_of(p) == path) children.push_back(&c);
    std::sort(children.begin(), children.end(), [](auto* a, auto* b) { return a->order < b->order; });
    std::string keys;
    for (const SchemaField* c : children) keys += (keys.empty() ? "" : ", ") + c->path.substr(path.size() + 1);
    if (!keys.empty()) out += fmt::format("  keys:     {} (dtes help schema {}/KEY)\n", keys, path);
    out += fmt::format("  (the {} file's schema as its parsers read it: schema/dtes-{}.schema.json)\n", kind, kind);
    return out;
  }
  throw InputError(fmt::format("help schema {}: no parser of a mission, trade-study or optimization file reads this "
                               "key (a JSON pointer such as /tether/diameter_m)", pointer));
}

std::string schema_markdown(const std::string& kind, const std::string& pointer, int depth) {
  const SchemaFields& fields = described_schema(kind);
  const std::string base = schema_path(pointer == "/" ? "" : pointer);
  if (!base.empty() && !find_field(kind, base))
    throw InputError(fmt::format("help schema --markdown {}: no parser of the {} file reads this key", pointer, kind));
  std::vector<const SchemaField*> rows;
  for (const auto& [p, f] : fields) {
    if (!f.known() || p == base || p.rfind(base + "/", 0) != 0) continue;
    const std::string rel = p.substr(base.size() + 1);
    const int level = static_cast<int>(std::count(rel.begin(), rel.end(), '/')) + 1;
    if (depth > 0 && level > depth) continue;
    // The whole file's table stops at its optional sections (each has its own table).
    if (base.empty() && level > 1) {
      const SchemaField& top = fields.at(p.substr(0, p.find('/', 1)));
      if (!field_required(fields, top)) continue;
    }
    rows.push_back(&f);
  }
  std::sort(rows.begin(), rows.end(), [](const SchemaField* a, const SchemaField* b) { return a->order < b->order; });
  std::string out = "| key | type | default | unit | meaning |\n|---|---|---|---|---|\n";
  for (const SchemaField* f : rows)
    out += fmt::format("| `{}` | {} | {} | {} | {} |\n", base.empty() ? f->path : f->path.substr(base.size() + 1),
                       cell(type_words(fields, *f)), cell(presence_words(fields, *f)), cell(f->unit.empty() ? "–" : f->unit),
                       cell(f->meaning));
  return out;
}

Doc section_doc(const std::string& section) {
  return Doc{fmt::format("the {0} analysis: present means it is part of the mission (`dtes report` runs it); how it "
                         "works: modules/{0}/README.md", section),
             "optional"};
}

std::string schema_help_command(const std::vector<std::string>& args) {
  const std::string usage = "help schema: expected PTR, --markdown PTR [--kind mission|sweep|optimize] [--depth N], "
                            "or --json-schema mission|sweep|optimize";
  if (args.size() == 1 && !args[0].empty() && args[0][0] == '/') return schema_help(args[0]);
  if (args.size() == 2 && args[0] == "--json-schema") return json_schema(args[1]).dump(2) + "\n";
  if (args.size() >= 2 && args[0] == "--markdown") {
    std::string kind = "mission";
    int depth = 0;
    for (std::size_t i = 2; i < args.size(); i += 2) {
      if (i + 1 >= args.size()) throw app::UsageError(usage);
      // Each option once, as every command's options: a repeat silently took the last value.
      for (std::size_t k = 2; k < i; k += 2)
        if (args[k] == args[i]) throw app::UsageError(fmt::format("help schema: {} given more than once", args[i]));
      if (args[i] == "--kind") kind = args[i + 1];
      else if (args[i] == "--depth" && args[i + 1].size() == 1 && args[i + 1][0] >= '0' && args[i + 1][0] <= '9')
        depth = args[i + 1][0] - '0';
      else throw app::UsageError(usage);
    }
    return schema_markdown(kind, args[1], depth);
  }
  throw app::UsageError(usage);
}

}  // namespace dtes::cli
