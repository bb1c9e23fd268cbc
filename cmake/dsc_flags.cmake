# dsc_target_flags(TARGET): the project's compile conventions (DESIGN §10).
# -ffp-contract=off keeps results independent of FMA contraction.
function(dsc_target_flags target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                         -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
                         -Woverloaded-virtual -ffp-contract=off)
  if(DSC_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(DSC_SANITIZE)
    # float-cast-overflow is not part of GCC's -fsanitize=undefined.
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined,float-cast-overflow
                           -fno-sanitize-recover=undefined,float-cast-overflow
                           -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined,float-cast-overflow)
  endif()
  if(DSC_FUZZ)
    # Coverage instrumentation for libFuzzer in every library; the fuzz
    # targets link -fsanitize=fuzzer (tests/fuzz) for libFuzzer's main.
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
  if(DSC_TSAN)
    target_compile_options(${target} PRIVATE -fsanitize=thread -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=thread)
  endif()
endfunction()
