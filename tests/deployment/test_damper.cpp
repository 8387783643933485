// End damper (MODEL.md §7): a spring–dashpot in series with the tether removes the axial (length) oscillation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "baseline_mission.hpp"

using namespace dtes;
using namespace dtes::deployment;
using dtes::deployment::fixture::baseline;

TEST(EndDamper, RemovesTheLengthOscillationLeftAfterTheStop) {
  auto m = baseline({"/deployment/end_damper={\"stiffness_N_m\":0.02,\"damping_N_s_m\":1.0}"});
  m.settings.keep_samples = false;
  const Result r = run(m.settings, m.common);
  ASSERT_TRUE(r.length_decay_time_s.has_value());
  std::printf("axial period %.0f s; damped: decay time %.0f s, amplitude %.3f -> %.3f m; undamped: %s, %.3f -> %.3f m\n",
              r.axial_period_s, *r.length_decay_time_s, r.axial_amplitude_start_m, r.axial_amplitude_end_m,
              r.undamped_length_decay_time_s ? "decays" : "no decay", r.undamped_axial_amplitude_start_m,
              r.undamped_axial_amplitude_end_m);
  // Without the damper the tether (c = 0.2 Pa·s) keeps its axial oscillation for the whole 20 000 s on station.
  EXPECT_FALSE(r.undamped_length_decay_time_s.has_value());
  EXPECT_GT(r.undamped_axial_amplitude_end_m, 0.8 * r.undamped_axial_amplitude_start_m);
  // With it, the oscillation decays within a few axial periods down to the residual of the slow (libration) part.
  EXPECT_LT(*r.length_decay_time_s, 5 * r.axial_period_s);
  EXPECT_LT(r.axial_amplitude_end_m, 0.25 * r.undamped_axial_amplitude_end_m);
  // Series elements carry the same force: on station the spring holds the tension, d ≈ T/k_d.
  EXPECT_NEAR(r.final_damper_extension_m, r.on_station_mean_tension_N / 0.02, 0.1 * r.on_station_mean_tension_N / 0.02);
  // The damper does not spoil the paper's figures.
  EXPECT_LE(r.libration_amplitude_rad, 0.05);
  EXPECT_LE(r.max_tension_N, 0.75 * 1.03);
  EXPECT_TRUE(r.stable);
  const auto j = to_json(r);
  EXPECT_TRUE(j.contains("end_damper"));
  EXPECT_TRUE(j["end_damper"]["undamped_length_decay_time_s"].is_null());
}

TEST(EndDamper, AxialPeriodMatchesSeriesStiffness) {
  // 2π √(m_r / k), 1/k = l_f/EA + 1/k_d (spring-mass with the tether and the damper spring in series).
  auto m = baseline({"/deployment/end_damper={\"stiffness_N_m\":0.1,\"damping_N_s_m\":3}",
                     "/deployment/on_station_s=1000"});
  m.settings.damper.compare_without = false;
  const Result r = run(m.settings, m.common);
  const double EA = 5e10 * m.common.tether.area_m2();
  const double k = 1 / (20000 / EA + 1 / 0.1);
  EXPECT_NEAR(r.axial_period_s, 2 * M_PI * std::sqrt(m.common.reduced_mass_kg() / k), 1e-9);
  EXPECT_EQ(r.undamped_axial_amplitude_end_m, 0.0);  // no comparison run requested
}

TEST(EndDamper, BadInputNamesThePath) {
  for (const auto& [json, path] : std::vector<std::pair<std::string, std::string>>{
           {"{\"stiffness_N_m\":0.02,\"damping_N_s_m\":0}", "/deployment/end_damper/damping_N_s_m"},
           {"{\"stiffness_N_m\":-1,\"damping_N_s_m\":1}", "/deployment/end_damper/stiffness_N_m"},
           {"{\"damping_N_s_m\":1}", "/deployment/end_damper/stiffness_N_m"},
           {"{\"stiffness_N_m\":0.02,\"damping_N_s_m\":1,\"mass_kg\":1}", "/deployment/end_damper/mass_kg"}}) {
    try {
      baseline({"/deployment/end_damper=" + json});
      ADD_FAILURE() << "accepted " << json;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
}
