// The /deployment section: defaults, and bad input rejected with InputError naming the JSON path.
#include <gtest/gtest.h>

#include <filesystem>

#include "baseline_mission.hpp"
#include "dtes/io.hpp"

using namespace dtes;
using namespace dtes::deployment;
using dtes::deployment::fixture::baseline;
namespace fixture = dtes::deployment::fixture;

namespace {
// Expects InputError whose message starts with `path` (JsonObject's "PATH: message" form) or contains it.
void expect_rejected(const std::vector<std::string>& overrides, const std::string& path) {
  try {
    baseline(overrides);
    ADD_FAILURE() << "accepted: " << overrides.front();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}
}  // namespace

TEST(Settings, BaselineParses) {
  const auto m = baseline();
  const auto* spec = std::get_if<ConstantThenBrakeLaw>(m.settings.law.spec());
  ASSERT_NE(spec, nullptr);
  EXPECT_EQ(spec->exit_velocity_m_s, 0.5);
  EXPECT_EQ(spec->brake_length_m, 19500.0);
  EXPECT_EQ(m.settings.initial_separation_rate_m_s, 0.5);  // defaults to the law's v0
  EXPECT_EQ(final_length_m(m.settings), 20000.0);
  EXPECT_EQ(m.common.deployed_length_m, 20000.0);
  EXPECT_EQ(m.settings.dimensions, 2);
}

TEST(Settings, LawParametersMustBeConsistent) {
  expect_rejected({"/deployment/law/brake_length_m=20000"}, "/deployment/law/brake_length_m");
  expect_rejected({"/deployment/law/brake_length_m=25000"}, "/deployment/law/brake_length_m");
  expect_rejected({"/deployment/law/initial_length_m=19500"}, "/deployment/law/initial_length_m");
  expect_rejected({"/deployment/law/initial_length_m=0"}, "/deployment/law/initial_length_m");
  expect_rejected({"/deployment/law/exit_velocity_m_s=0"}, "/deployment/law/exit_velocity_m_s");
  expect_rejected({"/deployment/law/exit_velocity_m_s=-0.5"}, "/deployment/law/exit_velocity_m_s");
  expect_rejected({"/deployment/law/kind=\"spiral\""}, "/deployment/law/kind");
  expect_rejected({"/deployment/law/final_length_m=\"far\""}, "/deployment/law/final_length_m");
  expect_rejected({"/deployment/law/spring_m=3"}, "/deployment/law/spring_m");
}

// A crawling law (1 µm/s over 19 499 m and a 500 m brake: 2.05e10 s, 650 years) asks for 2e9 samples of 10 s: refused; the
// message says the deployment is what makes the run long, with its length in days.
TEST(Settings, TooManySamplesSaysWhatMakesTheRunLong) {
  try {
    baseline({"/deployment/law/exit_velocity_m_s=1e-6"});
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("/deployment/output_interval_s"), std::string::npos) << w;
    EXPECT_NE(w.find("2.05e+10 s (2.373e+05 days: 2.05e+10 s of deployment by the law, 2e+04 s on station)"),
              std::string::npos) << w;
  }
}

TEST(Settings, TableLawErrorsNameTheRow) {
  const std::string kind = "/deployment/law={\"kind\":\"table\",\"initial_length_m\":1,";
  expect_rejected({kind + "\"table\":[[0,0.5],[100,0.5],[100,0]]}"}, "/deployment/law/table/2");
  expect_rejected({kind + "\"table\":[[0,0.5],[100,0.5],[50,0]]}"}, "/deployment/law/table/2");
  expect_rejected({kind + "\"table\":[[5,0.5],[100,0]]}"}, "/deployment/law/table/0");
  expect_rejected({kind + "\"table\":[[0,0.5],[100,0.2]]}"}, "/deployment/law/table/1");
  expect_rejected({kind + "\"table\":[[0,0.5],[100,-0.2],[200,0]]}"}, "/deployment/law/table/1");
  expect_rejected({kind + "\"table\":[[0,0.5],[100]]}"}, "/deployment/law/table/1");
  expect_rejected({kind + "\"table\":[[0,0.5],[100,0]],\"file\":\"x.csv\"}"}, "/deployment/law/");
  // A good table parses, and the final length is its integral.
  const auto m = baseline({kind + "\"table\":[[0,0.5],[1000,0.5],[2000,0]]}"});
  EXPECT_EQ(final_length_m(m.settings), 1 + 500 + 250);
  EXPECT_EQ(m.settings.law.t_deploy_end_s(), 2000);
}

// final_length_m scales the rows' speeds by one factor (times kept): l₀ ends at that length at the last row's time,
// each piece's speed in the rows' proportions (a reconstructed reference sampled in shape keeps its length and time).
TEST(Settings, TableLawScaledToAFinalLengthKeepsItsShapeAndDuration) {
  const std::string kind = "/deployment/law={\"kind\":\"table\",\"initial_length_m\":1,";
  const auto m = baseline({kind + "\"table\":[[0,0.5],[1000,0.5],[2000,0]],\"final_length_m\":1501}"});
  EXPECT_NEAR(final_length_m(m.settings), 1501, 1e-9);  // 750 m paid out by the rows, scaled by 2
  EXPECT_EQ(m.settings.law.t_deploy_end_s(), 2000);
  const auto& law = std::get<TableLaw>(*m.settings.law.spec());
  EXPECT_EQ(law.exit_velocity_m_s, (std::vector<double>{1.0, 1.0, 0.0}));
  expect_rejected({kind + "\"table\":[[0,0.5],[1000,0]],\"final_length_m\":1}"}, "/deployment/law/final_length_m");
  expect_rejected({kind + "\"table\":[[0,0],[1000,0]],\"final_length_m\":100}"}, "/deployment/law/final_length_m");
  expect_rejected({kind + "\"table\":[[0,0.5],[1000,0]],\"final_length_m\":-5}"}, "/deployment/law/final_length_m");
  expect_rejected({kind + "\"table\":[[0,1e-320],[1,0]],\"final_length_m\":1e300}"}, "/deployment/law/final_length_m");
}

TEST(Settings, RunOptionsAreRangeChecked) {
  expect_rejected({"/deployment/dimensions=4"}, "/deployment/dimensions");
  expect_rejected({"/deployment/dimensions=2.5"}, "/deployment/dimensions");
  expect_rejected({"/deployment/initial_out_of_plane_rate_rad_s=0.001"}, "/deployment/initial_out_of_plane_rate_rad_s");
  expect_rejected({"/deployment/tether_model=\"rope\""}, "/deployment/tether_model");
  expect_rejected({"/deployment/on_station_s=-1"}, "/deployment/on_station_s");
  expect_rejected({"/deployment/output_interval_s=0"}, "/deployment/output_interval_s");
  expect_rejected({"/deployment/output_interval_s=1e-6"}, "/deployment/output_interval_s");
  expect_rejected({"/deployment/relative_tolerance=0"}, "/deployment/relative_tolerance");
  expect_rejected({"/deployment/absolute_tolerance=0.1"}, "/deployment/absolute_tolerance");
  expect_rejected({"/deployment/initial_swing_rate_rad_s=\"fast\""}, "/deployment/initial_swing_rate_rad_s");
  expect_rejected({"/deployment/initial_separation_rate_m_s=-1"}, "/deployment/initial_separation_rate_m_s");
  expect_rejected({"/deployment/swing=1"}, "/deployment/swing");
}

TEST(Settings, ThreePhaseLawIsCheckedForConsistency) {
  const std::string law =
      "/deployment/law={\"kind\":\"three_phase\",\"initial_length_m\":1,\"exit_velocity_m_s\":0.5,"
      "\"brake_length_m\":19500,\"final_length_m\":20000,";
  const auto m = baseline({law + "\"acceleration_time_s\":100}"});
  ASSERT_TRUE(m.settings.law.spec() && std::holds_alternative<ThreePhaseLaw>(*m.settings.law.spec()));
  EXPECT_EQ(m.settings.initial_separation_rate_m_s, 0.0);  // the law's exit velocity at t = 0
  // 0.5 m/s reached only after 1e5 s: 25 000 m paid out, past the brake length.
  expect_rejected({law + "\"acceleration_time_s\":100000}"}, "/deployment/law/acceleration_time_s");
  expect_rejected({law + "\"acceleration_time_s\":-5}"}, "/deployment/law/acceleration_time_s");
  expect_rejected({law + "\"acceleration_time_s\":100,\"acceleration_profile\":\"cubic\"}"},
                  "/deployment/law/acceleration_profile");
  expect_rejected({law + "\"acceleration_time_s\":100,\"acceleration_profile\":\"linear_acceleration\","
                         "\"brake_length_m\":30000}"},
                  "/deployment/law/brake_length_m");
}

TEST(Settings, TableLawFromCsvFileReportsFileAndLine) {
  const auto dir = std::filesystem::temp_directory_path() / "dtes_deployment_test";
  std::filesystem::create_directories(dir);
  io::write_file_atomic(dir / "good.csv", "# exit-velocity profile\nt_s,exit_velocity_m_s\n0,0.5\n1000,0.5\n2000,0\n");
  io::write_file_atomic(dir / "bad.csv", "t_s,exit_velocity_m_s\n0,0.5\n1000,0.5\n900,0\n");
  nlohmann::json doc = fixture::baseline_json();
  doc["deployment"]["law"] = {{"kind", "table"}, {"initial_length_m", 1}, {"file", "good.csv"}};
  JsonObject dep(doc["deployment"], "/deployment");
  Common in_dir;
  in_dir.mission_dir = dir.string();
  const Settings s = parse_settings(dep, in_dir);
  EXPECT_EQ(final_length_m(s), 751.0);
  doc["deployment"]["law"]["file"] = "bad.csv";
  JsonObject dep2(doc["deployment"], "/deployment");
  try {
    parse_settings(dep2, in_dir);
    ADD_FAILURE() << "accepted a table with decreasing times";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:4"), std::string::npos) << e.what();
  }
}

TEST(Settings, BrakeDistanceIsTheAlternativeToBrakeLength) {
  // l1 = lf - 500 m: the paper's brake point, expressed so it follows the final length in a trade study.
  const auto m = baseline({"/deployment/law/brake_length_m=null", "/deployment/law/brake_distance_m=500",
                           "/deployment/law/final_length_m=30000"});
  EXPECT_DOUBLE_EQ(m.settings.law.t_decel_start_s(), (29500.0 - 1.0) / 0.5);
  EXPECT_DOUBLE_EQ(m.settings.law.t_deploy_end_s(), (29500.0 - 1.0) / 0.5 + 2 * 500.0 / 0.5);
  expect_rejected({"/deployment/law/brake_distance_m=500"}, "give exactly one of brake_length_m or brake_distance_m");
  expect_rejected({"/deployment/law/brake_length_m=null"}, "give exactly one of brake_length_m or brake_distance_m");
  expect_rejected({"/deployment/law/brake_length_m=null", "/deployment/law/brake_distance_m=20000"},
                  "/deployment/law/brake_distance_m");
}
