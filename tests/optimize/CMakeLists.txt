# The optimize module: file validation and scoring (no analyses), and the known-answer problems run through the
# CLI's evaluation (each design as a sweep point), so these tests link dtes::cli.
if(NOT TARGET dtes_cli)
  return()
endif()
add_executable(test_optimize test_problem.cpp test_known_answers.cpp test_outputs.cpp test_censoring.cpp
               test_file_inputs.cpp)
target_link_libraries(test_optimize PRIVATE dtes::cli dtes::optimize GTest::gtest_main)
gtest_discover_tests(test_optimize TEST_PREFIX "optimize.")
