# Debris and meteoroid cut rate on one tether strand (MODEL.md section 8).
dtes_add_module(debris
  src/flux.cpp
  src/settings.cpp
  src/flux_kinds.cpp
  src/master.cpp
  src/settings_environment.cpp
  src/environment.cpp
  src/debris.cpp
  src/output.cpp
  src/report.cpp
  src/calibration.cpp
  src/altitude.cpp)
# The flux models (include/dtes/debris/flux_kinds.hpp registers them): one source each.
target_sources(dtes_debris PRIVATE
  src/fluxes/table.cpp
  src/fluxes/kessler.cpp
  src/fluxes/grun.cpp
  src/fluxes/master.cpp)
