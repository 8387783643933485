#pragma once
// Deployment laws: free length l0(t) and exit velocity l0'(t) as functions of time only (MODEL.md §4).
// Every law is stored as a piecewise cubic in time, one piece per phase, so phase/knot times are exact and
// the integrator can stop on them (the RHS is smooth inside a piece, not across its ends).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dtes::deployment {

// The open-loop law kinds (/deployment/law/kind; the closed-loop kinds are controllers.hpp's). fixed_length
// is not a JSON kind: a law held at one length (tests, on-station studies, the closed-loop laws' placeholder).
enum class LawKind { constant_then_brake, three_phase, table, fixed_length };
// The one name table: LawKind <-> its JSON name ("constant_then_brake", ...).
const char* law_kind_name(LawKind k);
std::optional<LawKind> law_kind_from_name(std::string_view name);  // JSON kinds only (not fixed_length)
std::vector<std::string> open_loop_law_kind_names();                // the JSON kinds, for choice lists

// One phase: for t in [t_start_s, next piece's start):
//   l0 = l_start + v_start s + a s^2/2 + j s^3/6,   s = t - t_start_s.
struct LawPiece {
  std::string phase;  // "accelerate", "constant reel-out", "brake", "table", "on station"
  double t_start_s = 0;
  double free_length_m = 0;        // l0 at t_start_s
  double exit_velocity_m_s = 0;    // l0' at t_start_s
  double acceleration_m_s2 = 0;    // l0'' at t_start_s
  double jerk_m_s3 = 0;            // l0''' (constant in the piece)
  double free_length_at(double t) const;
  double exit_velocity_at(double t) const;
};

class DeploymentLaw {
 public:
  // MODEL.md §4 two-phase law: constant v0 from l_init until l1, constant deceleration k = v0²/(2(lf − l1)) to lf.
  //   t1 = (l1 − l_init)/v0,  t2 = t1 + 2(lf − l1)/v0.  With l1 == lf there is no brake (instant stop at t1).
  static DeploymentLaw constant_then_brake(double initial_length_m, double exit_velocity_m_s, double brake_length_m,
                                           double final_length_m);
  // Three-phase law (paper's abstract): exit velocity rises from 0 to v0 in acceleration_time_s, either linearly
  // in time ("linear_velocity": l0'' constant) or with acceleration ∝ time ("linear_acceleration":
  // l0'' = j t), then constant v0 until l1, then the constant-deceleration brake to lf.
  static DeploymentLaw three_phase(double initial_length_m, double exit_velocity_m_s, double acceleration_time_s,
                                   bool acceleration_proportional_to_time, double brake_length_m,
                                   double final_length_m);
  // Any exit-velocity profile: table of (t, l0') with linear interpolation; t[0] = 0, strictly increasing times,
  // l0' >= 0, last l0' = 0 (on station after the last knot). l0 integrates the table exactly.
  static DeploymentLaw from_table(double initial_length_m, const std::vector<double>& time_s,
                                  const std::vector<double>& exit_velocity_m_s);
  // Tether held at one free length (tests, on-station studies): a single on-station piece.
  static DeploymentLaw fixed_length(double length_m);

  double free_length_m(double t) const;
  double exit_velocity_m_s(double t) const;
  const LawPiece& piece_at(double t) const;
  std::size_t piece_index(double t) const;
  const std::vector<LawPiece>& pieces() const { return pieces_; }

  LawKind kind = LawKind::fixed_length;
  double initial_length_m() const { return pieces_.front().free_length_m; }
  double final_length_m() const { return pieces_.back().free_length_m; }
  // Start of the final deceleration (the brake) and end of deployment (exit velocity 0 for good).
  double t_decel_start_s() const { return t_decel_start_s_; }
  double t_deploy_end_s() const { return pieces_.back().t_start_s; }
  // Phase switch times (every piece start after t = 0), in increasing order.
  std::vector<double> knot_times_s() const;

 private:
  std::vector<LawPiece> pieces_;
  double t_decel_start_s_ = 0;
};

}  // namespace dtes::deployment
