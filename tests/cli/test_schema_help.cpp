// `dtes help schema PATH` prints the README's schema row of a key (issue #15); every key of every shipped mission
// and of every `dtes init` starter has a row, so a key added without documenting it fails here.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_run.hpp"
#include "dtes/cli/init.hpp"
#include "dtes/cli/schema_help.hpp"
#include "dtes/io.hpp"

namespace {
using dtes::test::CliRun;
using dtes::test::dtes_run;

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

std::vector<std::string> undocumented(const nlohmann::json& mission) {
  std::vector<std::string> keys, missing;
  keys_of(mission, "", keys);
  for (const auto& k : keys)
    if (!dtes::cli::find_schema_row(k).row) missing.push_back(k);
  return missing;
}
}  // namespace

TEST(SchemaHelp, EveryKeyOfEveryShippedMissionHasAReadmeRow) {
  std::size_t missions = 0;
  for (const auto& f : std::filesystem::directory_iterator(std::string(DTES_SOURCE_DIR) + "/mission_configs")) {
    if (f.path().extension() != ".json") continue;
    const auto doc = nlohmann::json::parse(dtes::io::read_file(f.path().string()));
    if (doc.value("schema", "") != "dtes-mission/1") continue;
    ++missions;
    for (const auto& k : undocumented(doc)) ADD_FAILURE() << f.path().filename() << ": " << k << " has no README row";
  }
  EXPECT_GE(missions, 6u);
  for (const auto& kind : dtes::cli::starter_kinds())
    for (const auto& k : undocumented(dtes::cli::starter_mission(kind).mission))
      ADD_FAILURE() << "dtes init --kind " << kind << ": " << k << " has no README row";
}

TEST(SchemaHelp, PrintsUnitTypeBoundsAndMeaning) {
  const CliRun r = dtes_run({"help", "schema", "/tether/diameter_m"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("unit:     m\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("type:     number in [1e-6, 0.1]; or give `linear_density_tex`"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("one strand's diameter"), std::string::npos) << r.out;
  const CliRun rate = dtes_run({"help", "schema", "/orbit/rate_rad_s"});
  EXPECT_NE(rate.out.find("unit:     rad/s"), std::string::npos) << rate.out;
  EXPECT_NE(rate.out.find("default `\"from_mu\"`"), std::string::npos) << rate.out;
  // A section table's row gives the default.
  const CliRun lethal = dtes_run({"help", "schema", "/debris/lethal_ratio"});
  EXPECT_NE(lethal.out.find("default:  1/3"), std::string::npos) << lethal.out;
}

TEST(SchemaHelp, AStructuredFieldIsFoundInItsParentsRow) {
  const auto m = dtes::cli::find_schema_row("/deployment/law/deployer/brake_turns_max");
  ASSERT_TRUE(m.row);
  EXPECT_FALSE(m.exact);
  EXPECT_EQ(m.row->paths.front(), "/deployment/law/deployer");
  // Array indices are skipped; "…/mass_kg" continues /bodies/main and /bodies/sub.
  EXPECT_TRUE(dtes::cli::find_schema_row("/debris/flux/0/kind").row);
  EXPECT_TRUE(dtes::cli::find_schema_row("/bodies/sub/mass_kg").exact);
}

TEST(SchemaHelp, AnUndocumentedKeyIsAnError) {
  const CliRun r = dtes_run({"help", "schema", "/tether/colour"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("help schema /tether/colour: no row"), std::string::npos) << r.err;
  EXPECT_EQ(dtes::cli::unit_of_key("exit_velocity_m_s"), "m/s");
  EXPECT_EQ(dtes::cli::unit_of_key("density_kg_m3"), "kg/m³");
}
