# The plugin SDK test (docs/design.md §9, docs/writing-an-indicator.md): installs this
# build to a temporary prefix, scaffolds a plugin with the installed
# `dsconflict new-indicator`, builds it out of tree with find_package(dsconflict)
# + dsc_add_plugin, checks `dsconflict plugins` lists it (DSC_PLUGIN_PATH, then
# after installing it into the prefix), runs it from a small program built
# against the installed package (check/) and in a short `dsconflict run` of a
# simulated hallway (config plugin_paths); builds the installed examples
# (examples/, dsc::Monitor) against the package and runs monitor_carmen.
# Needs the whole project built.
if(DSC_SANITIZE)
  return()  # the out-of-tree build would have to repeat the sanitizer flags
endif()
add_test(NAME plugin_sdk
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_sdk_test.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/work ${CMAKE_CURRENT_SOURCE_DIR}/check
                 ${CMAKE_COMMAND} ${CMAKE_CXX_COMPILER} ${PROJECT_SOURCE_DIR})
set_tests_properties(plugin_sdk PROPERTIES LABELS "sdk;integration" TIMEOUT 300
                     SKIP_RETURN_CODE 77)
