add_executable(test_deployment test_law.cpp test_dynamics.cpp test_settings.cpp test_three_d.cpp test_stability.cpp test_damper.cpp test_beads.cpp test_shared.cpp test_reel.cpp test_closed_loop.cpp test_bead_chain.cpp test_verdict.cpp test_slack_resolution.cpp)
target_link_libraries(test_deployment PRIVATE dtes::deployment GTest::gtest_main)
gtest_discover_tests(test_deployment TEST_PREFIX "deployment.")
# The models' shared internal headers (src/dynamics.hpp, src/diagnostics.hpp) are tested directly.
target_include_directories(test_deployment PRIVATE ${CMAKE_SOURCE_DIR}/modules/deployment/src)
