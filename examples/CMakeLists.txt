# Example programs of the dsconflict library API (docs/monitor.md). Built by
# the project (top-level CMakeLists.txt) and, on their own, against an
# installed dsconflict — the SDK test (tests/plugin_sdk) builds the installed
# copy of this folder (<prefix>/share/dsconflict/examples):
#   cmake -S <prefix>/share/dsconflict/examples -B build -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.25)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(dsconflict_examples LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  find_package(dsconflict REQUIRED)
endif()

add_executable(monitor_carmen monitor_carmen.cpp)
target_link_libraries(monitor_carmen PRIVATE dsconflict::core)
if(COMMAND dsc_target_flags)
  dsc_target_flags(monitor_carmen)
endif()
if(NOT CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  # Inside the project: the plugins it loads are built with it.
  get_property(DSC_ALL_PLUGIN_TARGETS GLOBAL PROPERTY DSC_PLUGIN_TARGETS)
  add_dependencies(monitor_carmen ${DSC_ALL_PLUGIN_TARGETS})
  install(FILES CMakeLists.txt monitor_carmen.cpp
          DESTINATION ${CMAKE_INSTALL_DATADIR}/dsconflict/examples)
endif()
