# The browser test: report.html and compare.html of a small run opened in
# headless Chromium (Debian's `chromium`, installed by tools/bootstrap.sh
# test): no console errors, the expected figures in the DOM, screenshots kept
# in <build>/tests/browser/artifacts/.
add_test(NAME browser_report
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_browser_test.sh $<TARGET_FILE:dsconflict>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
set_tests_properties(browser_report PROPERTIES LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 300)
