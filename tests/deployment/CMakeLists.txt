add_executable(test_deployment test_law.cpp test_dynamics.cpp test_settings.cpp test_three_d.cpp test_stability.cpp test_damper.cpp test_beads.cpp)
target_link_libraries(test_deployment PRIVATE dtes::deployment GTest::gtest_main)
gtest_discover_tests(test_deployment TEST_PREFIX "deployment.")
