# One executable per module: tests/validation/<module>_*.cpp, linked against that module's library.
foreach(m IN LISTS DTES_MODULES)  # the top CMakeLists.txt finds the modules
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${m}_*.cpp)
  if(srcs AND TARGET dtes_${m})
    add_executable(validation_${m} ${srcs})
    target_link_libraries(validation_${m} PRIVATE dtes_${m} GTest::gtest_main)
    gtest_discover_tests(validation_${m} TEST_PREFIX "validation.")
  endif()
endforeach()
