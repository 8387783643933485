#pragma once
// "kind": "length_rate_control" (MODEL.md §14): the reel a speed actuator,
// l̇_c = ω l_r k_l (1 − l/l_r) + k_θ ω l θ + k_θ̇ l θ̇ (src/reel_length_rate.cpp).
#include "dtes/deployment/controller.hpp"

namespace dtes::deployment {

struct LengthRateControlLaw {
  static constexpr std::string_view kName = "length_rate_control";
  static constexpr double kDefaultLoopTime_s = 100;  // its speed loop's yield time (reel_length_rate.cpp)
  double gain_length = 1, gain_angle = 0, gain_angle_rate = -1;  // k_l, k_θ, k_θ̇

  void parse(JsonObject& o, ClosedLoopSettings& c, const std::string& mission_dir);
  std::unique_ptr<ReelModel> make_reel(const ClosedLoopSettings& c, const Common& common) const;
  std::optional<LinearTheory> linear_theory(const ClosedLoopSettings& c, double w) const;
  std::string describe(const ClosedLoopSettings& c) const;
  void report_rows(const ClosedLoopReport& q, std::vector<std::vector<std::string>>& rows) const;
};

}  // namespace dtes::deployment
