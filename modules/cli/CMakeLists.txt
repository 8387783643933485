# The module libraries the CLI links: the analyses its registry adapts (src/analyses/, listed in
# include/dtes/cli/analysis_list.hpp) and the layers above them. Built once every one exists (modules are developed in
# parallel).
set(DTES_CLI_MODULES deployment debris survivability lifetime optimize coupling)
foreach(m IN LISTS DTES_CLI_MODULES)
  if(NOT TARGET dtes_${m})
    message(STATUS "dtes CLI not built: the module library dtes_${m} is missing")
    return()
  endif()
endforeach()
# dtes_cli: the analysis registry (one descriptor per analysis in src/analyses/), mission loading, combined report,
# sweeps and the command line (a library so tests can drive it); dtes: the executable.
add_library(dtes_cli src/registry.cpp src/analyses/deployment.cpp src/analyses/flight_band.cpp src/analyses/debris.cpp
            src/analyses/survivability.cpp src/analyses/lifetime.cpp
            src/mission.cpp src/analyses.cpp src/warnings.cpp src/sweep.cpp src/sweep_inputs.cpp src/sweep_figures.cpp src/sweep_labels.cpp src/sweep_merge.cpp src/sweep_stream.cpp src/sweep_points.cpp src/sweep_merge_stream.cpp src/dispersion_figures.cpp src/dispersion.cpp
            src/dispersion_summary.cpp src/study_notes.cpp src/init.cpp src/schema_help.cpp src/schema_describe.cpp src/density_command.cpp src/optimize_run.cpp
            src/optimize_command.cpp src/app.cpp src/app_sweep.cpp src/app_commands.cpp)
# The describe pass's corpus (schema_describe.cpp): every shipped mission, trade-study and optimization file and the
# describe inputs of schema/describe/, compiled in (regenerated when one changes or a file is added).
file(GLOB DTES_SCHEMA_CORPUS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/mission_configs/*.json
     ${PROJECT_SOURCE_DIR}/examples/*.json ${PROJECT_SOURCE_DIR}/schema/describe/*.json)
list(SORT DTES_SCHEMA_CORPUS)
set(DTES_CORPUS_TEXT "constexpr CorpusFile kSchemaCorpus[] = {\n")
foreach(f ${DTES_SCHEMA_CORPUS})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${f})
  file(READ ${f} DTES_CORPUS_FILE)
  file(RELATIVE_PATH DTES_CORPUS_NAME ${PROJECT_SOURCE_DIR} ${f})
  string(APPEND DTES_CORPUS_TEXT "    {\"${DTES_CORPUS_NAME}\", R\"dtes_json(${DTES_CORPUS_FILE})dtes_json\"},\n")
endforeach()
string(APPEND DTES_CORPUS_TEXT "};\n")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/generated/schema_corpus.inc.tmp "${DTES_CORPUS_TEXT}")
configure_file(${CMAKE_CURRENT_BINARY_DIR}/generated/schema_corpus.inc.tmp
               ${CMAKE_CURRENT_BINARY_DIR}/generated/schema_corpus.inc COPYONLY)
# The JSON Schema files (generated from the parsers, committed; a test checks they are current): share/dtes/schema/.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/schema/ DESTINATION ${CMAKE_INSTALL_DATADIR}/dtes/schema
        FILES_MATCHING PATTERN "*.schema.json")
add_library(dtes::cli ALIAS dtes_cli)
target_include_directories(dtes_cli PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
list(TRANSFORM DTES_CLI_MODULES PREPEND dtes:: OUTPUT_VARIABLE dtes_cli_module_targets)
target_link_libraries(dtes_cli PUBLIC dtes::core ${dtes_cli_module_targets} PRIVATE CLI11::CLI11)
dtes_compile_checks(dtes_cli)
target_compile_definitions(dtes_cli PRIVATE DTES_VERSION="${PROJECT_VERSION}")
target_link_libraries(dtes_cli PUBLIC dtes::render)  # report figures (PLplot): only the CLI links the renderer
dtes_install_library(dtes_cli cli)  # find_package(dtes): dtes::cli, the missions, reports and sweeps as a library

add_executable(dtes src/main.cpp)
target_link_libraries(dtes PRIVATE dtes_cli)
dtes_compile_checks(dtes)
# The executable sits at the top of the build tree: build/dtes.
set_target_properties(dtes PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS dtes RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})  # <prefix>/bin/dtes finds <prefix>/share/dtes
