# Double-tether survivability and knot sizing (MODEL.md §9).
dtes_add_module(survivability
  src/closed_forms.cpp
  src/monte_carlo.cpp
  src/settings.cpp
  src/survivability.cpp
  src/output.cpp
  src/report.cpp)

