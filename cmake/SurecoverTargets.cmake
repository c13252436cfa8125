# Purpose: one helper per target kind so warnings, determinism and sanitizer flags live in one place.

# Flags every surecover target gets. -ffp-contract=off keeps floating point identical across
# compilers' fused-multiply-add choices, so outputs are byte-identical everywhere. The code
# is position independent (CMakeLists.txt); -fno-semantic-interposition lets the compiler
# inline and optimise across its functions as in an executable (nothing interposes them).
function(surecover_common_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter
                                           $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>  # GCC 12 false positives in Eigen/Boost.Geometry
                                           -ffp-contract=off -fno-semantic-interposition)
  if(SURECOVER_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
  if(SURECOVER_FUZZ)
    # Coverage feedback for libFuzzer in every library; undefined behaviour aborts, so the
    # fuzzer reports it as a crash.
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                                             -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# surecover_library(NAME SOURCES a.cpp ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...]): a static
# library surecover_<x>, also known as surecover::<x>, the name find_package(surecover)
# exports it under (cmake/SurecoverInstall.cmake). Headers are included from src/ in the
# build and from <prefix>/include/surecover once installed.
function(surecover_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  string(REGEX REPLACE "^surecover_" "" export_name ${name})
  set_target_properties(${name} PROPERTIES EXPORT_NAME ${export_name})
  add_library(surecover::${export_name} ALIAS ${name})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
  target_compile_features(${name} PUBLIC cxx_std_20)  # the headers are C++20, for consumers too
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  surecover_common_options(${name})
endfunction()

# surecover_test(NAME SOURCES a_test.cpp ... DEPS ...): a GoogleTest binary registered with CTest.
function(surecover_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    SURECOVER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SURECOVER_BINARY="$<TARGET_FILE:surecover>")
  surecover_common_options(${name})
  # LABELS: CTest labels of every test of the binary (sanitizer-fast: ci/test-sanitizers --fast).
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS "${ARG_LABELS}")
endfunction()
