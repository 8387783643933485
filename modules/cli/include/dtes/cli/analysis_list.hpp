#pragma once
// The CLI's one list of analyses (issue #23 item 2), in report order. Each entry names an analysis, the type of what
// the mission holds for it (its parsed section: the member Mission::NAME) and the type of its result (the member
// Results::NAME, a std::optional of it). Everything else follows from this list and the analysis's descriptor
// (NAME_descriptor(), in src/analyses/): the Analysis enumerator, the registry, the help's command lines, parsing,
// running, the JSON, the report's sections, Findings and Warnings, the sweep columns and their labels. Adding an
// analysis: modules/cli/README.md, "Adding an analysis".
#include <optional>

#include "dtes/cli/analyses/flight_band.hpp"
#include "dtes/cli/analyses/survivability_run.hpp"
#include "dtes/debris/debris.hpp"
#include "dtes/deployment/deployment.hpp"
#include "dtes/lifetime/lifetime.hpp"

// DTES_CLI_ANALYSES(ENTRY) calls ENTRY(NAME, SECTION_TYPE, RESULT_TYPE) once per analysis.
#define DTES_CLI_ANALYSES(ENTRY)                                                                                     \
  ENTRY(deployment, std::optional<deployment::Settings>, deployment::Result)                                         \
  /* the stability maps read /deployment; the mission says only whether it has /deployment/stability */             \
  ENTRY(stability, bool, deployment::StabilityResult)                                                                \
  /* the model's band against a flight reads /deployment/observed/model_band and reruns the deployment */           \
  ENTRY(flight_band, std::optional<FlightBandSettings>, FlightBandResult)                                            \
  ENTRY(debris, std::optional<debris::Settings>, debris::Result)                                                     \
  ENTRY(survivability, std::optional<survivability::Settings>, SurvivabilityRun)                                     \
  ENTRY(lifetime, std::optional<lifetime::Settings>, lifetime::Result)
