# dsconflict_sim: the hallway simulator (world files, sonar/laser ray physics,
# simulated ScanSource, truth maps), used by `dsconflict simulate` and `run`.
file(GLOB DSC_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dsconflict_sim STATIC ${DSC_SIM_SOURCES})
target_include_directories(dsconflict_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dsconflict_sim PUBLIC dsconflict_core PRIVATE fmt::fmt)
dsc_target_flags(dsconflict_sim)
