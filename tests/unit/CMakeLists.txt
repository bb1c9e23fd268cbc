# Every tests/unit/test_*.cpp is one GoogleTest executable, labelled "core" if
# its name starts with test_core_, "sensor" if test_sensor_ (these two also run
# under ASan/UBSan: the sensor models write into caller-sized buffers), else
# "unit".
file(GLOB DSC_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${DSC_UNIT_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE dsconflict_core GTest::gtest_main yaml-cpp)
  target_compile_definitions(${name} PRIVATE
    DSC_TEST_PLUGIN_DIR="${DSC_PLUGIN_BUILD_DIR}"
    DSC_TEST_FIXTURE_DIR="${PROJECT_BINARY_DIR}/test-plugins"
    DSC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    DSC_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  dsc_target_flags(${name})
  # One label per test: gtest_discover_tests writes PROPERTIES unquoted into
  # set_tests_properties, so the list "unit;core" became LABELS unit plus a
  # stray word, and `ctest -L core` (preset asan-core) found no tests at all.
  set(label unit)
  if(name MATCHES "^test_core_")
    set(label core)
  elseif(name MATCHES "^test_sensor_")
    set(label sensor)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endforeach()

# Simulator tests (tools/sim), and the monitor's (it compares with a batch
# run of a simulated hallway), also link the simulator library; every test
# may load the built plugins (and the registry fixtures), so it depends on them.
get_property(DSC_ALL_PLUGIN_TARGETS GLOBAL PROPERTY DSC_PLUGIN_TARGETS)
foreach(src ${DSC_UNIT_TESTS})
  get_filename_component(name ${src} NAME_WE)
  if(name MATCHES "^test_sim_" OR name STREQUAL "test_core_monitor" OR name STREQUAL
     "test_replay_fingerprint")
    target_link_libraries(${name} PRIVATE dsconflict_sim)
  endif()
  if(name MATCHES "^test_report_")
    target_link_libraries(${name} PRIVATE dsconflict_report)
  endif()
  # Sensor-model tests may include a model's own header (sensors/<model>/).
  if(name MATCHES "^test_sensor_")
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/sensors)
  endif()
  if(name STREQUAL "test_core_shard")
    target_link_libraries(${name} PRIVATE ZLIB::ZLIB)  # writes corrupt final-cells files
  endif()
  add_dependencies(${name} ${DSC_ALL_PLUGIN_TARGETS})
endforeach()
