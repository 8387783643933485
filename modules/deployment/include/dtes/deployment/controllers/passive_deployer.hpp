#pragma once
// "kind": "passive_deployer" (MODEL.md §14; Carroll 1993): the end mass pulls the tether off a fixed spool through a
// barberpole brake on an open-loop schedule n(L) (src/reel_deployer.cpp).
#include "dtes/deployment/controller.hpp"

namespace dtes::deployment {

struct PassiveDeployerLaw {
  static constexpr std::string_view kName = "passive_deployer";
  static constexpr double kDefaultLoopTime_s = 10;
  static constexpr bool kPassive = true;
  DeployerSettings spool;

  void parse(JsonObject& o, ClosedLoopSettings& c, const std::string& mission_dir);
  std::unique_ptr<ReelModel> make_reel(const ClosedLoopSettings& c, const Common& common) const;
  std::string describe(const ClosedLoopSettings& c) const;
  void report_rows(const ClosedLoopReport& q, std::vector<std::vector<std::string>>& rows) const;
  const DeployerSettings* deployer() const { return &spool; }
};

}  // namespace dtes::deployment
