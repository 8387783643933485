#pragma once
// What every open-loop deployment law (/deployment/law/kind, MODEL.md §4) provides (issue #23 item 3): one struct
// per kind with its own parameters, its header in laws/ and its source in src/law_<kind>.cpp, listed once in
// open_loop_laws.hpp (the variant). A DeploymentLaw (law.hpp) is built from its spec, so a kind and its pieces cannot
// disagree; the shared code (law.cpp, settings.cpp, the stability maps) reaches a kind only through std::visit and
// these members:
//   static constexpr std::string_view kName;             the JSON "kind"
//   double initial_length_m;                             l₀ at t = 0 (every law; read by the shared parser)
//   static Spec parse(JsonObject& o, const LawContext& ctx);   its keys, after "kind" and "initial_length_m"
//                                                        (settings.cpp), data files read here (run() does no I/O)
//   LawPhases phases() const;                            its pieces, one per phase, and where the final
//                                                        deceleration starts
// Optional (the default in brackets):
//   static constexpr std::string_view kNote             said after its name in the /deployment/law doc [none]
//   static constexpr bool kStabilityMaps                 the stability maps (stability.hpp, MODEL.md §6: the
//                                                        paper's Fig. 4 and 6) vary its members exit_velocity_m_s
//                                                        and brake_length_m [false: the maps refuse the kind]
#include <string>
#include <string_view>
#include <vector>

namespace dtes {
class JsonObject;  // dtes/json_reader.hpp
}  // namespace dtes

namespace dtes::deployment {

// One phase: for t in [t_start_s, next piece's start):
//   l0 = l_start + v_start s + a s^2/2 + j s^3/6,   s = t - t_start_s.
struct LawPiece {
  std::string phase;  // "accelerate", "constant reel-out", "brake", "table", "on station"
  double t_start_s = 0;
  double free_length_m = 0;        // l0 at t_start_s
  double exit_velocity_m_s = 0;    // l0' at t_start_s
  double acceleration_m_s2 = 0;    // l0'' at t_start_s
  double jerk_m_s3 = 0;            // l0''' (constant in the piece)
  // Inline: the massless model's right-hand side and samples call these on every evaluation (a call each was 3 %
  // of the baseline run's instructions, with the caller's registers spilled around it).
  double free_length_at(double t) const {
    const double s = t - t_start_s;
    return free_length_m + s * (exit_velocity_m_s + s * (0.5 * acceleration_m_s2 + s * jerk_m_s3 / 6.0));
  }
  double exit_velocity_at(double t) const {
    const double s = t - t_start_s;
    return exit_velocity_m_s + s * (acceleration_m_s2 + 0.5 * s * jerk_m_s3);
  }
};

// What a kind builds: its pieces (the first at t = 0, the last "on station" with l0' = 0 for good) and the start of
// its final deceleration (the brake).
struct LawPhases {
  std::vector<LawPiece> pieces;
  double t_decel_start_s = 0;
};

// What a kind's parser is given: the shared key it follows, and where relative file names start.
struct LawContext {
  double initial_length_m = 0;
  const std::string& mission_dir;
};

}  // namespace dtes::deployment
