# Tether deployment dynamics: laws, two-body 2-D/3-D, bead tether, end damper, stability maps (MODEL.md §1-7);
# closed-loop laws and the passive deployer (MODEL.md §14).
dtes_add_module(deployment
  src/law.cpp
  src/law_constant_then_brake.cpp
  src/law_three_phase.cpp
  src/law_table.cpp
  src/reel.cpp
  src/settings.cpp
  src/simulate.cpp
  src/output.cpp
  src/report.cpp
  src/report_closed_loop.cpp
  src/flight_compare.cpp
  src/stability.cpp
  src/stability_compare.cpp
  src/verdict.cpp
  src/beads.cpp
  src/linear_theory.cpp
  src/reel_deployer.cpp
  src/reel_length_rate.cpp
  src/reel_tension_control.cpp
  src/reel_tracking.cpp
  src/settings_closed_loop.cpp
  src/settings_observed.cpp
  src/settings_run_checks.cpp
  src/settings_detail.hpp
  src/law_phases.hpp
  src/tension_servo.hpp
  src/diagnostics.hpp
  src/dynamics.hpp
  src/events.hpp
  src/tether_strands.hpp)

