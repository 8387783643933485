add_library(dtes_core
  src/json_reader.cpp
  src/json_values.cpp
  src/input_wording.cpp
  src/json_override.cpp
  src/json_text.cpp
  src/schema_record.cpp
  src/mission_common.cpp
  src/geodesy.cpp
  src/io.cpp
  src/io_output.cpp
  src/io_report_directory.cpp
  src/io_inputs.cpp
  src/io_cleanup.cpp
  src/cancel.cpp
  src/parallel.cpp
  src/integers.cpp
  src/progress.cpp
  src/materials.cpp
  src/report.cpp
  src/report_html.cpp)
add_library(dtes::core ALIAS dtes_core)
target_include_directories(dtes_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(dtes_core PUBLIC nlohmann_json::nlohmann_json fmt::fmt Boost::headers Threads::Threads)
# Shipped data tables live with their modules (modules/<module>/data); io::data_file finds them at run time
# relative to the running binary (cmake/DtesModule.cmake), so no object depends on the checkout's path.
dtes_compile_checks(dtes_core)
dtes_install_library(dtes_core core)

# The PLplot figure renderer: presentation, linked by the CLI only.
add_subdirectory(render)
