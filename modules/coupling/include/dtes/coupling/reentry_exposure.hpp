#pragma once
// The couplings of the analyses along the lifetime's decay, a layer of their own above the modules (issue #23
// item 4: physics out of the CLI). Survival until re-entry (issue #12): the survivability settings for a mission that lasts the orbital lifetime,
// with the cut rate following the decaying altitude. Cuts are Poisson with a rate λ(h(t)), so every count
// distribution depends on the integrated intensity Λ = ∫₀^T λ(h(t)) dt only: the cut rate along the lifetime
// module's decay history becomes survivability's cut-rate profile f(t) = q(h(t))/q(h₀).
#include <optional>

#include <string>
#include <vector>

#include "dtes/debris/debris.hpp"
#include "dtes/lifetime/lifetime.hpp"
#include "dtes/mission_common.hpp"
#include "dtes/survivability/survivability.hpp"

namespace dtes::coupling {

// The analyses' settings of one mission (null where the mission has no such section).
struct MissionModels {
  const Common& common;
  const debris::Settings* debris = nullptr;
  const survivability::Settings* survivability = nullptr;
  const lifetime::Settings* lifetime = nullptr;
};

// The decay the exposure follows, on the basis of the Findings' lifetime: the solar-cycle Monte Carlo's median case
// when the lifetime has one (the headline is its median), else the headline's own deterministic decay history.
struct ReentryHistory {
  std::vector<double> time_days, cm_altitude_km;  // from the epoch to re-entry
  double lifetime_days = 0;
  std::string basis;  // "lifetime basis: …"
};
ReentryHistory reentry_history(const MissionModels& m, const lifetime::Result& l);

// `s` (q already filled) with mission_days = T and the cut-rate profile along the history; InputError naming
// /survivability/mission_days when the decay stops at the horizon before re-entry.
void fill_until_reentry(survivability::Settings& s, const MissionModels& m, const lifetime::Result& l);

// The tether's severing hazard for the lifetime's compliance draws (NASA-STD-8719.14 4.8-1, MODEL.md §15): the
// survivability model's accumulating cuts with the cut rate q(h) at each centre-of-mass altitude (the debris
// module's rates with the debris altitude moving with the orbit, as above; or the rate given in /survivability,
// constant or scaled by the debris profile) and the common causes (knot hits n·ℓ_k·q/L, particles ≥ the strand
// separation, the given common cause). Empty without a /survivability section or any cut rate.
lifetime::CutHazard cut_hazard(const MissionModels& m);

// The flux of objects ≥ 10 cm along the decay for NASA 4.5-1 (MODEL.md §15): the Kessler model (the mission's Kessler
// source's inputs, else the standard inputs of the debris module's comparison) at each centre-of-mass altitude with
// the debris altitude moving with the orbit, integrated over sizes 0.1–10 m in the geometry the tether sees. Empty
// without a /debris section; empty with the reason in `basis` when the model cannot be evaluated for this orbit.
lifetime::LargeObjectFlux large_object_flux(const MissionModels& m);

}  // namespace dtes::coupling
