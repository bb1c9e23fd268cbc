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
endfunction()
