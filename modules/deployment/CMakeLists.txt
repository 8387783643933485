add_library(dtes_deployment
  src/law.cpp
  src/settings.cpp
  src/simulate.cpp
  src/output.cpp
  src/stability.cpp
  src/beads.cpp)
add_library(dtes::deployment ALIAS dtes_deployment)
target_include_directories(dtes_deployment PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dtes_deployment PUBLIC dtes::core)
