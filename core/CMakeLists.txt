# dsconflict::core — belief masses, combination rules, grid, plugin interfaces
# and registry, config, I/O, evaluation, experiments. Sources are picked up by
# area folder so that each area's files can be added without editing this.
file(GLOB DSC_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/*/*.cpp)

add_library(dsconflict_core SHARED ${DSC_CORE_SOURCES})
add_library(dsconflict::core ALIAS dsconflict_core)
set_target_properties(dsconflict_core PROPERTIES OUTPUT_NAME dsconflict
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                      CXX_VISIBILITY_PRESET default EXPORT_NAME core)
target_include_directories(dsconflict_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(dsconflict_core PUBLIC cxx_std_20)
target_compile_definitions(dsconflict_core PUBLIC BOOST_DLL_USE_STD_FS
  PRIVATE DSC_BUILD_PLUGIN_DIR="${DSC_PLUGIN_BUILD_DIR}"
          DSC_BUILD_TREE_DIR="${PROJECT_BINARY_DIR}"
          DSC_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_PREFIX}/${DSC_PLUGIN_INSTALL_DIR}"
          DSC_INSTALL_PLUGIN_SUBDIR="${DSC_PLUGIN_INSTALL_DIR}"
          DSC_VERSION="${PROJECT_VERSION}")
target_link_libraries(dsconflict_core PRIVATE TBB::tbb)
target_link_libraries(dsconflict_core
  PUBLIC Boost::headers yaml-cpp ${CMAKE_DL_LIBS}
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json PNG::PNG ZLIB::ZLIB TBB::tbb OpenSSL::Crypto)
dsc_target_flags(dsconflict_core)

install(TARGETS dsconflict_core EXPORT dsconflictTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/dsc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
