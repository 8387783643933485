# One Google Benchmark program per module: tests/bench/<module>_*.cpp -> bench_<module>.
foreach(m IN LISTS DTES_MODULES)  # the top CMakeLists.txt finds the modules
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${m}_*.cpp)
  if(srcs AND TARGET dtes_${m})
    add_executable(bench_${m} ${srcs})
    target_link_libraries(bench_${m} PRIVATE dtes_${m} benchmark::benchmark_main)
  endif()
endforeach()
# deployment_step_levers.cpp integrates the massless model's internal equations (modules/deployment/src/two_body.hpp).
if(TARGET bench_deployment)
  target_include_directories(bench_deployment PRIVATE ${CMAKE_SOURCE_DIR}/modules/deployment/src)
endif()
