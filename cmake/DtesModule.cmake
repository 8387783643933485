# Library targets of DTES and what installing them means. Included by the top CMakeLists.txt.
include(GNUInstallDirs)

# dtes_install_library(TARGET EXPORT_NAME): install TARGET as dtes::EXPORT_NAME in the dtesTargets export set, and
# the headers of its include/ directory (the build uses them in place: build/install include paths).
function(dtes_install_library target export_name)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
  install(TARGETS ${target} EXPORT dtesTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

# dtes_compile_checks(TARGET): the project's own warnings made errors on TARGET (every dtes library and program; not
# third-party code): a switch on an enum that misses an enumerator (-Wswitch, issue #23 item 3), so a kind added to an
# enum cannot be silently unhandled.
# With DTES_FUZZ (clang), every dtes library also carries libFuzzer's coverage instrumentation
# (-fsanitize=fuzzer-no-link), so the fuzz targets are guided by the coverage of the code they test, not only of their
# harness. The programs and tests linking those libraries need nothing more: the sanitizer runtime defines the
# coverage callbacks. One tree (build-fuzz/) then serves both the sanitized suite and the fuzzers.
function(dtes_compile_checks target)
  target_compile_options(${target} PRIVATE -Werror=switch)
  get_target_property(type ${target} TYPE)
  if(DTES_FUZZ AND type STREQUAL "STATIC_LIBRARY")
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endfunction()

# dtes_module_data(MODULE DIR): the module's shipped tables. io::data_file("MODULE/NAME") finds them in the
# share/dtes/ nearest above the running binary: installed as <prefix>/share/dtes/MODULE, and in the build tree as
# build/share/dtes/MODULE, a link to the source directory (so an edited table needs no re-configure).
function(dtes_module_data module dir)
  if(NOT IS_DIRECTORY ${dir})
    return()
  endif()
  file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/dtes)
  file(CREATE_LINK ${dir} ${PROJECT_BINARY_DIR}/share/dtes/${module} SYMBOLIC)
  install(DIRECTORY ${dir}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/dtes/${module})
endfunction()

# dtes_add_module(NAME SOURCES...): the static library dtes_NAME (alias dtes::NAME) of one analysis module, with
# its public headers in include/ and dtes::core linked publicly (modules/README.md); installed and exported as
# dtes::NAME, with its data/ directory (if any) as share/dtes/NAME.
function(dtes_add_module name)
  add_library(dtes_${name} ${ARGN})
  add_library(dtes::${name} ALIAS dtes_${name})
  target_include_directories(dtes_${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(dtes_${name} PUBLIC dtes::core)
  dtes_compile_checks(dtes_${name})
  dtes_install_library(dtes_${name} ${name})
  dtes_module_data(${name} ${CMAKE_CURRENT_SOURCE_DIR}/data)
endfunction()
