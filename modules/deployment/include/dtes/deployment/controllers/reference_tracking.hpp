#pragma once
// "kind": "reference_tracking" (MODEL.md §14; SEDS-2): a reference trajectory l_ref(t) tracked by the Rupp gains on
// the tension, through an ideal actuator or the deployer's barberpole brake (src/reel_tracking.cpp).
#include "dtes/deployment/controller.hpp"
#include "dtes/deployment/law.hpp"

namespace dtes::deployment {

struct ReferenceTrackingLaw {
  static constexpr std::string_view kName = "reference_tracking";
  static constexpr double kDefaultLoopTime_s = 10;
  TensionGains tension;
  std::optional<DeployerSettings> brake;  // absent: an ideal tension actuator
  std::optional<DeploymentLaw> reference;  // l_ref(t), l̇_ref(t) (the paper's law or a table)

  void parse(JsonObject& o, ClosedLoopSettings& c, const std::string& mission_dir);
  std::unique_ptr<ReelModel> make_reel(const ClosedLoopSettings& c, const Common& common) const;
  std::optional<LinearTheory> linear_theory(const ClosedLoopSettings& c, double w) const;
  std::string describe(const ClosedLoopSettings& c) const;
  void report_rows(const ClosedLoopReport& q, std::vector<std::vector<std::string>>& rows) const;
  const DeployerSettings* deployer() const { return brake ? &*brake : nullptr; }
};

}  // namespace dtes::deployment
