// Consumer of an installed DTES: the paper baseline's deployment law (AAS 97-406: 1 m -> 20 km at 0.5 m/s, brake
// from 19.5 km). Published check values: deceleration starts at t = 38998 s, deployment completes at t = 40998 s.
// Exit 0 when the installed library reproduces them, 1 otherwise.
#include <cstdio>

#include "dtes/deployment/law.hpp"

int main() {
  using namespace dtes::deployment;
  const DeploymentLaw law(ConstantThenBrakeLaw{1.0, 0.5, 19500.0, 20000.0});
  const double brake_s = law.t_decel_start_s(), end_s = law.t_deploy_end_s();
  std::printf("brake starts at %.3f s, deployment ends at %.3f s, final length %.1f m\n", brake_s, end_s,
              law.final_length_m());
  const bool ok = brake_s == 38998.0 && end_s == 40998.0 && law.free_length_m(end_s) == 20000.0;
  return ok ? 0 : 1;
}
