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
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined
                           -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()
