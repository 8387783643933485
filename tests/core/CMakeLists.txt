add_executable(test_core test_json_reader.cpp test_io_signals.cpp test_report.cpp test_report_contour.cpp test_io.cpp test_io_output.cpp test_io_report.cpp test_parallel.cpp test_random.cpp test_materials.cpp test_progress.cpp test_date_axis.cpp test_model_doc.cpp test_input_mistakes.cpp test_figure_checks.cpp test_thinning.cpp test_figure_styles.cpp
  test_figure_layout.cpp test_figure_units.cpp)
target_link_libraries(test_core PRIVATE dtes::core dtes::render GTest::gtest_main)
gtest_discover_tests(test_core)
