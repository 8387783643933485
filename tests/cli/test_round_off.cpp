// A law that brakes to rest ends at an exit velocity of exactly 0; in double precision v₀ − k·(t₂ − t₁) leaves a
// few ε·v₀ (issue #25 item 9: "4.44 × 10⁻¹⁶ m/s" in the report). The text and Markdown reports print 0; the JSON keeps
// the computed number.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_run.hpp"
#include "dtes/io.hpp"

namespace fs = std::filesystem;

namespace {

// v₀ = 0.3 m/s braking over the last 100 m to 2 km: k = v₀²/(2·100 m) = 4.5 × 10⁻⁴ m/s², t₂ − t₁ = 2·100/v₀ s, and
// v₀ − k(t₂ − t₁) = 0 exactly in real arithmetic; in doubles 0.3 − 4.5e-4 · 666.666… is −1.67 × 10⁻¹⁶.
std::string braking_mission(const fs::path& dir) {
  nlohmann::json m = nlohmann::json::parse(dtes::io::read_file(dtes::test::kBaselineMission));
  m["deployment"]["law"] = {{"kind", "constant_then_brake"}, {"initial_length_m", 1}, {"exit_velocity_m_s", 0.3},
                            {"brake_distance_m", 100}, {"final_length_m", 2000}};
  m["deployment"].erase("stability");
  m["deployment"]["on_station_s"] = 1000;
  const fs::path p = dir / "m.json";
  std::ofstream(p) << m.dump(2);
  return p.string();
}

// The value cell of the results row named `row` in a report text: the first non-blank token after the name.
std::string value_after(const std::string& text, const std::string& row) {
  const auto at = text.find(row);
  if (at == std::string::npos) return "(no row " + row + ")";
  std::size_t i = at + row.size();
  while (i < text.size() && (text[i] == ' ' || text[i] == '|')) ++i;
  std::size_t j = i;
  while (j < text.size() && text[j] != ' ' && text[j] != '|' && text[j] != '\n') ++j;
  return text.substr(i, j - i);
}

}  // namespace

TEST(RoundOff, ExitVelocityAtRestPrintsZeroAndTheJsonKeepsTheNumber) {
  const fs::path dir = dtes::test::fresh_temp_dir("round_off", "exit_velocity");
  const std::string m = braking_mission(dir);
  const auto json = dtes::test::dtes_run({"deploy", m, "--json"});
  ASSERT_EQ(json.code, 0) << json.err;
  const double v = nlohmann::json::parse(json.out)["deployment"]["final_exit_velocity_m_s"].get<double>();
  // The case is pure round-off: not exactly 0, and within a few ε·v₀ of it.
  EXPECT_NE(v, 0.0);
  EXPECT_LT(std::abs(v), 8 * 2.220446049250313e-16 * 0.3);

  const std::string row = "exit velocity l̇₀ at the end of deployment [m/s]";
  const auto text = dtes::test::dtes_run({"deploy", m});
  ASSERT_EQ(text.code, 0) << text.err;
  EXPECT_EQ(value_after(text.out, row), "0") << text.out;

  const fs::path out = dir / "rep";
  const auto rep = dtes::test::dtes_run({"report", m, "--only", "deployment", "--out", out.string()});
  ASSERT_EQ(rep.code, 0) << rep.err;
  EXPECT_EQ(value_after(dtes::io::read_file(out / "m.md"), row), "0");
  EXPECT_EQ(value_after(dtes::io::read_file(out / "m.txt"), row), "0");
}
