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

# The animation (surecover_animation: FFmpeg, giflib): its encoders, the frames of a run
# decoded back with libavformat / giflib, and `surecover animate` as a subprocess.
pkg_check_modules(TEST_FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
find_package(GIF 5 REQUIRED)
surecover_test(animation_test
  SOURCES render_test_support.cpp video_decoding.cpp mp4_encoder_test.cpp gif_encoder_test.cpp animate_run_test.cpp
  DEPS surecover_animation PNG::PNG PkgConfig::TEST_FFMPEG GIF::GIF)
target_compile_definitions(animation_test PRIVATE
  SURECOVER_RENDER_TEST_RESULTS="${CMAKE_CURRENT_BINARY_DIR}/smoke-results")
add_dependencies(animation_test surecover)
