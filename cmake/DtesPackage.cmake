# find_package(dtes) for projects built on DTES: <prefix>/lib/cmake/dtes/dtesConfig.cmake, its version file and the
# exported targets dtes::core, dtes::render and one dtes::NAME per module (dtes::cli among them). Every path in
# them is relative to the installed config file, so an install tree can be moved.
include(CMakePackageConfigHelpers)
set(DTES_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/dtes)
install(EXPORT dtesTargets NAMESPACE dtes:: DESTINATION ${DTES_INSTALL_CMAKEDIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/dtesConfig.cmake.in ${PROJECT_BINARY_DIR}/dtesConfig.cmake
                              INSTALL_DESTINATION ${DTES_INSTALL_CMAKEDIR}
                              PATH_VARS CMAKE_INSTALL_DATADIR)
# 0.y releases change their interfaces: only the same minor version is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/dtesConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/dtesConfig.cmake ${PROJECT_BINARY_DIR}/dtesConfigVersion.cmake
              ${CMAKE_CURRENT_LIST_DIR}/dtes_installed_data_dir.cpp
        DESTINATION ${DTES_INSTALL_CMAKEDIR})
