# Drag lifetime of the tethered system (MODEL.md §10).
dtes_add_module(lifetime
  src/atmosphere.cpp
  src/atmosphere_spec.cpp
  src/geodetic_atmosphere.cpp
  src/sso_geometry.cpp
  src/compliance.cpp
  src/compliance_draws.cpp
  src/compliance_matrix.cpp
  src/median_case.cpp
  src/large_objects.cpp
  src/solar_activity.cpp
  src/solar_record.cpp
  src/msafe.cpp
  src/decay.cpp
  src/decay_eccentric.cpp
  src/settings.cpp
  src/settings_nrlmsise00.cpp
  src/nrlmsise00_atmosphere.cpp
  src/lifetime.cpp
  src/outputs.cpp
  src/verdict_censoring.cpp
  src/output.cpp
  src/report.cpp
  src/report_compliance.cpp
  src/report_history.cpp)
# The atmosphere kinds (include/dtes/lifetime/atmosphere_kinds.hpp registers them): one source each.
target_sources(dtes_lifetime PRIVATE
  src/atmospheres/activity_table.cpp
  src/atmospheres/vallado.cpp
  src/atmospheres/harris_priester.cpp
  src/atmospheres/f107.cpp
  src/atmospheres/exponential.cpp
  src/atmospheres/nrlmsise00.cpp)
include(${CMAKE_CURRENT_SOURCE_DIR}/nrlmsise00.cmake)  # NRLMSISE-00: sources and the embedded coefficients

# The python module links this library built position-independent (python/CMakeLists.txt); nothing interposes its
# functions (a static library), so let the compiler inline and specialise them within a source as without -fPIC
# (issue #24: the decay's density reads are small functions called ~50 000 times a decay).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(dtes_lifetime PRIVATE -fno-semantic-interposition)
endif()
