// `dtes init` writes a starter mission that validates as written, with its notes beside it; `dtes help materials`
// lists the materials table with its sources (issue #15).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include "cli_run.hpp"
#include "dtes/cli/mission.hpp"
#include "dtes/cli/registry.hpp"
#include "dtes/constants.hpp"
#include "dtes/io.hpp"
#include "dtes/report.hpp"

namespace {
using dtes::test::CliRun;
using dtes::test::dtes_run;

dtes::cli::Mission load(const std::string& file) { return dtes::cli::load_mission(file, {}); }
}  // namespace

TEST(Init, CubesatPairIsTheTwoCubesatsTwoKilometreSingleStrandAt500km) {
  const auto dir = dtes::test::fresh_temp_dir("init", "cubesat");
  const std::string file = (dir / "two_cubesats.json").string();
  const CliRun r = dtes_run({"init", "--kind", "cubesat-pair", "--out", file});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote " + file), std::string::npos) << r.out;
  EXPECT_EQ(dtes_run({"validate", file}).code, 0);
  const auto m = load(file);
  EXPECT_NEAR(m.common.orbit.altitude_m(), 500e3, 1e-6);
  EXPECT_TRUE(m.common.orbit.rate_from_mu);
  EXPECT_DOUBLE_EQ(m.common.deployed_length_m, 2000);
  EXPECT_EQ(m.common.tether.strands, 1);
  EXPECT_EQ(m.common.tether.material, "Dyneema SK75 (UHMWPE)");
  EXPECT_LT(m.common.main.mass_kg, 5);  // CubeSats
  EXPECT_TRUE(m.deployment && m.debris && m.survivability && m.lifetime);
  const std::string notes = dtes::io::read_file((dir / "two_cubesats.notes.txt").string());
  EXPECT_NE(notes.find("/orbit/altitude_km 500"), std::string::npos) << notes;
  // The starter flies from today (issue #25 item 5), not from the lifetime module's assumed 1997, and says so.
  ASSERT_TRUE(m.common.orbit.epoch_unix_s.has_value());
  const double now_s = static_cast<double>(
      std::chrono::duration_cast<std::chrono::seconds>(std::chrono::system_clock::now().time_since_epoch()).count());
  EXPECT_LE(std::abs(*m.common.orbit.epoch_unix_s - now_s), 2 * 86400.0);
  EXPECT_NE(notes.find("/orbit/epoch_utc " + m.common.orbit.epoch_utc + ": ASSUMED, the day dtes init ran"),
            std::string::npos) << notes;
}

// The starter is a design its notes can stand behind: its deployment is nominal (the notes: about 6° after the stop,
// where the paper's 0.5 m/s would leave 34°) and its orbit outlives its 30-day mission (about 46 days).
TEST(Init, CubesatPairDeploysNominallyAndOutlivesItsMission) {
  const auto dir = dtes::test::fresh_temp_dir("init", "cubesat_verdicts");
  const std::string file = (dir / "starter.json").string();
  ASSERT_EQ(dtes_run({"init", "--kind", "cubesat-pair", "--out", file}).code, 0);
  auto m = load(file);
  const auto r = dtes::cli::run_analyses(m, {dtes::cli::Analysis::deployment, dtes::cli::Analysis::lifetime});
  ASSERT_TRUE(r.deployment && r.lifetime);
  EXPECT_EQ(r.deployment->verdict.level, dtes::deployment::VerdictLevel::nominal);
  EXPECT_EQ(r.deployment->slack_events, 0);
  EXPECT_EQ(r.deployment->unresolved_slack_switches, 0) << "the starter's 1e-10 resolves the near-zero tension";
  EXPECT_NEAR(r.deployment->libration_amplitude_rad * 180 / M_PI, 6, 1);
  EXPECT_NEAR(r.lifetime->lifetime_days, 46.3, 0.5);
  for (const auto& w : dtes::cli::mission_warnings(m, r)) EXPECT_NE(w.code, "mission_outlives_orbit") << w.message;
  auto fast = dtes::cli::load_mission(file, {"/deployment/law/exit_velocity_m_s=0.5"});
  const auto rf = dtes::cli::run_analyses(fast, {dtes::cli::Analysis::deployment});
  EXPECT_NEAR(rf.deployment->libration_amplitude_rad * 180 / M_PI, 34, 1) << "what the notes say 0.5 m/s gives";
  EXPECT_EQ(rf.deployment->verdict.level, dtes::deployment::VerdictLevel::fails);
}

// In 3-D the large-libration warning reads the angle from the local vertical, as the verdict does (MODEL.md §6.1),
// and says both parts: an out-of-plane swing with a small in-plane one is as far from the small-angle law. A run of
// the starter released 0.6 rad (34°) out of the plane, then the same result with its in-plane maximum set to 5°.
TEST(Init, AnOutOfPlaneSwingIsALargeLibrationIn3D) {
  const auto dir = dtes::test::fresh_temp_dir("init", "out_of_plane");
  const std::string file = (dir / "m.json").string();
  ASSERT_EQ(dtes_run({"init", "--kind", "cubesat-pair", "--out", file, "--quiet"}).code, 0);
  auto warning = [](const dtes::cli::Mission& m, const dtes::cli::Results& r) -> std::string {
    for (const auto& w : dtes::cli::mission_warnings(m, r))
      if (w.code == "large_libration") return w.message;
    return "";
  };
  auto plane = dtes::cli::load_mission(file, {"/deployment/dimensions=3"});
  const auto rp = dtes::cli::run_analyses(plane, {dtes::cli::Analysis::deployment});
  EXPECT_NEAR(rp.deployment->max_vertical_angle_rad, rp.deployment->max_libration_rad, 1e-12) << "no out-of-plane";
  auto tilted = dtes::cli::load_mission(file, {"/deployment/dimensions=3",
                                               "/deployment/initial_out_of_plane_angle_rad=0.6"});
  auto rt = dtes::cli::run_analyses(tilted, {dtes::cli::Analysis::deployment});
  auto& d = *rt.deployment;
  EXPECT_GE(d.max_vertical_angle_rad, 0.6 - 1e-9) << "at least the release angle";
  EXPECT_GE(d.max_vertical_angle_rad, d.max_libration_rad);
  EXPECT_GE(d.max_vertical_angle_rad, d.vertical_amplitude_rad);
  d.max_libration_rad = 5 * M_PI / 180;
  const std::string msg = warning(tilted, rt);
  EXPECT_NE(msg.find(dtes::report::num(d.max_vertical_angle_rad * 180 / M_PI, 3) + "° from the local vertical"),
            std::string::npos) << msg;
  EXPECT_NE(msg.find("|θ| up to 5°"), std::string::npos) << msg;
  d.dimensions = 2;  // the same numbers read as a plane run: |θ| = 5° only
  EXPECT_EQ(warning(tilted, rt), "");
}

// Without /orbit/epoch_utc every decay date counts from the assumed 1997-01-01: a warning says so before the numbers.
TEST(Init, AnAssumedEpochIsAWarning) {
  const auto dir = dtes::test::fresh_temp_dir("init", "epoch");
  const std::string file = (dir / "m.json").string();
  ASSERT_EQ(dtes_run({"init", "--kind", "cubesat-pair", "--out", file, "--quiet"}).code, 0);
  auto with = [&](bool epoch) {
    auto m = dtes::cli::load_mission(file, epoch ? std::vector<std::string>{}
                                                 : std::vector<std::string>{"/orbit/epoch_utc=null"});
    dtes::cli::request_outputs(m, {{"lifetime.epoch_note"}, false});  // the headline's decay alone
    const auto r = dtes::cli::run_analyses(m, {dtes::cli::Analysis::lifetime});
    return dtes::cli::mission_warnings(m, r);
  };
  auto has_epoch_warning = [](const std::vector<dtes::report::Warning>& w) {
    return std::any_of(w.begin(), w.end(), [](const dtes::report::Warning& x) {
      return x.code == "epoch_assumed" && x.path == "/orbit/epoch_utc" &&
             x.message.find("1997-01-01 assumed") != std::string::npos;
    });
  };
  EXPECT_FALSE(has_epoch_warning(with(true)));
  EXPECT_TRUE(has_epoch_warning(with(false)));
}

TEST(Init, PaperBaselineHasThePapersTether) {
  const CliRun r = dtes_run({"init", "--kind", "paper-baseline", "--quiet"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const auto dir = dtes::test::fresh_temp_dir("init", "paper");
  const std::string file = (dir / "p.json").string();
  dtes::io::write_file_atomic(file, r.out);
  const auto m = load(file);
  EXPECT_DOUBLE_EQ(m.common.tether.youngs_modulus_Pa, 5e10);  // the README's reconstruction, given over the table's
  EXPECT_DOUBLE_EQ(m.common.tether.density_kg_m3, 1440);      // Kevlar 49 from the table
  EXPECT_DOUBLE_EQ(*m.common.tether.loss_factor, 0.02);         // Kevlar 49's loss factor (assumed, said so)
  EXPECT_DOUBLE_EQ(m.common.deployed_length_m, 20000);
  EXPECT_EQ(m.common.tether.knots, 40000);
}

TEST(Init, UnknownKindIsAUsageErrorNamingKind) {
  const CliRun r = dtes_run({"init", "--kind", "space-elevator"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--kind space-elevator: expected one of cubesat-pair, paper-baseline"), std::string::npos) << r.err;
}

// --force without --out had nothing to replace (the mission goes to standard output) and was silently ignored.
TEST(Init, ForceWithoutOutIsAUsageError) {
  const CliRun r = dtes_run({"init", "--kind", "cubesat-pair", "--force"});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("--force replaces an existing --out FILE; without --out the mission goes to standard output"),
            std::string::npos) << r.err;
}

TEST(Init, HelpMaterialsListsEveryValueWithItsSource) {
  const CliRun r = dtes_run({"help", "materials"});
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("kevlar49 (Kevlar 49)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("112.4 GPa"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("H-77848"), std::string::npos) << r.out;
}
