# ctest install.consumer: cmake --install the build tree into a fresh prefix, configure and build the consumer
# project (find_package(dtes): dtes::deployment, and dtes::cli validating a mission with the install's shipped
# tables and no DTES_DATA_DIR) against it and run it; then move the install tree and check that
# the installed dtes still finds its shipped tables (<prefix>/share/dtes, found relative to bin/dtes), and that a
# missing table is an input error naming it.
# Inputs (-D): BUILD_DIR, SOURCE_DIR, WORK_DIR, GENERATOR, CXX_COMPILER, CXX_FLAGS, LAUNCHER.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(f lib/cmake/dtes/dtesConfig.cmake include/dtes/deployment/law.hpp bin/dtes
          share/dtes/lifetime/atmosphere_vallado_exponential.csv share/dtes/debris/flux_paper_table2_reconstruction.csv
          share/dtes/schema/dtes-mission.schema.json share/dtes/schema/dtes-sweep.schema.json
          share/dtes/schema/dtes-optimize.schema.json)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${prefix}/${f}")
  endif()
endforeach()

run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/install/consumer -B ${WORK_DIR}/consumer -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
    "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${CXX_FLAGS}" "-DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER}")
run(${CMAKE_COMMAND} --build ${WORK_DIR}/consumer)
run(${WORK_DIR}/consumer/paper_phase_times)
message(STATUS "consumer: ${out}")
if(NOT out MATCHES "brake starts at 38998.000 s, deployment ends at 40998.000 s")
  message(FATAL_ERROR "consumer printed: ${out}")
endif()

# dtes::cli: the mission loader, as the dtes command runs it, in a program of one's own outside the prefix: the
# shipped tables (the baseline's flux table) found from the install it was built against, no DTES_DATA_DIR.
# Run from a directory outside the build tree (whose build/share/dtes an ancestor search would find instead).
set(ENV{DTES_DATA_DIR} "")
string(RANDOM LENGTH 12 tag)
set(outside /tmp/dtes-install-consumer-${tag})
file(COPY ${WORK_DIR}/consumer/mission_check DESTINATION ${outside})
run(${outside}/mission_check ${SOURCE_DIR}/mission_configs/dtes_baseline.json)
file(REMOVE_RECURSE ${outside})
message(STATUS "consumer (dtes::cli): ${out}")
if(NOT out MATCHES "valid")
  message(FATAL_ERROR "consumer of dtes::cli printed: ${out}")
endif()

# A moved install: the tables are found relative to the executable, not where it was installed.
set(moved ${WORK_DIR}/moved-prefix)
file(RENAME ${prefix} ${moved})
set(mission ${SOURCE_DIR}/mission_configs/dtes_baseline.json)
set(ENV{DTES_DATA_DIR} "")
run(${moved}/bin/dtes lifetime ${mission} --json --quiet)
if(NOT out MATCHES "\"lifetime_days\"")
  message(FATAL_ERROR "moved install: no lifetime result:\n${out}")
endif()
run(${moved}/bin/dtes debris ${mission} --json --quiet)
# The paper's Table 2 from the shipped flux table (debris/flux_paper_table2_reconstruction.csv): 20 cuts per day.
if(NOT out MATCHES "\"cuts_per_day\": 19\\.99[0-9]*," OR NOT out MATCHES "Fig. 2 flux \\(reconstruction\\)")
  message(FATAL_ERROR "moved install: not the paper's 20 cuts per day from the shipped flux table:\n${out}")
endif()

# A missing table: exit 2 and a message naming the table and where it was looked for.
file(REMOVE ${moved}/share/dtes/lifetime/atmosphere_vallado_exponential.csv)
execute_process(COMMAND ${moved}/bin/dtes lifetime ${mission} --quiet RESULT_VARIABLE rc ERROR_VARIABLE err
                OUTPUT_QUIET)
if(NOT rc EQUAL 2 OR NOT err MATCHES "lifetime/atmosphere_vallado_exponential.csv\" not found: looked for ${moved}/share/dtes/lifetime/atmosphere_vallado_exponential.csv")
  message(FATAL_ERROR "missing table: exit ${rc}, message:\n${err}")
endif()
file(REMOVE_RECURSE ${WORK_DIR})
