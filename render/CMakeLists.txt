# Purpose: surecover_render, the figures: a narrow drawing interface (canvas.h) with a Cairo
# backend (PNG, SVG, PDF) and an OSMesa backend (PNG raster, no display or GPU), and the
# figure composers written once against it. Reads results through surecover_io; the
# planner library knows nothing of it.
# Cairo, OSMesa, FreeType and libpng are found with the other dependencies
# (cmake/SurecoverDependencies.cmake).

# The figure font, from the Debian package fonts-dejavu-core (ci/setup): the same file on
# every machine, so figures are too.
set(SURECOVER_FONT_FILE "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf" CACHE FILEPATH "TrueType font of the figures")
if(NOT EXISTS "${SURECOVER_FONT_FILE}")
  message(FATAL_ERROR "figure font ${SURECOVER_FONT_FILE} not found: install fonts-dejavu-core (ci/setup)")
endif()

surecover_library(surecover_render
  SOURCES
    palette.cpp font.cpp marker.cpp dash.cpp stroke_geometry.cpp png_writer.cpp
    cairo_canvas.cpp cell_fill.cpp osmesa_canvas.cpp
    figure.cpp figure_writer.cpp map_transform.cpp nice_numbers.cpp legend.cpp scale_bar.cpp
    result_set.cpp heat_map.cpp coverage_chart.cpp line_chart.cpp render_result_dir.cpp
    saved_plan.cpp coverage_progression.cpp frame_schedule.cpp plan_frame.cpp
  PUBLIC_DEPS surecover_io
  # OSMesa first and alone: it carries the GL entry points; a libGL before it would take
  # every GL call and do nothing with it.
  PRIVATE_DEPS PkgConfig::OSMESA PkgConfig::CAIRO Freetype::Freetype PNG::PNG)
target_include_directories(surecover_render PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_compile_definitions(surecover_render PRIVATE SURECOVER_FONT_FILE="${SURECOVER_FONT_FILE}")

# surecover_animation: a saved run played back as a video (`surecover animate`, the batch's
# output.animations): frames from surecover_render's Cairo canvas, MP4 through FFmpeg's
# libraries (H.264 by libx264), GIF through giflib. Its own library so that only the
# command and its tests link FFmpeg.
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
find_package(GIF 5 REQUIRED)
surecover_library(surecover_animation
  SOURCES mp4_encoder.cpp gif_encoder.cpp animate_run.cpp
  PUBLIC_DEPS surecover_render
  PRIVATE_DEPS PkgConfig::FFMPEG GIF::GIF)
target_include_directories(surecover_animation PUBLIC ${PROJECT_SOURCE_DIR})
