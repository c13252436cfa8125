# Purpose: libFuzzer targets, one per parser (SURECOVER_FUZZ=ON, clang only; `ci/fuzz` builds
# and runs them with seed corpora from maps/, configs/ and tests/corpus/).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SURECOVER_FUZZ=ON needs clang (libFuzzer): configure with "
                      "-DCMAKE_CXX_COMPILER=clang++ or use the `fuzz` preset")
endif()

# surecover_fuzz_target(NAME SOURCE DEPS ...): NAME built from SOURCE with libFuzzer's main.
function(surecover_fuzz_target name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  surecover_common_options(${name})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  set_property(GLOBAL APPEND PROPERTY SURECOVER_FUZZ_TARGETS ${name})
endfunction()

surecover_fuzz_target(fuzz_wkt fuzz_wkt.cpp surecover_io)
surecover_fuzz_target(fuzz_yaml_map fuzz_yaml_map.cpp surecover_io)
surecover_fuzz_target(fuzz_batch_config fuzz_batch_config.cpp surecover_batch)
surecover_fuzz_target(fuzz_plan_json fuzz_plan_json.cpp surecover_validate)
# The grid-map readers (issue 6), when they are part of surecover_io.
get_target_property(io_sources surecover_io SOURCES)
if("ros_map.cpp" IN_LIST io_sources)
  surecover_fuzz_target(fuzz_ros_map fuzz_ros_map.cpp surecover_io)
endif()
if("raster_image.cpp" IN_LIST io_sources)
  surecover_fuzz_target(fuzz_raster_image fuzz_raster_image.cpp surecover_io)
endif()
if("movingai_map.cpp" IN_LIST io_sources AND "grid_trace.cpp" IN_LIST io_sources)
  surecover_fuzz_target(fuzz_movingai_map fuzz_movingai_map.cpp surecover_io)
endif()

if("geojson_map.cpp" IN_LIST io_sources)
  surecover_fuzz_target(fuzz_geojson_map fuzz_geojson_map.cpp surecover_io)
endif()

# `cmake --build build-fuzz --target fuzz_all` builds every target above.
get_property(all_targets GLOBAL PROPERTY SURECOVER_FUZZ_TARGETS)
add_custom_target(fuzz_all DEPENDS ${all_targets})
