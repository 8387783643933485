if(NOT TARGET dtes_cli)
  return()
endif()
add_executable(test_cli test_cli.cpp test_commands.cpp test_sweep.cpp test_reports.cpp test_outputs.cpp test_validate.cpp test_report_content.cpp test_validate_all.cpp test_init.cpp test_schema_help.cpp test_report_sections.cpp
               test_dispersion.cpp test_until_reentry.cpp test_density.cpp test_sweep_contour.cpp test_reliability.cpp
               test_requests.cpp test_streaming.cpp test_file_errors.cpp test_round_off.cpp
               test_success_figure.cpp test_study_figures.cpp test_renamed_results.cpp test_converged_tolerance.cpp
               test_contradictions.cpp test_independent_pins.cpp test_flight_band.cpp test_study_inputs.cpp
               test_input_wording.cpp)
target_link_libraries(test_cli PRIVATE dtes::cli GTest::gtest_main)
target_include_directories(test_cli PRIVATE ${PROJECT_SOURCE_DIR}/modules/cli/src)  # the sweep internals (test_streaming)
target_compile_definitions(test_cli PRIVATE DTES_BINARY="$<TARGET_FILE:dtes>")
add_dependencies(test_cli dtes)
gtest_discover_tests(test_cli)
# The committed reports against their manifests (scripts/report-manifest: the inputs they were made from, their
# files' bytes; milliseconds). test_reports.cpp regenerates what is cheap of them; scripts/regenerate-reports
# --check the rest.
add_test(NAME reports.manifests COMMAND ${PROJECT_SOURCE_DIR}/scripts/report-manifest check)
# The committed JSON Schema files against every shipped file, with python3-jsonschema (draft 2020-12).
add_test(NAME schema.json_schema_validates COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/json_schema_validates.py)
# Adding an analysis edits only the files modules/cli/README.md names (issue #23 item 2): no other build file or source
# keeps a list of the analyses (milliseconds).
add_test(NAME cli.adding_an_analysis
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_adding_an_analysis.py ${PROJECT_SOURCE_DIR})
