#pragma once
// "kind": "tension_control" (MODEL.md §14; Rupp 1975): T_c = m_r ω² [a (l − l_r) + b l̇/ω + 3 l_r] about a fixed
// reference length l_r (src/reel_tension_control.cpp).
#include "dtes/deployment/controller.hpp"

namespace dtes::deployment {

struct TensionControlLaw {
  static constexpr std::string_view kName = "tension_control";
  static constexpr double kDefaultLoopTime_s = 10;
  TensionGains tension;

  void parse(JsonObject& o, ClosedLoopSettings& c, const std::string& mission_dir);
  std::unique_ptr<ReelModel> make_reel(const ClosedLoopSettings& c, const Common& common) const;
  std::optional<LinearTheory> linear_theory(const ClosedLoopSettings& c, double w) const;
  std::string describe(const ClosedLoopSettings& c) const;
  void report_rows(const ClosedLoopReport& q, std::vector<std::vector<std::string>>& rows) const;
};

}  // namespace dtes::deployment
