# End-to-end tests of the dsconflict CLI: each test_*.cpp runs the built
# program as a user would (exit codes, messages, result folders).
file(GLOB DSC_INTEGRATION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${DSC_INTEGRATION_TESTS})
  get_filename_component(name ${src} NAME_WE)
  set(target integration_${name})
  add_executable(${target} ${src})
  target_link_libraries(${target} PRIVATE dsconflict_core GTest::gtest_main ZLIB::ZLIB)
  target_compile_definitions(${target} PRIVATE
    DSC_CLI="$<TARGET_FILE:dsconflict>"
    DSC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    DSC_PLUGIN_BUILD_DIR="${DSC_PLUGIN_BUILD_DIR}"
    DSC_CXX="${CMAKE_CXX_COMPILER}"
    DSC_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  dsc_target_flags(${target})
  get_property(DSC_ALL_PLUGIN_TARGETS GLOBAL PROPERTY DSC_PLUGIN_TARGETS)
  add_dependencies(${target} dsconflict ${DSC_ALL_PLUGIN_TARGETS})
  gtest_discover_tests(${target} PROPERTIES LABELS integration DISCOVERY_TIMEOUT 60)
endforeach()
