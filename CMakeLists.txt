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
# Boost 1.74's Boost.Geometry includes headers Boost itself has deprecated
# (boost/detail/no_exceptions_support.hpp), and each file that includes it printed a note:
# ours to silence, not to act on.
add_compile_definitions(BOOST_ALLOW_DEPRECATED_HEADERS)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SURECOVER_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SURECOVER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SURECOVER_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)
# Objects instrumented by a sanitizer or the fuzzer cannot be loaded into a plain Python nor
# linked by a plain consumer project: there, no Python module and no install tests.
if(SURECOVER_SANITIZE OR SURECOVER_FUZZ OR CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  set(surecover_plain_build OFF)
else()
  set(surecover_plain_build ON)
endif()
option(SURECOVER_PYTHON "Build the surecover Python module (src/python: pybind11, numpy)" ${surecover_plain_build})
option(SURECOVER_INSTALL_TESTS "Test the installed tree, a consumer project and the Debian package" ${surecover_plain_build})

# What the libraries link (also what find_package(surecover) looks for), then what only the
# command needs.
include(cmake/SurecoverDependencies.cmake)
find_package(CLI11 2.1 REQUIRED)

# The module is built for Debian's python3 (python3-dev, python3-numpy): not for the first
# python3 on PATH, which may be another installation (pyenv). -DPython_EXECUTABLE=... picks
# another.
if(SURECOVER_PYTHON)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the module is built for")
  endif()
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
endif()

# Static libraries that can go into shared objects: the Python module (src/python) and
# consumers' own shared libraries.
if(NOT DEFINED CMAKE_POSITION_INDEPENDENT_CODE)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
elseif(SURECOVER_PYTHON AND NOT CMAKE_POSITION_INDEPENDENT_CODE)
  message(FATAL_ERROR "SURECOVER_PYTHON needs CMAKE_POSITION_INDEPENDENT_CODE=ON (the module is a shared object)")
endif()

include(GNUInstallDirs)
include(cmake/SurecoverTargets.cmake)

add_subdirectory(src)
add_subdirectory(render)
add_subdirectory(reports)
if(SURECOVER_PYTHON)
  add_subdirectory(src/python)
endif()

include(cmake/SurecoverInstall.cmake)
include(cmake/SurecoverPackaging.cmake)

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
