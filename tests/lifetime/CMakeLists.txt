add_executable(test_lifetime test_atmosphere.cpp test_solar_activity.cpp test_decay.cpp test_settings.cpp test_nrlmsise00.cpp test_geodesy.cpp test_compliance.cpp test_joint_draws.cpp test_msis_decay.cpp test_eccentric_decay.cpp test_nrlmsise00_reference.cpp test_solar_record.cpp test_median_case.cpp test_nrlmsise00_batch.cpp test_percentile_interval.cpp test_report_figures.cpp)
target_link_libraries(test_lifetime PRIVATE dtes::lifetime GTest::gtest_main)
# test_nrlmsise00_batch.cpp checks the NRLMSISE-00 orbit batch's internals (modules/lifetime/src/nrlmsise00_detail.hpp).
target_include_directories(test_lifetime PRIVATE ${CMAKE_SOURCE_DIR}/modules/lifetime/src)
target_compile_definitions(test_lifetime PRIVATE DTES_LIFETIME_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(test_lifetime TEST_PREFIX "lifetime.")
