# dsconflict_report: report.html and compare (docs/report.md) — an SVG writer,
# charts as plain functions of the sample table and its analysis, and the
# HTML pages. Used by the CLI (run, analyze, compare).
file(GLOB DSC_REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dsconflict_report STATIC ${DSC_REPORT_SOURCES})
target_include_directories(dsconflict_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dsconflict_report PUBLIC dsconflict_core nlohmann_json::nlohmann_json
                      PRIVATE fmt::fmt)
set_target_properties(dsconflict_report PROPERTIES POSITION_INDEPENDENT_CODE ON)
dsc_target_flags(dsconflict_report)
