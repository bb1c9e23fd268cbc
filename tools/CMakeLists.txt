add_subdirectory(sim)
add_subdirectory(report)
add_subdirectory(dsconflict)
