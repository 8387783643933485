# Drag lifetime of the tethered system (MODEL.md §10).
add_library(dtes_lifetime
  src/atmosphere.cpp
  src/solar_activity.cpp
  src/decay.cpp
  src/lifetime.cpp
  src/report.cpp)
add_library(dtes::lifetime ALIAS dtes_lifetime)
target_include_directories(dtes_lifetime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dtes_lifetime PUBLIC dtes::core)
