add_library(dtes_survivability
  src/models.cpp
  src/monte_carlo.cpp
  src/survivability.cpp
  src/report.cpp)
add_library(dtes::survivability ALIAS dtes_survivability)
target_include_directories(dtes_survivability PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dtes_survivability PUBLIC dtes::core)
