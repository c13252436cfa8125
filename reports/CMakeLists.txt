# Purpose: surecover_reports: what a result directory tells a person or a CI job: the HTML
# index, diffs between two results (text, markdown, HTML with pictures), the OMPL
# benchmark log. Reads results through src/io and src/batch, draws through render/; the
# planner library knows nothing of it. Boost.Geometry only in area_change.cpp.
surecover_library(surecover_reports
  SOURCES
    csv_table.cpp summary_table.cpp result_input.cpp html.cpp index_html.cpp ompl_log.cpp
    area_change.cpp area_change_figure.cpp run_diff.cpp diff_table.cpp diff_markdown.cpp diff_html.cpp
  PUBLIC_DEPS surecover_render surecover_batch surecover_io
  PRIVATE_DEPS OpenSSL::Crypto)
target_include_directories(surecover_reports PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
