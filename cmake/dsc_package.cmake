# Installs the CMake package so that out-of-tree plugins can do
#   find_package(dsconflict REQUIRED)
#   dsc_add_plugin(NAME my_indicator SOURCES my_indicator.cpp)
include(CMakePackageConfigHelpers)
set(DSC_CMAKE_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/dsconflict")
install(EXPORT dsconflictTargets NAMESPACE dsconflict:: DESTINATION "${DSC_CMAKE_INSTALL_DIR}")
configure_package_config_file(cmake/dsconflictConfig.cmake.in
  "${PROJECT_BINARY_DIR}/dsconflictConfig.cmake" INSTALL_DESTINATION "${DSC_CMAKE_INSTALL_DIR}")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/dsconflictConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/dsconflictConfig.cmake"
              "${PROJECT_BINARY_DIR}/dsconflictConfigVersion.cmake"
              cmake/dsc_add_plugin.cmake
        DESTINATION "${DSC_CMAKE_INSTALL_DIR}")
