# dtes_add_module(NAME SOURCES...): the static library dtes_NAME (alias dtes::NAME) of one analysis module, with
# its public headers in include/ and dtes::core linked publicly (modules/README.md).
function(dtes_add_module name)
  add_library(dtes_${name} ${ARGN})
  add_library(dtes::${name} ALIAS dtes_${name})
  target_include_directories(dtes_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(dtes_${name} PUBLIC dtes::core)
endfunction()
