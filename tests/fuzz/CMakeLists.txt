# libFuzzer targets (DSC_FUZZ=ON, clang only; preset `fuzz`, run by
# tools/fuzz.sh; docs/testing.md). Each fuzz_<reader>.cpp feeds the input to
# one reader; a dsc::Error is the documented answer to bad input, anything
# else (another exception, a crash, a leak, undefined behaviour, a timeout or
# memory beyond the limit) is a finding. fuzz_make_seeds writes the seed
# inputs that are not shipped files (dsclog, maps, CARMEN lines).
set(DSC_FUZZ_TARGETS fuzz_config fuzz_carmen fuzz_carmen_gz fuzz_dsclog fuzz_map_pgm
    fuzz_map_png fuzz_world fuzz_rig)
foreach(name ${DSC_FUZZ_TARGETS})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE dsconflict_core dsconflict_sim)
  dsc_target_flags(${name})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()

add_executable(fuzz_make_seeds make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE dsconflict_core dsconflict_sim ZLIB::ZLIB)
dsc_target_flags(fuzz_make_seeds)

add_custom_target(fuzz_targets DEPENDS ${DSC_FUZZ_TARGETS} fuzz_make_seeds)
