# Purpose: tests of render/ (backends, composers, result reading, cell fills, primitives) and
# of `surecover render` as a subprocess. Every test runs with no DISPLAY.
find_package(PNG REQUIRED)       # decoding the figures
find_package(LibXml2 REQUIRED)   # parsing the SVGs
surecover_test(render_test
  SOURCES render_test_support.cpp canvas_test.cpp heat_map_test.cpp result_set_test.cpp cell_fill_test.cpp
          primitives_test.cpp render_command_test.cpp line_chart_test.cpp
          saved_plan_test.cpp coverage_progression_test.cpp frame_schedule_test.cpp plan_frame_test.cpp
  DEPS surecover_render PNG::PNG LibXml2::LibXml2)
target_compile_definitions(render_test PRIVATE
  SURECOVER_RENDER_TEST_RESULTS="${CMAKE_CURRENT_BINARY_DIR}/smoke-results")
add_dependencies(render_test surecover)
