// The bead chain's equations and stepper (src/bead_chain.hpp, src/rosenbrock_chain.hpp): the analytic
// block-tridiagonal Jacobian against central differences of the right-hand side, and the structured Rosenbrock
// solve against the dense system it replaces.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bead_chain.hpp"
#include "rosenbrock_chain.hpp"
#include "baseline_mission.hpp"

using namespace dtes::deployment;

namespace {

// A taut, stretched 2- or 3-D chain of n beads with random transverse offsets and velocities (baseline tether).
template <int D>
std::vector<double> chain_state(detail::BeadChain<D>& ch, const fixture::Mission& m, int n, OpenLoopReel& reel) {
  ch.g = detail::FrameGravity(m.common.orbit);
  const double A = m.common.tether.area_m2();
  ch.EA = m.common.tether.youngs_modulus_Pa * A;
  ch.damping = detail::MaterialDamping(m.common.tether, 35.0 * 15.0 / 50.0);  // the baseline's loss factor
  ch.l_s = 200;
  ch.m_b = m.common.tether.density_kg_m3 * A * ch.l_s;
  ch.M1_0 = 35;
  ch.M2 = 15;
  ch.n = n;
  ch.reel = &reel;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> x(ch.size());
  for (int k = 0; k < ch.nodes(); ++k) {
    double* p = x.data() + k * 2 * D;
    for (int c = 0; c < D; ++c) {
      p[c] = 0.3 * u(rng);
      p[D + c] = 0.01 * u(rng);
    }
    p[D - 1] += -1001.0 * 200 * k / ch.nodes() + 3000;  // along −z, stretched by 1e-3 against 200 m segments
  }
  return x;
}

template <int D>
void check_jacobian() {
  const auto m = fixture::baseline();
  const auto law = DeploymentLaw(ConstantThenBrakeLaw{1, 0.5, 19500, 20000});
  OpenLoopReel reel(law);
  detail::BeadChain<D> ch;
  auto x = chain_state<D>(ch, m, 4, reel);
  const double t = 2 * 200.0 * (ch.n + 1) + 10;  // free length ≈ (n + 1)·l_s: the deployer segment is taut
  reel.begin_segment(t);
  std::vector<double> f(x.size()), fp(x.size()), fm(x.size());
  ch.set_modes(x.data(), t);
  ch.rhs(x.data(), f.data(), t);
  typename detail::BeadChain<D>::Jacobian J;
  ch.jacobian(x.data(), J);
  for (const auto& s : ch.seg) ASSERT_TRUE(s.taut);
  double worst = 0;
  const double scale = 1e-7 * ch.EA / (ch.l_s * ch.m_b);  // 1e-7 of a bead's axial stiffness per mass
  for (int k = 0; k < ch.nodes(); ++k)
    for (int j = 0; j < 2 * D; ++j) {  // column (node k, component j)
      const std::size_t col = static_cast<std::size_t>(k * 2 * D + j);
      const double hstep = j < D ? 1e-3 : 1e-2;  // well above the right-hand side's round-off
      auto xp = x, xm = x;
      xp[col] += hstep;
      xm[col] -= hstep;
      ch.rhs(xp.data(), fp.data(), t);
      ch.rhs(xm.data(), fm.data(), t);
      for (int i = 0; i < ch.nodes(); ++i)
        for (int c = 0; c < D; ++c) {
          const double fd = (fp[static_cast<std::size_t>(i * 2 * D + D + c)] -
                             fm[static_cast<std::size_t>(i * 2 * D + D + c)]) / (2 * hstep);
          double an = 0;
          const auto& R = j < D ? (i == k ? J.Rd : (i == k - 1 ? J.Ru : J.Rl)) : (i == k ? J.Vd : (i == k - 1 ? J.Vu : J.Vl));
          if (std::abs(i - k) <= 1) an = R[static_cast<std::size_t>(i)][c][j % D];
          worst = std::max(worst, std::abs(an - fd) / (scale + std::abs(fd)));
          EXPECT_NEAR(an, fd, scale + 1e-4 * std::abs(fd)) << "row node " << i << " c " << c
                                                                                 << " col node " << k << " j " << j;
        }
    }
  std::printf("D = %d: largest relative Jacobian difference %.2g\n", D, worst);
}

}  // namespace

TEST(BeadChain, JacobianMatchesFiniteDifferences2D) { check_jacobian<2>(); }
TEST(BeadChain, JacobianMatchesFiniteDifferences3D) { check_jacobian<3>(); }

template <int D>
void check_solve() {
  // M g = b with M = αI − J (J the full Jacobian of (r, v)): the block-tridiagonal solve against M applied densely.
  const auto m = fixture::baseline();
  const auto law = DeploymentLaw(ConstantThenBrakeLaw{1, 0.5, 19500, 20000});
  OpenLoopReel reel(law);
  detail::BeadChain<D> ch;
  auto x = chain_state<D>(ch, m, 5, reel);
  const double t = 2 * 200.0 * (ch.n + 1) + 10;
  reel.begin_segment(t);
  std::vector<double> f(x.size());
  ch.set_modes(x.data(), t);
  ch.rhs(x.data(), f.data(), t);
  typename detail::BeadChain<D>::Jacobian J;
  ch.jacobian(x.data(), J);
  detail::RosenbrockChain<D> st;
  const double alpha = 1.0 / (0.25 * 0.7);  // h = 0.7 s
  st.linearise(ch, x, alpha);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> b(x.size()), g;
  for (double& v : b) v = u(rng);
  g = b;
  st.solve_public(ch, g);
  const int K = ch.nodes();
  for (int i = 0; i < K; ++i)
    for (int c = 0; c < D; ++c) {
      const std::size_t ir = static_cast<std::size_t>(i * 2 * D + c), iv = ir + D;
      EXPECT_NEAR(alpha * g[ir] - g[iv], b[ir], 1e-12);  // position rows: α g_r − g_v
      double Mg = alpha * g[iv];
      for (int k = std::max(0, i - 1); k <= std::min(K - 1, i + 1); ++k) {
        const auto& R = i == k ? J.Rd : (k == i + 1 ? J.Ru : J.Rl);
        const auto& V = i == k ? J.Vd : (k == i + 1 ? J.Vu : J.Vl);
        for (int j = 0; j < D; ++j) {
          Mg -= R[static_cast<std::size_t>(i)][c][j] * g[static_cast<std::size_t>(k * 2 * D + j)];
          Mg -= V[static_cast<std::size_t>(i)][c][j] * g[static_cast<std::size_t>(k * 2 * D + D + j)];
        }
      }
      EXPECT_NEAR(Mg, b[iv], 1e-9 * (1 + std::abs(b[iv]))) << i << " " << c;
    }
}
TEST(BeadChain, BlockTridiagonalSolveInvertsTheRosenbrockMatrix2D) { check_solve<2>(); }
TEST(BeadChain, BlockTridiagonalSolveInvertsTheRosenbrockMatrix3D) { check_solve<3>(); }

TEST(BeadChain, RosenbrockStepIsFourthOrder) {
  // Two bodies on a 1 m tether paid out at 0.5 m/s (the baseline's start, non-autonomous through l0(t)): one step
  // of h against two of h/2; the difference falls as h^5 for a 4th-order method (ratio 32 per halving). With
  // odeint's sign of γ₄ (rosenbrock_chain.hpp) it fell as h² (ratio 4.0).
  const auto m = fixture::baseline();
  const auto law = DeploymentLaw(ConstantThenBrakeLaw{1, 0.5, 19500, 20000});
  OpenLoopReel reel(law);
  detail::BeadChain<2> ch;
  chain_state<2>(ch, m, 0, reel);
  std::vector<double> x = {0.1, 0.7, 0.01, 0.35, -0.02, -0.3005, -0.005, -0.15};  // sub, main: 1.0 m apart, stretched, swinging
  reel.begin_segment(0);
  ch.set_modes(x.data(), 0.0);
  detail::RosenbrockChain<2> st;
  std::vector<double> x1, x2, xh, err;
  double prev = 0;
  if (std::getenv("OMEGA0")) { ch.g.w = 0; ch.g.w2 = 0; }
  for (double h : {0.04, 0.02, 0.01, 0.005}) {
    st.do_step(ch, x, 0.0, h, x1, err);
    st.do_step(ch, x, 0.0, h / 2, xh, err);
    st.do_step(ch, xh, h / 2, h / 2, x2, err);
    double d = 0;
    for (std::size_t i = 0; i < x1.size(); ++i) d = std::max(d, std::abs(x1[i] - x2[i]));
    std::printf("h %.3g: |one step − two half steps| %.3g (ratio %.3g)\n", h, d, prev / d);
    if (prev > 0 && h > 0.006) {  // (the last halving nears round-off)
      EXPECT_GT(prev / d, 20.0) << h;
    }
    prev = d;
  }
}
