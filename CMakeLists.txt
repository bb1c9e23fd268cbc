cmake_minimum_required(VERSION 3.25)
project(dsconflict VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Dempster-Shafer conflict indicators for occupancy-grid mapping")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Warnings are errors in the presets (CMakePresets.json: every one sets it
# ON, and CI builds through them); OFF otherwise, so that a user building with
# another compiler or a newer release does not fail on a warning it adds.
option(DSC_WERROR "Treat warnings as errors" OFF)
option(DSC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DSC_BUILD_TESTS "Build the test suite" ON)
option(DSC_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(DSC_TSAN "Build with ThreadSanitizer (preset tsan)" OFF)
if(DSC_TSAN AND (DSC_SANITIZE OR DSC_FUZZ))
  message(FATAL_ERROR "DSC_TSAN cannot be combined with DSC_SANITIZE or DSC_FUZZ")
endif()
option(DSC_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; preset fuzz)" OFF)
if(DSC_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "DSC_FUZZ=ON needs clang (libFuzzer); use the preset: cmake --preset fuzz")
endif()

include(GNUInstallDirs)
set(DSC_PLUGIN_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/dsconflict/plugins")
set(DSC_PLUGIN_BUILD_DIR "${PROJECT_BINARY_DIR}/plugins")

# Warning and floating-point flags shared by every target of the project (and by
# out-of-tree plugins through the package config): see cmake/dsc_flags.cmake.
include(cmake/dsc_flags.cmake)
include(cmake/dsc_add_plugin.cmake)

find_package(yaml-cpp REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(OpenSSL REQUIRED)  # SHA-256 of configs (sharded runs)
find_package(TBB REQUIRED)
find_package(CLI11 QUIET)

add_subdirectory(core)
add_subdirectory(sensors)
add_subdirectory(plugins)
add_subdirectory(tools)
add_subdirectory(examples)  # programs using the library API (docs/monitor.md)

if(DSC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DSC_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

include(cmake/dsc_package.cmake)

# The example configs, worlds and rigs, so that the install tree alone runs
# the main job and the tutorial:
#   dsconflict run <prefix>/share/dsconflict/configs/examples/hallways.yaml
# (relative paths inside the configs keep working: the layout is the same).
install(DIRECTORY configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/dsconflict/configs)
