cmake_minimum_required(VERSION 3.25)
project(surecover VERSION 0.1.0 LANGUAGES CXX)

# Purpose: top-level build. Targets are split by dependency (see docs/ARCHITECTURE.md):
#   surecover_planner  Boost.Geometry, Clipper (many-polygon union), Eigen, LEMON (tour router); no I/O
#   surecover_sim      independent disk simulator, no planner code
#   surecover_io       readers/writers (yaml-cpp, nlohmann-json) around the planner
#   surecover_batch    batch runner: configs, jobs, run folders, tables (OpenSSL for hashes)
#   surecover_render   figures from saved results (render/: Cairo, OSMesa, FreeType, libpng)
#   surecover_reports  HTML index, diffs, OMPL benchmark log from saved results (reports/)
#   surecover          the command-line tool (CLI11)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SURECOVER_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SURECOVER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SURECOVER_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)

find_package(Boost 1.74 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
if(NOT TARGET yaml-cpp::yaml-cpp)
  add_library(yaml-cpp::yaml-cpp ALIAS yaml-cpp)   # yaml-cpp 0.7 exports only `yaml-cpp`
endif()
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(PNG REQUIRED)                  # map import: PNG images of ROS maps
find_package(PkgConfig REQUIRED)
pkg_check_modules(NETPBM REQUIRED IMPORTED_TARGET netpbm)  # map import: PGM images of ROS maps
pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET polyclipping)  # planner: union of many regions
find_package(lemon CONFIG REQUIRED)         # planner: min-cost flow, shortest paths, Euler tours (tour router)

include(cmake/SurecoverTargets.cmake)

add_subdirectory(src)
add_subdirectory(render)
add_subdirectory(reports)

if(SURECOVER_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(SURECOVER_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# Google Benchmark targets (bench/): built when the library is installed (ci/setup).
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_subdirectory(bench)
endif()
