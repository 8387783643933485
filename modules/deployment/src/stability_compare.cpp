// The paper's law beside a closed-loop law on the same mission (issue #13): the mission's open-loop law, and
// reference_tracking with that law as its reference and Rupp feedback (a, b) on an ideal tension actuator
// (closed_loop.hpp), each at the comparison swing rates W: deployment time, maximum tension, maximum and final
// libration, the length rate at the end of deployment, the paper's stability criterion. The spread over W is the
// sensitivity to the initial swing rate. Runs through dtes::parallel_for, results by index.
#include <fmt/format.h>

#include "dtes/deployment/deployment.hpp"
#include "dtes/parallel.hpp"

namespace dtes::deployment {

std::vector<LawComparisonPoint> compare_laws(const Settings& s, const Common& c, const RunContext& ctx) {
  const StabilitySettings& ss = s.stability;
  const auto& W = ss.comparison_swing_rates_rad_s;
  std::vector<LawComparisonPoint> out(2 * W.size());
  ReferenceTrackingLaw tracking;
  tracking.reference = s.law;
  tracking.tension.gain_length = ss.comparison_gain_length;
  tracking.tension.gain_rate = ss.comparison_gain_rate;
  ClosedLoopSettings cl;
  cl.law = tracking;
  cl.initial_length_m = s.law.initial_length_m();
  cl.reference_length_m = s.law.final_length_m();
  cl.deployment_time_s = s.law.t_deploy_end_s();
  parallel_for(
      out.size(),
      [&](std::size_t i) {
        Settings t = s;
        t.initial_swing_rate_rad_s = W[i / 2];
        t.damper.compare_without = false;
        t.observed.reset();
        const bool closed = i % 2 == 1;
        if (closed) t.closed_loop = cl;
        const Result r = run(t, c);
        LawComparisonPoint& p = out[i];
        p.law = closed ? "reference_tracking" : "paper";
        p.swing_rate_rad_s = W[i / 2];
        p.t_deployed_s = r.t_deployed_s;
        p.max_tension_N = r.max_tension_N;
        p.max_libration_rad = r.max_libration_rad;
        p.libration_amplitude_rad = r.libration_amplitude_rad;
        p.final_length_rate_m_s = r.final_length_rate_m_s;
        p.stable = r.stable;
      },
      ctx.threads);
  return out;
}

}  // namespace dtes::deployment
