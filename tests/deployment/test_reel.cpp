// The reel seam (reel.hpp) and the shared event locator (src/events.hpp): a tiny test-only ReelModel whose free
// length is its own extra state (the shape of a passive deployer: l0 = state, d(l0)/dt = l̇0) must reproduce the
// open-loop law it integrates, in both tether models, and its event must be located at the law's exact time.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "baseline_mission.hpp"
#include "events.hpp"

using namespace dtes;
using namespace dtes::deployment;
using dtes::deployment::fixture::baseline;

namespace {

// l0 is extra state 0 (started at the law's initial length), its rate the law's exit velocity; event 0 fires when
// l0 passes `event_length_m`. Records what the integrator reported.
struct Record {
  double event_time_s = -1, final_time_s = -1, final_free_length_m = -1;
  int events = 0;
};
class StateLengthReel final : public ReelModel {
 public:
  StateLengthReel(DeploymentLaw law, double event_length_m, Record* rec)
      : law_(std::move(law)), open_(law_), event_length_m_(event_length_m), rec_(rec) {}
  int state_count() const override { return 1; }
  void initial_state(double* s) const override { s[0] = law_.initial_length_m(); }
  std::vector<double> breakpoints_s() const override { return open_.breakpoints_s(); }
  void begin_segment(double t) override { open_.begin_segment(t); }
  ReelOutput evaluate(const ReelInput& in, double* rate) const override {
    const double v = open_.evaluate(in, nullptr).exit_velocity_m_s;
    if (rate) rate[0] = v;
    return {in.reel_state[0], v};
  }
  int event_count() const override { return 1; }
  double event(int, const ReelInput& in) const override { return in.reel_state[0] - event_length_m_; }
  void on_event(int, double t, double*) override {
    rec_->event_time_s = t;
    ++rec_->events;
  }
  void on_finish(double t, const double* s) override {
    rec_->final_time_s = t;
    rec_->final_free_length_m = s[0];
  }
  double t_decel_start_s() const override { return open_.t_decel_start_s(); }
  double t_deploy_end_s() const override { return open_.t_deploy_end_s(); }
  double final_length_m() const override { return open_.final_length_m(); }

 private:
  DeploymentLaw law_;
  OpenLoopReel open_;
  double event_length_m_;
  Record* rec_;
};

// The mission's settings with the reel replaced by StateLengthReel on `law` (which the settings' law is not).
Settings with_state_reel(Settings s, const DeploymentLaw& law, Record* rec) {
  s.reel_factory = [law, rec](const Settings&) { return std::make_unique<StateLengthReel>(law, 10000.0, rec); };
  return s;
}

}  // namespace

TEST(Reel, LocatorFindsTheRootOnTheNewSide) {
  int calls = 0;
  auto g = [&](double t) {
    ++calls;
    return std::cos(t);
  };
  const double t = detail::locate_sign_change(g, 1.0, std::cos(1.0), 2.0, std::cos(2.0));
  EXPECT_NEAR(t, M_PI / 2, 1e-11);
  EXPECT_LE(std::cos(t), 0.0);  // on the side of b
  EXPECT_LT(calls, 15);         // superlinear (plain bisection needs ~40)
}

// A root hit exactly (g = 0 at the secant point) when the new side is g < 0: zero is the old side of the callers'
// "g < 0" test, so the answer must lie just past it. (Returning the zero made simulate.cpp re-detect the same
// crossing at every restart: the baseline's closed-loop comparison at W = 0 looped until the step limit.)
TEST(Reel, LocatorNeverReturnsAnExactZeroOnTheOldSide) {
  auto falling = [](double t) { return 1.0 - t; };  // secant from (0, 1) to (2, −1) hits t = 1, g = 0 exactly
  const double t = detail::locate_sign_change(falling, 0.0, 1.0, 2.0, -1.0);
  EXPECT_LT(falling(t), 0.0);
  EXPECT_NEAR(t, 1.0, 1e-11);
  // Rising through zero to the non-negative side, an exact zero is the answer.
  auto rising = [](double t) { return t - 1.0; };
  EXPECT_EQ(detail::locate_sign_change(rising, 0.0, -1.0, 2.0, 1.0), 1.0);
  // Starting from an exact zero on the old side (the state a previous cut left): still past it, not at a.
  const double t0 = detail::locate_sign_change(falling, 1.0, 0.0, 2.0, -1.0);
  EXPECT_GT(t0, 1.0);
  EXPECT_LT(falling(t0), 0.0);
  EXPECT_NEAR(t0, 1.0, 1e-11);
}

TEST(Reel, OpenLoopReelIsTheLaw) {
  const auto law = DeploymentLaw(ThreePhaseLaw{1, 0.5, 200, false, 19500, 20000});
  OpenLoopReel reel(law);
  EXPECT_EQ(reel.breakpoints_s(), law.knot_times_s());
  for (double t : {0.0, 150.0, 200.0, 20000.0, 39200.0, 39500.0, 41200.0, 50000.0}) {
    reel.begin_segment(t);
    const ReelOutput o = reel.evaluate(ReelInput{t, 2, nullptr, nullptr, nullptr, nullptr, nullptr}, nullptr);
    EXPECT_EQ(o.free_length_m, law.free_length_m(t)) << t;
    EXPECT_EQ(o.exit_velocity_m_s, law.exit_velocity_m_s(t)) << t;
  }
}

TEST(Reel, StateDrivenFreeLengthReproducesTheLawMassless) {
  // The settings carry the 0.5 m/s law; the reel pays out at 0.6 m/s from its own state. The run must follow the
  // reel (not the settings' law): it agrees with the open-loop 0.6 m/s run and its event is at (10000 − 1)/0.6 s.
  auto m = baseline({"/deployment/initial_separation_rate_m_s=0.5"});
  const auto fast = DeploymentLaw(ConstantThenBrakeLaw{1, 0.6, 19500, 20000});
  Settings open = m.settings;
  open.law = fast;
  open.keep_samples = false;
  const Result r_open = run(open, m.common);
  Record rec;
  Settings reel = with_state_reel(m.settings, fast, &rec);
  reel.keep_samples = false;
  const Result r = run(reel, m.common);
  EXPECT_EQ(rec.events, 1);
  EXPECT_NEAR(rec.event_time_s, 9999.0 / 0.6, 1e-6);
  EXPECT_NEAR(rec.final_free_length_m, 20000.0, 1e-6);  // ∫ l̇0 dt = l_f − l_init
  EXPECT_EQ(rec.final_time_s, r.t_end_s);
  EXPECT_NEAR(r.t_deploy_end_s, 19499.0 / 0.6 + 1000.0 / 0.6, 1e-9);
  // Equal to the integration's tolerance (the reel integrates l0 as a state; 5e-7 apart with the loss-factor damping
  // on one strand, 3.7e-6 on the baseline's two, whose axial mode is √2 faster).
  EXPECT_NEAR(r.max_tension_N, r_open.max_tension_N, 1e-5 * r_open.max_tension_N);
  EXPECT_NEAR(r.libration_amplitude_rad, r_open.libration_amplitude_rad, 1e-6 * r_open.libration_amplitude_rad);
  EXPECT_NEAR(r.final_length_m, r_open.final_length_m, 1e-6);
  EXPECT_EQ(r.slack_events, r_open.slack_events);
  // And it is not the 0.5 m/s run (max tension differs by far more than the tolerance above).
  Settings slow = m.settings;
  slow.keep_samples = false;
  EXPECT_GT(std::abs(run(slow, m.common).max_tension_N - r.max_tension_N), 1e-3);
}

TEST(Reel, StateDrivenFreeLengthReproducesTheLawBeads) {
  auto m = baseline({"/deployment/tether_model=\"beads\"", "/deployment/beads={\"count\":4}",
                     "/deployment/on_station_s=2000", "/deployment/relative_tolerance=1e-7",
                     "/deployment/absolute_tolerance=1e-7", "/deployment/initial_separation_rate_m_s=0.5"});
  // Here the settings carry a 0.4 m/s law and the reel the paper's 0.5 m/s (at 0.6 m/s four beads go slack
  // hundreds of times and the maxima become sensitive to round-off).
  const auto paper = m.settings.law;
  m.settings.law = DeploymentLaw(ConstantThenBrakeLaw{1, 0.4, 19500, 20000});
  Settings open = m.settings;
  open.law = paper;
  open.keep_samples = false;
  const Result r_open = run(open, m.common);
  Record rec;
  Settings reel = with_state_reel(m.settings, paper, &rec);
  reel.keep_samples = false;
  const Result r = run(reel, m.common);
  EXPECT_EQ(rec.events, 1);
  EXPECT_NEAR(rec.event_time_s, 9999.0 / 0.5, 1e-6);
  EXPECT_NEAR(rec.final_free_length_m, 20000.0, 1e-5);
  EXPECT_EQ(r.bead_count, 4);
  EXPECT_NEAR(r.total_mass_kg, 50.0, 1e-12);
  // Max tension to 3e-4: it is a peak of the deployer segment's bead modes, which the L-stable Rosenbrock step
  // damps by step size (rosenbrock_chain.hpp), and the reel's state changes the step sequence; libration to 1e-5.
  EXPECT_NEAR(r.max_tension_N, r_open.max_tension_N, 3e-4 * r_open.max_tension_N);
  EXPECT_NEAR(r.libration_amplitude_rad, r_open.libration_amplitude_rad, 1e-5 * r_open.libration_amplitude_rad);
  EXPECT_NEAR(r.t_deploy_end_s, 19499.0 / 0.5 + 1000.0 / 0.5, 1e-9);
}
