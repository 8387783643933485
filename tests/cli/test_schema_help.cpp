// The schema as the parsers read it (issue #23 item 1): `dtes help schema`, the generated README tables and the
// JSON Schema files all come from the describe pass (schema_describe.cpp). These tests prove the describe corpus
// covers what users write (every key of every shipped file, every branch of every "kind"), that the committed
// generated files are current, and that the help and the unknown-key suggestions read the same record.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <variant>

#include "cli_run.hpp"
#include "dtes/cli/init.hpp"
#include "dtes/cli/schema_help.hpp"
#include "dtes/debris/model.hpp"
#include "dtes/io.hpp"

namespace {
using dtes::test::CliRun;
using dtes::test::dtes_run;
namespace fs = std::filesystem;

const std::string kSource = DTES_SOURCE_DIR;

void keys_of(const nlohmann::json& v, const std::string& path, std::vector<std::string>& out) {
  if (v.is_object()) {
    for (auto it = v.begin(); it != v.end(); ++it) {
      out.push_back(path + "/" + it.key());
      keys_of(it.value(), path + "/" + it.key(), out);
    }
  } else if (v.is_array()) {
    for (std::size_t i = 0; i < v.size(); ++i) keys_of(v[i], path + "/" + std::to_string(i), out);
  }
}

// Keys of `doc` no accessor of the parsers read (the value of a raw field, e.g. a table's rows, is not a key).
std::vector<std::string> undescribed(const nlohmann::json& doc, const std::string& kind) {
  const auto& fields = dtes::cli::described_schema(kind);
  std::vector<std::string> keys, missing;
  keys_of(doc, "", keys);
  for (const auto& k : keys) {
    const std::string path = dtes::schema_path(k);
    const auto it = fields.find(path);
    bool inside_raw = false;  // below a value read whole (raw) and not as an object
    for (auto p = path.substr(0, path.find_last_of('/')); !p.empty(); p = p.substr(0, p.find_last_of('/'))) {
      const auto f = fields.find(p);
      if (f != fields.end() && f->second.types.count(dtes::FieldType::any) && !f->second.object_form &&
          !f->second.array_form)
        inside_raw = true;
    }
    if (!inside_raw && (it == fields.end() || it->second.types.empty())) missing.push_back(k);
  }
  return missing;
}

std::string kind_of(const nlohmann::json& doc) {
  const std::string s = doc.value("schema", "");
  return s == "dtes-mission/1" ? "mission" : s == "dtes-sweep/1" ? "sweep" : s == "dtes-optimize/1" ? "optimize" : "";
}
}  // namespace

TEST(SchemaHelp, EveryKeyOfEveryShippedFileIsReadByAParser) {
  std::size_t files = 0;
  for (const char* dir : {"/mission_configs", "/examples", "/schema/describe"})
    for (const auto& f : fs::directory_iterator(kSource + dir)) {
      if (f.path().extension() != ".json") continue;
      const auto doc = nlohmann::json::parse(dtes::io::read_file(f.path().string()));
      const std::string kind = kind_of(doc);
      ASSERT_FALSE(kind.empty()) << f.path();
      ++files;
      for (const auto& k : undescribed(doc, kind)) ADD_FAILURE() << f.path().filename() << ": " << k;
    }
  EXPECT_GE(files, 25u);
  for (const auto& kind : dtes::cli::starter_kinds())
    for (const auto& k : undescribed(dtes::cli::starter_mission(kind).mission, "mission"))
      ADD_FAILURE() << "dtes init --kind " << kind << ": " << k;
}

TEST(SchemaHelp, TheCorpusTakesEveryBranch) {
  // Every option of a branch choice ("kind", "basis") was read by some corpus file, so the keys of its branch are in
  // the schema (the kinds that read a file the mission names, MASTER spectra, through the describe inputs' files in
  // the shipped data: schema/describe/README.md).
  std::size_t branches = 0;
  for (const auto& kind : dtes::cli::schema_kinds())
    for (const auto& [path, f] : dtes::cli::described_schema(kind)) {
      const std::string key = path.substr(path.find_last_of('/') + 1);
      if (!f.types.count(dtes::FieldType::choice) || (key != "kind" && key != "basis")) continue;
      for (const auto& option : f.options) {
        ++branches;
        if (!f.value_visits.count(option))
          ADD_FAILURE() << kind << " " << path << " = " << option << ": no describe input takes this branch";
      }
    }
  EXPECT_GE(branches, 30u);
  // A key asked with has() but never read would have no type: a describe input should give it, or the call site
  // documents it (JsonObject::document) when it names a file the compiled-in corpus cannot carry.
  for (const auto& kind : dtes::cli::schema_kinds())
    for (const auto& [path, f] : dtes::cli::described_schema(kind))
      if (f.probed && f.types.empty() && !f.array_form && !path.empty())
        ADD_FAILURE() << kind << " " << path << ": asked but never read by the corpus";
}

TEST(SchemaHelp, GeneratedFilesAreCurrent) {
  // The bytes scripts/generate-schema writes, compared with the committed ones.
  for (const auto& kind : dtes::cli::schema_kinds()) {
    const std::string file = kSource + "/schema/dtes-" + kind + ".schema.json";
    EXPECT_EQ(dtes::io::read_file(file), dtes::cli::json_schema(kind).dump(2) + "\n")
        << file << " is stale: run scripts/generate-schema";
  }
  const std::regex block(R"(<!-- BEGIN generated schema (.*?) -->\n([\s\S]*?)<!-- END generated schema -->)");
  std::size_t blocks = 0;
  std::vector<std::string> readmes = {kSource + "/README.md"};
  for (const auto& m : fs::directory_iterator(kSource + "/modules"))
    if (fs::exists(m.path() / "README.md")) readmes.push_back((m.path() / "README.md").string());
  for (const auto& readme : readmes) {
    const std::string text = dtes::io::read_file(readme);
    for (std::sregex_iterator it(text.begin(), text.end(), block), end; it != end; ++it, ++blocks) {
      std::istringstream args((*it)[1].str());
      std::vector<std::string> argv = {"--markdown"};
      for (std::string a; args >> a;) argv.push_back(a);
      EXPECT_EQ((*it)[2].str(), dtes::cli::schema_help_command(argv))
          << readme << ": the block \"" << (*it)[1] << "\" is stale: run scripts/generate-schema";
    }
  }
  EXPECT_GE(blocks, 9u);
}

TEST(SchemaHelp, PrintsUnitTypeDefaultBoundsAndMeaning) {
  const CliRun r = dtes_run({"help", "schema", "/tether/diameter_m"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("unit:     m\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("type:     a tether strand's diameter in [1e-06, 0.1] m\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("default:  required, or give `linear_density_tex`\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("meaning:  one strand's diameter\n"), std::string::npos) << r.out;
  // The accessor's own default and bound, with no words at the call site.
  const CliRun lethal = dtes_run({"help", "schema", "/debris/lethal_ratio"});
  EXPECT_NE(lethal.out.find("type:     a number in (0, 10]\n"), std::string::npos) << lethal.out;
  EXPECT_NE(lethal.out.find("default:  1/3\n"), std::string::npos) << lethal.out;
  const CliRun knots = dtes_run({"help", "schema", "/tether/knots"});
  EXPECT_NE(knots.out.find("type:     an integer in [0, 1000000000]\n"), std::string::npos) << knots.out;
  EXPECT_NE(knots.out.find("default:  0\n"), std::string::npos) << knots.out;
  // Array indices are not keys; a key of one branch says which.
  const CliRun year = dtes_run({"help", "schema", "/debris/flux/0/year"});
  EXPECT_NE(year.out.find("(with kind = kessler)"), std::string::npos) << year.out;
}

TEST(SchemaHelp, TheDriftsOfTheHandWrittenTablesAreGone) {
  // Issue #23: brake_distance_m showed its parent's "required"; /lifetime listed no keys.
  const CliRun brake = dtes_run({"help", "schema", "/deployment/law/brake_distance_m"});
  EXPECT_EQ(brake.out.find("default:  required"), std::string::npos) << brake.out;
  EXPECT_NE(brake.out.find("unit:     m\n"), std::string::npos) << brake.out;
  const CliRun lifetime = dtes_run({"help", "schema", "/lifetime"});
  EXPECT_NE(lifetime.out.find("keys:     atmosphere, "), std::string::npos) << lifetime.out;
  EXPECT_NE(lifetime.out.find("reentry_altitude_km"), std::string::npos) << lifetime.out;
  const CliRun mass = dtes_run({"help", "schema", "/bodies/sub/mass_kg"});
  EXPECT_NE(mass.out.find("default:  required\n"), std::string::npos) << mass.out;
  EXPECT_NE(mass.out.find("type:     a body's mass in [0.001, 500000] kg\n"), std::string::npos) << mass.out;
}

TEST(SchemaHelp, TheSweepAndOptimizationFilesAreDescribedToo) {
  const CliRun samples = dtes_run({"help", "schema", "/samples"});
  EXPECT_NE(samples.out.find("sweep file's schema"), std::string::npos) << samples.out;
  const CliRun algorithm = dtes_run({"help", "schema", "/solver/algorithm"});
  EXPECT_NE(algorithm.out.find("optimize file's schema"), std::string::npos) << algorithm.out;
  EXPECT_NE(algorithm.out.find("LN_COBYLA"), std::string::npos) << algorithm.out;
}

// A variable's start lies in that variable's own [min, max]: the JSON Schema gave it the one describe input's
// [0, 10] (read once, so the bound looked fixed), and a validator refused a valid file starting at 40 000 knots.
TEST(SchemaHelp, AVariablesStartHasTheVariablesOwnBounds) {
  const nlohmann::json schema = dtes::cli::json_schema("optimize");
  const nlohmann::json& start = schema["properties"]["variables"]["items"]["properties"]["start"];
  ASSERT_TRUE(start.is_object()) << schema["properties"]["variables"].dump();
  EXPECT_FALSE(start.contains("minimum")) << start.dump();
  EXPECT_FALSE(start.contains("maximum")) << start.dump();
  const CliRun help = dtes_run({"help", "schema", "/variables/start"});
  EXPECT_NE(help.out.find("its bounds depend on other fields"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("kind = continuous or kind = integer"), std::string::npos) << help.out;
}

TEST(SchemaHelp, AnUnreadKeyIsAnError) {
  const CliRun r = dtes_run({"help", "schema", "/tether/colour"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("help schema /tether/colour: no parser"), std::string::npos) << r.err;
  EXPECT_EQ(dtes::unit_of_key("exit_velocity_m_s"), "m/s");
  EXPECT_EQ(dtes::unit_of_key("density_kg_m3"), "kg/m³");
  EXPECT_EQ(dtes_run({"help", "schema", "--json-schema", "missions"}).code, 2);
}

// --kind and --depth once each, as every command's options (a repeat silently took the last value).
TEST(SchemaHelp, ARepeatedMarkdownOptionIsRefused) {
  for (const char* option : {"--depth", "--kind"}) {
    const std::string first = option == std::string("--depth") ? "1" : "mission";
    const std::string second = option == std::string("--depth") ? "2" : "sweep";
    const CliRun r = dtes_run({"help", "schema", "--markdown", "/tether", option, first, option, second});
    EXPECT_EQ(r.code, 2) << option;
    EXPECT_NE(r.err.find(std::string("help schema: ") + option + " given more than once"), std::string::npos) << r.err;
  }
  EXPECT_EQ(dtes_run({"help", "schema", "--markdown", "/tether", "--kind", "mission", "--depth", "1"}).code, 0);
}

TEST(SchemaHelp, UnknownKeysAreMatchedAgainstEveryBranchOfTheSchema) {
  // A Grün key in a Kessler source: the Kessler branch never asks for it, the described schema knows it.
  const auto dir = dtes::test::fresh_temp_dir("schema", "suggest");
  const std::string mission = (dir / "m.json").string();
  fs::copy_file(kSource + "/mission_configs/two_cubesats.json", mission);
  const CliRun r = dtes_run({"validate", mission, "--set", "/debris/flux/0/particle_densty_kg_m3=2500"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/debris/flux/0/particle_densty_kg_m3: unknown key: did you mean particle_density_kg_m3?"),
            std::string::npos) << r.err;
  const CliRun tether = dtes_run({"validate", mission, "--set", "/tether/diametr_m=5e-4"});
  EXPECT_NE(tether.err.find("did you mean diameter_m?"), std::string::npos) << tether.err;
}

TEST(SchemaHelp, TheMasterSourceAndTheFileBranchesAreDescribed) {
  // The MASTER keys come from the describe inputs that read the shipped synthetic sample (schema/describe/README.md).
  for (const char* key : {"file", "quantity", "sources", "meteoroid_sources", "uncertainty", "sigma_file"}) {
    const CliRun r = dtes_run({"help", "schema", std::string("/debris/flux/0/") + key});
    EXPECT_EQ(r.code, 0) << key << ": " << r.err;
    EXPECT_NE(r.out.find("kind = master"), std::string::npos) << key << ":\n" << r.out;
  }
  const CliRun sigma = dtes_run({"help", "schema", "/debris/flux/sigma_file"});
  EXPECT_NE(sigma.out.find("meaning:  another name for the 1-σ file\n"), std::string::npos) << sigma.out;
  // The space-weather file is read under both kinds that take one.
  const CliRun weather = dtes_run({"help", "schema", "/lifetime/atmosphere/space_weather_file"});
  EXPECT_NE(weather.out.find("kind = f107"), std::string::npos) << weather.out;
  EXPECT_NE(weather.out.find("kind = nrlmsise00"), std::string::npos) << weather.out;
  // A misspelt MASTER key gets the suggestion from the same record.
  const auto dir = dtes::test::fresh_temp_dir("schema", "master");
  const std::string mission = (dir / "m.json").string();
  fs::copy_file(kSource + "/schema/describe/debris_master_sigma.json", mission);
  const CliRun ok = dtes_run({"validate", mission});
  EXPECT_EQ(ok.code, 0) << ok.err;
  const CliRun r = dtes_run({"validate", mission, "--set", "/debris/flux/0/sigma_fle=\"x.sigm\""});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/debris/flux/0/sigma_fle: unknown key: did you mean sigma_file?"), std::string::npos) << r.err;
}

TEST(SchemaHelp, EachFluxKindDeclaresTheKeysItsParserReads) {
  // A flux kind's kKeys (flux_kind.hpp: another kind's key is refused by them) against the keys the describe pass
  // saw its parser read on its branch: a key read but not declared, or declared but never read, fails.
  const auto& fields = dtes::cli::described_schema("mission");
  std::size_t kinds = 0;
  for (const std::string base : {"/debris/flux", "/debris/environment/alternative"})
    [&]<std::size_t... I>(std::index_sequence<I...>) {
      (..., [&] {
        using Spec = std::variant_alternative_t<I, dtes::debris::FluxModel>;
        ++kinds;
        std::set<std::string> declared(Spec::kKeys.begin(), Spec::kKeys.end()), read;
        const std::string branch = "kind = " + std::string(Spec::kName);
        for (const auto& [path, f] : fields) {
          if (path.rfind(base + "/", 0) != 0 || path.find('/', base.size() + 1) != std::string::npos) continue;
          const std::string key = path.substr(base.size() + 1);
          if (key == "kind" || f.types.empty()) continue;
          const auto branches = dtes::field_branches(fields, f);
          if (branches.empty() || std::find(branches.begin(), branches.end(), branch) != branches.end())
            read.insert(key);
        }
        EXPECT_EQ(declared, read) << base << " " << branch;
      }());
    }(std::make_index_sequence<std::variant_size_v<dtes::debris::FluxModel>>{});
  EXPECT_EQ(kinds, 2 * std::variant_size_v<dtes::debris::FluxModel>);
}
