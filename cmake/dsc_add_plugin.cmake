# dsc_add_plugin(NAME <name> SOURCES <file.cpp>... [OUTPUT_DIRECTORY <dir>] [NO_INSTALL])
#
# Builds one dsconflict plugin (an indicator or a sensor model) as a MODULE
# library named dsc_<name>.so with hidden visibility, linked to dsconflict::core.
# Inside the project the library lands in <build>/plugins, where the registry
# finds it with no flag; installed, it goes to <libdir>/dsconflict/plugins.
function(dsc_add_plugin)
  cmake_parse_arguments(ARG "NO_INSTALL" "NAME;OUTPUT_DIRECTORY" "SOURCES" ${ARGN})
  if(NOT ARG_NAME OR NOT ARG_SOURCES)
    message(FATAL_ERROR "dsc_add_plugin: NAME and SOURCES are required")
  endif()
  set(target dsc_${ARG_NAME})
  add_library(${target} MODULE ${ARG_SOURCES})
  set_target_properties(${target} PROPERTIES PREFIX "" OUTPUT_NAME "dsc_${ARG_NAME}"
                        CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  if(TARGET dsconflict_core)
    target_link_libraries(${target} PRIVATE dsconflict_core)
  else()
    target_link_libraries(${target} PRIVATE dsconflict::core)
  endif()
  if(COMMAND dsc_target_flags)
    dsc_target_flags(${target})
  else()
    target_compile_options(${target} PRIVATE -Wall -Wextra -ffp-contract=off)
  endif()
  if(ARG_OUTPUT_DIRECTORY)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${ARG_OUTPUT_DIRECTORY}")
  elseif(DEFINED DSC_PLUGIN_BUILD_DIR)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${DSC_PLUGIN_BUILD_DIR}")
  endif()
  if(NOT ARG_NO_INSTALL AND DEFINED DSC_PLUGIN_INSTALL_DIR)
    install(TARGETS ${target} LIBRARY DESTINATION "${DSC_PLUGIN_INSTALL_DIR}")
  endif()
endfunction()
