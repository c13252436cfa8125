# Purpose: tests of reports/ (tables, HTML index, diff, OMPL log, area change) and of
# `surecover report` / `surecover diff` as subprocesses, on one shared smoke batch. The
# browser test needs `chromium` (ci/setup installs it).
find_package(LibXml2 REQUIRED)   # parsing the HTML
find_package(PNG REQUIRED)       # decoding the browser's screenshot
surecover_test(reports_test
  SOURCES reports_test_support.cpp csv_table_test.cpp summary_table_test.cpp index_html_test.cpp browser_test.cpp
          run_diff_test.cpp ompl_log_test.cpp area_change_test.cpp
          display_simplify_test.cpp viewer_data_test.cpp coverage_curve_svg_test.cpp viewer_html_test.cpp viewer_browser_test.cpp
  DEPS surecover_reports LibXml2::LibXml2 PNG::PNG)
target_compile_definitions(reports_test PRIVATE
  SURECOVER_REPORTS_TEST_RESULTS="${CMAKE_CURRENT_BINARY_DIR}/smoke-results")
add_dependencies(reports_test surecover)
