# Debris and meteoroid cut rate on one tether strand (MODEL.md section 8).
add_library(dtes_debris
  src/flux.cpp
  src/parse.cpp
  src/debris.cpp
  src/report.cpp)
add_library(dtes::debris ALIAS dtes_debris)
target_include_directories(dtes_debris PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dtes_debris PUBLIC dtes::core)
