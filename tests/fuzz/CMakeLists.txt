# libFuzzer targets (clang only): -DDTES_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++. scripts/fuzz runs each for a bounded
# time; corpus/ seeds them with the shipped mission configs and tables.
foreach(f mission tables)
  add_executable(fuzz_${f} fuzz_${f}.cpp)
  target_compile_options(fuzz_${f} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${f} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_mission PRIVATE dtes::cli)
target_link_libraries(fuzz_tables PRIVATE dtes::cli)
