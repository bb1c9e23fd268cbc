# Google Benchmark programs (docs/design.md §10: timing lives here, never in tests).
# dsc_add_benchmark(<name>) builds tests/bench/<name>.cpp into the executable
# <name>, linked to dsconflict_core and benchmark_main with the project flags.
# Run one with e.g. `<build>/tests/bench/bench_fusion`; build in Release.
find_package(benchmark REQUIRED)

function(dsc_add_benchmark name)
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
  target_link_libraries(${name} PRIVATE dsconflict_core benchmark::benchmark_main)
  dsc_target_flags(${name})
endfunction()

dsc_add_benchmark(bench_fusion)
dsc_add_benchmark(bench_attribution)
dsc_add_benchmark(bench_monitor)
target_compile_definitions(bench_monitor PRIVATE DSC_PLUGIN_BUILD_DIR="${DSC_PLUGIN_BUILD_DIR}")
dsc_add_benchmark(bench_sensors)
dsc_add_benchmark(bench_sim)
target_link_libraries(bench_sim PRIVATE dsconflict_sim)
target_compile_definitions(bench_sim PRIVATE DSC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
dsc_add_benchmark(bench_indicators)
dsc_add_benchmark(bench_analysis)
target_link_libraries(bench_analysis PRIVATE dsconflict_report)
dsc_add_benchmark(bench_eval)
dsc_add_benchmark(bench_carmen)
target_compile_definitions(bench_carmen PRIVATE
  DSC_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
# The CSAIL replay taken apart into its steps (issue 13; docs/performance.md).
dsc_add_benchmark(bench_replay_parts)
target_compile_definitions(bench_replay_parts PRIVATE
  DSC_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")

# The same-run comparison with MRPT on the CSAIL log (issue 13): built when
# MRPT's maps and obs components are installed (Debian: libmrpt-maps-dev,
# libmrpt-obs-dev; `tools/bootstrap.sh bench` installs them).
find_package(mrpt-maps CONFIG QUIET)
find_package(mrpt-obs CONFIG QUIET)
if(TARGET mrpt::maps AND TARGET mrpt::obs)
  dsc_add_benchmark(bench_mrpt)
  target_link_libraries(bench_mrpt PRIVATE mrpt::maps mrpt::obs)
  target_compile_definitions(bench_mrpt PRIVATE
    DSC_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
else()
  message(STATUS "bench_mrpt: not built (MRPT maps/obs not found; apt-get install "
                 "libmrpt-maps-dev libmrpt-obs-dev)")
endif()

# The merge of 100 shards runs the CLI (it makes the shard folders with it).
dsc_add_benchmark(bench_merge)
target_link_libraries(bench_merge PRIVATE fmt::fmt)
target_compile_definitions(bench_merge PRIVATE DSC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           DSC_CLI="$<TARGET_FILE:dsconflict>")
get_property(DSC_ALL_PLUGIN_TARGETS GLOBAL PROPERTY DSC_PLUGIN_TARGETS)
add_dependencies(bench_merge dsconflict ${DSC_ALL_PLUGIN_TARGETS})
add_dependencies(bench_monitor ${DSC_ALL_PLUGIN_TARGETS})  # loads the plugins
add_dependencies(bench_replay_parts ${DSC_ALL_PLUGIN_TARGETS})  # loads laser_beam
