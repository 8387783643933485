# dtes_render (dtes::render): report figures drawn by PLplot's SVG driver. Kept out of dtes::core so that the
# analysis libraries (and whoever builds on them) carry no plotting dependency; only the CLI links it.
add_library(dtes_render src/report_svg.cpp src/contour_svg.cpp src/date_axis.cpp src/axis_ticks.cpp src/axis_units.cpp
            src/frame_layout.cpp
            src/legend.cpp src/text_metrics.cpp)
add_library(dtes::render ALIAS dtes_render)
target_include_directories(dtes_render PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(dtes_render PUBLIC dtes::core PRIVATE PkgConfig::PLPLOT)
dtes_compile_checks(dtes_render)
dtes_install_library(dtes_render render)
