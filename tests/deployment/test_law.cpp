// Deployment laws (MODEL.md §4): exact phase times, continuity of free length and exit velocity at every knot.
#include <gtest/gtest.h>

#include <cmath>

#include "dtes/deployment/law.hpp"

using dtes::deployment::ConstantThenBrakeLaw;
using dtes::deployment::DeploymentLaw;
using dtes::deployment::TableLaw;
using dtes::deployment::ThreePhaseLaw;

namespace {
// l0 and l0' are continuous at every knot: the limits from the left piece equal the right piece's start values.
void expect_continuous(const DeploymentLaw& law) {
  const auto& p = law.pieces();
  for (std::size_t i = 1; i < p.size(); ++i) {
    const double t = p[i].t_start_s;
    EXPECT_NEAR(p[i - 1].free_length_at(t), p[i].free_length_m, 1e-9 * p[i].free_length_m) << "knot " << i;
    EXPECT_NEAR(p[i - 1].exit_velocity_at(t), p[i].exit_velocity_m_s, 1e-12) << "knot " << i;
  }
}
}  // namespace

TEST(Law, ConstantThenBrakePhaseTimesAreExact) {
  // t1 = (l1 − l_init)/v0 = 38 998 s, t2 = t1 + 2(lf − l1)/v0 = 40 998 s (MODEL.md §4).
  const auto law = DeploymentLaw(ConstantThenBrakeLaw{1, 0.5, 19500, 20000});
  EXPECT_EQ(law.t_decel_start_s(), 38998.0);
  EXPECT_EQ(law.t_deploy_end_s(), 40998.0);
  ASSERT_EQ(law.pieces().size(), 3u);
  EXPECT_EQ(law.free_length_m(0), 1.0);
  EXPECT_EQ(law.free_length_m(38998.0), 19500.0);
  EXPECT_NEAR(law.free_length_m(40998.0), 20000.0, 1e-9);
  EXPECT_EQ(law.exit_velocity_m_s(40998.0), 0.0);
  EXPECT_EQ(law.free_length_m(1e6), 20000.0);
  // Inside the brake: l0' = v0 − k s with k = v0²/(2(lf − l1)) = 2.5e-4 m/s².
  EXPECT_NEAR(law.exit_velocity_m_s(38998.0 + 1000), 0.5 - 2.5e-4 * 1000, 1e-15);
  EXPECT_NEAR(law.free_length_m(38998.0 + 1000), 19500 + 0.5 * 1000 - 0.5 * 2.5e-4 * 1e6, 1e-9);
  expect_continuous(law);
  // The exit velocity reaches 0 exactly at t2 (left limit).
  EXPECT_NEAR(law.pieces()[1].exit_velocity_at(40998.0), 0.0, 1e-15);
}

TEST(Law, TableIntegratesLinearVelocityExactly) {
  const auto law = DeploymentLaw(TableLaw{1, {0, 100, 300, 400, 500}, {0.2, 0.5, 0.5, 0.0, 0.0}});
  EXPECT_EQ(law.t_deploy_end_s(), 400.0);  // trailing zero rows are on station
  EXPECT_EQ(law.t_decel_start_s(), 300.0);
  // ∫ v dt = 0.5·(0.2+0.5)·100 + 0.5·200 + 0.5·0.5·100 = 35 + 100 + 25
  EXPECT_NEAR(law.final_length_m(), 1 + 160.0, 1e-12);
  EXPECT_NEAR(law.exit_velocity_m_s(50), 0.35, 1e-15);
  EXPECT_NEAR(law.free_length_m(50), 1 + 0.2 * 50 + 0.5 * 0.003 * 2500, 1e-12);
  expect_continuous(law);
}

TEST(Law, FixedLength) {
  const auto law = DeploymentLaw::fixed_length(1234);
  EXPECT_EQ(law.free_length_m(0), 1234);
  EXPECT_EQ(law.free_length_m(1e5), 1234);
  EXPECT_EQ(law.exit_velocity_m_s(10), 0);
  EXPECT_TRUE(law.knot_times_s().empty());
}

TEST(Law, ThreePhaseLinearVelocityPhaseTimesAndContinuity) {
  // l0' = v0 t/ta for t < ta, l0(ta) = l_init + v0 ta/2; t1 = ta + (l1 − l0(ta))/v0; t2 = t1 + 2(lf − l1)/v0.
  const auto law = DeploymentLaw(ThreePhaseLaw{1, 0.5, 200, false, 49500, 50000});
  ASSERT_EQ(law.pieces().size(), 4u);
  EXPECT_EQ(law.pieces()[1].t_start_s, 200.0);
  EXPECT_EQ(law.pieces()[1].free_length_m, 1 + 0.5 * 200 / 2);
  const double t1 = 200 + (49500 - 51.0) / 0.5;
  EXPECT_DOUBLE_EQ(law.t_decel_start_s(), t1);
  EXPECT_DOUBLE_EQ(law.t_deploy_end_s(), t1 + 2 * 500 / 0.5);
  EXPECT_NEAR(law.exit_velocity_m_s(50), 0.5 * 50 / 200, 1e-15);
  EXPECT_NEAR(law.free_length_m(law.t_deploy_end_s()), 50000, 1e-8);
  expect_continuous(law);
}

TEST(Law, ThreePhaseAccelerationProportionalToTime) {
  // l0'' = j t with j = 2 v0/ta²: l0' = v0 (t/ta)², l0(ta) = l_init + v0 ta/3; l0'' continuous at 0 only.
  const auto law = DeploymentLaw(ThreePhaseLaw{1, 0.5, 300, true, 19500, 20000});
  EXPECT_NEAR(law.pieces()[1].free_length_m, 1 + 0.5 * 300 / 3, 1e-12);
  EXPECT_NEAR(law.exit_velocity_m_s(150), 0.5 * 0.25, 1e-15);
  EXPECT_DOUBLE_EQ(law.t_decel_start_s(), 300 + (19500 - 51.0) / 0.5);
  EXPECT_DOUBLE_EQ(law.t_deploy_end_s(), law.t_decel_start_s() + 2000);
  expect_continuous(law);
}
