# Purpose: surecover_reports: what a result directory tells a person or a CI job: the HTML
# index, diffs between two results (text, markdown, HTML with pictures), the OMPL
# benchmark log. Reads results through src/io and src/batch, draws through render/; the
# planner library knows nothing of it. Boost.Geometry only in area_change.cpp and
# display_simplify.cpp.
# The step viewer's script and style sheet, embedded into the library as raw strings; a
# change to either reconfigures and rebuilds.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer.js VIEWER_JS)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer.css VIEWER_CSS)
foreach(asset VIEWER_JS VIEWER_CSS)
  string(FIND "${${asset}}" ")surecover_asset" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "reports/viewer: ${asset} contains the raw-string delimiter )surecover_asset")
  endif()
endforeach()
configure_file(viewer_assets.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS viewer/viewer.js viewer/viewer.css)

surecover_library(surecover_reports
  SOURCES
    csv_table.cpp summary_table.cpp result_input.cpp html.cpp index_html.cpp ompl_log.cpp
    area_change.cpp area_change_figure.cpp run_diff.cpp diff_table.cpp diff_markdown.cpp diff_html.cpp
    display_simplify.cpp viewer_data.cpp coverage_curve_svg.cpp viewer_html.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp
  PUBLIC_DEPS surecover_render surecover_batch surecover_io
  PRIVATE_DEPS OpenSSL::Crypto)
target_include_directories(surecover_reports PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
