// Lumped-mass (bead) tether (MODEL.md §7): conservation at bead insertion, slack segments, bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "baseline_mission.hpp"
#include "dtes/progress.hpp"

using namespace dtes;
using namespace dtes::deployment;
using dtes::deployment::fixture::baseline;

TEST(Beads, MassAndMomentumConservedInForceFreeDeployment) {
  // ω = 0: no gravity, no frame rotation; 0.5 m/s pay-out to 100 m with 10 m segments (9 bead insertions),
  // a swing for transverse motion. Mass and linear momentum must be kept to round-off.
  auto m = baseline({"/deployment/tether_model=\"beads\"", "/deployment/beads={\"segment_length_m\":10}",
                     "/deployment/initial_swing_rate_rad_s=0.01"});
  m.common.orbit.rate_rad_s = 0;
  m.settings.law = DeploymentLaw(ConstantThenBrakeLaw{1, 0.5, 90, 100});
  m.settings.on_station_s = 200;
  const Result r = run(m.settings, m.common);
  EXPECT_EQ(r.bead_insertions.size(), 9u);
  EXPECT_EQ(r.bead_slack_events.size(), static_cast<std::size_t>(r.slack_events));
  EXPECT_EQ(r.bead_count, 9);
  EXPECT_NEAR(r.bead_mass_kg, 2 * 1440 * m.common.tether.area_m2() * 10, 1e-18);  // both strands' mass
  EXPECT_NEAR(r.total_mass_kg, 50.0, 1e-12);
  const double scale = 50.0 * 0.5;  // M v0
  for (double p : r.total_momentum_kg_m_s) EXPECT_LT(std::abs(p), 1e-11 * scale) << p;
  std::printf("force-free: |p| = (%.2g, %.2g) kg m/s, slack events %d\n", r.total_momentum_kg_m_s[0],
              r.total_momentum_kg_m_s[2], r.slack_events);
  // Without gravity gradient nothing keeps the tether taut: segments go slack, and slack means zero tension.
  EXPECT_GT(r.slack_events, 0);
  int slack = 0;
  for (const Sample& q : r.samples) {
    EXPECT_GE(q.tension_N, 0.0);
    if (q.tension_N == 0.0) ++slack;
  }
  EXPECT_GT(slack, 0);
}

TEST(Beads, InsertionTimesFollowTheFreeLength) {
  // count N: l_s = l_f/(N + 1), N beads on station, deployer segment back to one l_s at the end.
  auto m = baseline({"/deployment/tether_model=\"beads\"", "/deployment/beads={\"count\":4}",
                     "/deployment/on_station_s=0", "/deployment/relative_tolerance=1e-7",
                     "/deployment/absolute_tolerance=1e-7"});
  const Result r = run(m.settings, m.common);
  EXPECT_EQ(r.bead_count, 4);
  EXPECT_DOUBLE_EQ(r.bead_segment_length_m, 4000.0);
  EXPECT_NEAR(r.total_mass_kg, 50.0, 1e-12);
  EXPECT_TRUE(r.stable);
  // Stretched tether length on station ≈ l_f (1 + T/EA) summed over the chain.
  EXPECT_NEAR(r.final_length_m, 20000, 60);
}

// Long bead runs report progress through dtes::Progress, so --quiet (Progress::set_quiet) silences them (issue #15;
// the bead loop used to print its own lines on stderr whatever --quiet said).
TEST(Beads, ProgressGoesThroughProgressAndQuietSilencesIt) {
  auto m = baseline({"/deployment/tether_model=\"beads\"", "/deployment/beads={\"count\":4}",
                     "/deployment/on_station_s=0", "/deployment/relative_tolerance=1e-6",
                     "/deployment/absolute_tolerance=1e-6"});
  m.settings.keep_samples = false;
  std::ostringstream log;
  dtes::Progress::set_output(&log, false, 0.0);  // a batch log, a line at every chance
  run(m.settings, m.common);
  EXPECT_NE(log.str().find("bead deployment (simulated s)"), std::string::npos) << log.str();
  EXPECT_NE(log.str().find("40998"), std::string::npos) << log.str();  // its total: the run's end time
  std::ostringstream quiet_log;
  dtes::Progress::set_output(&quiet_log, false, 0.0);
  dtes::Progress::set_quiet(true);
  run(m.settings, m.common);
  dtes::Progress::set_quiet(false);
  dtes::Progress::reset_output();
  EXPECT_EQ(quiet_log.str(), "");
}

TEST(Beads, BadInputNamesThePath) {
  for (const auto& [ov, path] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"/deployment/tether_model=\"beads\"", "/deployment/beads={\"count\":-3}"}, "/deployment/beads/count"},
           {{"/deployment/tether_model=\"beads\"", "/deployment/beads={\"count\":0}"}, "/deployment/beads/count"},
           {{"/deployment/tether_model=\"beads\"", "/deployment/beads={\"count\":2.5}"}, "/deployment/beads/count"},
           {{"/deployment/tether_model=\"beads\"", "/deployment/beads={\"segment_length_m\":-10}"},
            "/deployment/beads/segment_length_m"},
           {{"/deployment/tether_model=\"beads\"", "/deployment/beads={\"segment_length_m\":1}"},
            "/deployment/beads/segment_length_m"},
           {{"/deployment/tether_model=\"beads\"", "/deployment/beads={\"count\":5,\"segment_length_m\":100}"},
            "/deployment/beads/count"},
           {{"/deployment/tether_model=\"beads\"", "/deployment/beads={\"count\":5,\"insert_at_segments\":3}"},
            "/deployment/beads/insert_at_segments"},
           {{"/deployment/tether_model=\"beads\""}, "/deployment/beads"},
           {{"/deployment/tether_model=\"beads\"", "/deployment/beads={\"count\":5}",
             "/deployment/end_damper={\"stiffness_N_m\":0.02,\"damping_N_s_m\":1}"},
            "/deployment/end_damper"},
           {{"/deployment/beads={\"count\":5}"}, "/deployment/beads"}}) {
    try {
      baseline(ov);
      ADD_FAILURE() << "accepted " << ov.back();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
}

TEST(Beads, ThreeDimensionalChainWithZeroOutOfPlaneStateReproducesTwoD) {
  auto m = baseline({"/deployment/tether_model=\"beads\"", "/deployment/beads={\"count\":3}",
                     "/deployment/on_station_s=2000", "/deployment/relative_tolerance=1e-7",
                     "/deployment/absolute_tolerance=1e-7"});
  m.settings.keep_samples = false;
  const Result r2 = run(m.settings, m.common);
  m.settings.dimensions = 3;
  const Result r3 = run(m.settings, m.common);
  // 1e-5: the Rosenbrock solve's 3×3 and 2×2 block inverses round differently, so the step sequences differ at
  // the tolerance level (1e-7).
  EXPECT_NEAR(r3.max_tension_N, r2.max_tension_N, 1e-5 * r2.max_tension_N);
  EXPECT_NEAR(r3.libration_amplitude_rad, r2.libration_amplitude_rad, 1e-5 * r2.libration_amplitude_rad);
  EXPECT_EQ(r3.out_of_plane_amplitude_rad, 0.0);
  EXPECT_EQ(r3.bead_count, 3);
}

TEST(Beads, TetherHeavierThanTheMainBodyIsRejected) {
  // The bead model takes each bead's mass from the main body: a tether outweighing it would leave a zero or
  // negative main-body mass (division by zero, NaN). Rejected before integrating, naming the density.
  auto m = baseline({"/deployment/tether_model=\"beads\"", "/deployment/beads={\"count\":4}"});
  m.settings.keep_samples = false;
  auto heavy = m;
  heavy.common.tether.density_kg_m3 = 1e6;  // ρ·A·l_f ≈ 157 kg > 35 kg
  auto light_main = m;
  light_main.common.main.mass_kg = 0.2;  // ρ·A·l_f ≈ 0.226 kg > 0.2 kg
  for (const auto* c : {&heavy, &light_main}) {
    try {
      run(c->settings, c->common);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("/tether/density_kg_m3"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("outweighs the main body"), std::string::npos) << e.what();
    }
  }
}

TEST(Beads, AxialRowsAreComputedAndTheReportDescribesTheBeadModel) {
  auto m = baseline({"/deployment/tether_model=\"beads\"", "/deployment/beads={\"count\":4,\"insert_at_segments\":1.8}",
                     "/deployment/on_station_s=3000", "/deployment/relative_tolerance=1e-7",
                     "/deployment/absolute_tolerance=1e-7"});
  const Result r = run(m.settings, m.common);
  const double EA = 2 * m.common.tether.youngs_modulus_Pa * m.common.tether.area_m2();  // two strands
  EXPECT_NEAR(r.axial_period_s, 2 * M_PI * std::sqrt(m.common.reduced_mass_kg() * 20000 / EA), 1e-9);
  EXPECT_GT(r.axial_amplitude_start_m, 0.0);
  EXPECT_GT(r.axial_amplitude_end_m, 0.0);
  EXPECT_LT(r.axial_amplitude_start_m, r.on_station_length_half_range_m * 1.01);
  report::Document doc;
  add_report_section(doc, m.common, m.settings, r);
  const std::string md = report::to_markdown(doc);
  EXPECT_EQ(md.find("massless"), std::string::npos);
  EXPECT_EQ(md.find("1.5 l_s"), std::string::npos);
  EXPECT_NE(md.find("1.8 l_s"), std::string::npos);
  EXPECT_NE(md.find("lumped-mass model"), std::string::npos);
  // The massless report keeps its wording.
  auto mm = baseline({"/deployment/on_station_s=100"});
  report::Document d2;
  add_report_section(d2, mm.common, mm.settings, run(mm.settings, mm.common));
  EXPECT_NE(report::to_markdown(d2).find("massless visco-elastic tether"), std::string::npos);
}

TEST(Beads, LocatedSlackTimeConvergesAsTheToleranceTightens) {
  // The force-free deployment above (ω = 0, 10 m segments): the first taut → slack switch of each segment is
  // located on the dense output (events.hpp, 1e-12 s relative); the times converge as the tolerance tightens and
  // the output lists every switch with its segment (0 at the subsatellite) and every insertion with l0.
  auto first_slack = [](double tol, int segment) {
    auto m = baseline({"/deployment/tether_model=\"beads\"", "/deployment/beads={\"segment_length_m\":10}",
                       "/deployment/initial_swing_rate_rad_s=0.01"});
    m.common.orbit.rate_rad_s = 0;
    m.settings.law = DeploymentLaw(ConstantThenBrakeLaw{1, 0.5, 90, 100});
    m.settings.on_station_s = 0;
    m.settings.horizon_s = 60;
    m.settings.relative_tolerance = m.settings.absolute_tolerance = tol;
    m.settings.keep_samples = false;
    const Result r = run(m.settings, m.common);
    EXPECT_EQ(r.bead_slack_events.size(), static_cast<std::size_t>(r.slack_events));
    for (const auto& e : r.bead_slack_events)
      if (e.segment == segment) return std::make_pair(e.t_s, r);
    ADD_FAILURE() << "no slack event of segment " << segment;
    return std::make_pair(-1.0, r);
  };
  // Segment 0 (two-body chain before the first insertion at 28 s; later switches of the bouncing beads are
  // sensitive to round-off, as any free collision sequence).
  const auto [t6, r6] = first_slack(1e-6, 0);
  const auto [t8, r8] = first_slack(1e-8, 0);
  const auto [t10, r10] = first_slack(1e-10, 0);
  const auto [t12, r12] = first_slack(1e-12, 0);
  std::printf("segment 0 first slack: %.9f / %.9f / %.9f / %.9f s at tolerance 1e-6 / 1e-8 / 1e-10 / 1e-12\n", t6,
              t8, t10, t12);
  EXPECT_LT(std::abs(t10 - t12), 1e-5);
  EXPECT_LT(std::abs(t10 - t12), std::abs(t8 - t12));
  EXPECT_LT(std::abs(t8 - t12), std::abs(t6 - t12));
  // Insertions at l0 = (n + 1.5)·10 m: t = 28, 48 s.
  ASSERT_GE(r10.bead_insertions.size(), 2u);
  EXPECT_NEAR(r10.bead_insertions[0].t_s, 28.0, 1e-9);
  EXPECT_NEAR(r10.bead_insertions[0].free_length_m, 15.0, 1e-9);
  EXPECT_NEAR(r10.bead_insertions[1].t_s, 48.0, 1e-9);
  const nlohmann::json j = to_json(r10);
  EXPECT_EQ(j["beads"]["insertions"].size(), r10.bead_insertions.size());
  EXPECT_EQ(j["beads"]["slack_events"].size(), r10.bead_slack_events.size());
  EXPECT_EQ(j["beads"]["slack_events"][0]["segment"], r10.bead_slack_events[0].segment);
}

TEST(Beads, StepCountDoesNotGrowWithTheBeadCount) {
  // Issue #24 item 4: the step follows the slow dynamics (the bodies' axial mode, libration), not the beads. A
  // 1 km reel-out at 0.5 m/s with 10 m and 2.5 m segments (99 and 399 beads, the deployer segment 4× shorter and
  // stiffer): the steps must stay within 15 %. With ∂f/∂t by a forward difference of 1e-7·t (rosenbrock_chain.hpp)
  // the error of the short deployer segment's forcing held the step ∝ N^-0.5 here: 6 877 and 13 540 steps (now 2 459
  // and 2 671: the 300 more insertions each end a step).
  std::vector<long> steps;
  for (double ls : {10.0, 2.5}) {
    auto m = baseline({"/deployment/tether_model=\"beads\"", "/deployment/law/brake_length_m=950",
                       "/deployment/law/final_length_m=1000", "/deployment/on_station_s=0",
                       "/deployment/beads={\"segment_length_m\":" + std::to_string(ls) + "}"});
    m.settings.keep_samples = false;
    const Result r = run(m.settings, m.common);
    EXPECT_TRUE(r.stable);
    steps.push_back(r.steps);
    std::printf("l_s = %.1f m: %d beads, %ld steps, %ld evaluations\n", ls, r.bead_count, r.steps, r.rhs_evaluations);
  }
  EXPECT_LT(steps[1], 1.15 * steps[0]);
}
