# Purpose: CTest script (cmake -P): `cpack -G DEB` on the build, then checks the two
# packages: every shared library the command and the Python module load belongs to a
# package the runtime package Depends on; the command and the module run from the extracted
# package (--version, a small plan, the same plan from Python); the -dev package holds the
# CMake package, headers and libraries, and Depends only on packages that exist.
# Arguments (-D): BUILD_DIR, SOURCE_DIR, WORK, VERSION (the project's), PYTHON (interpreter,
# or empty without the module), PYTHON_INSTALL_DIR (relative to /usr).
cmake_minimum_required(VERSION 3.25)
include("${CMAKE_CURRENT_LIST_DIR}/test_support.cmake")

file(REMOVE_RECURSE "${WORK}")
run(cpack COMMAND cpack -G DEB --config "${BUILD_DIR}/CPackConfig.cmake" -B "${WORK}/packages")
execute_process(COMMAND dpkg --print-architecture OUTPUT_VARIABLE arch OUTPUT_STRIP_TRAILING_WHITESPACE)
set(runtime_deb "${WORK}/packages/surecover_${VERSION}_${arch}.deb")
set(dev_deb "${WORK}/packages/surecover-dev_${VERSION}_${arch}.deb")
foreach(deb IN ITEMS "${runtime_deb}" "${dev_deb}")
  if(NOT EXISTS "${deb}")
    file(GLOB made "${WORK}/packages/*.deb")
    message(FATAL_ERROR "cpack made no ${deb} (made: ${made})")
  endif()
  run(info COMMAND dpkg-deb -I "${deb}")
  message(STATUS "${run_output}")
endforeach()

# Depends of a package as a list of package names (versions and alternatives dropped).
function(depends_of deb out_var)
  run(depends COMMAND dpkg-deb -f "${deb}" Depends)
  string(REGEX REPLACE "\\([^)]*\\)" "" names "${run_output}")
  string(REGEX REPLACE "[ \n]" "" names "${names}")
  string(REPLACE "|" "," names "${names}")
  string(REPLACE "," ";" names "${names}")
  list(REMOVE_DUPLICATES names)
  set(${out_var} "${names}" PARENT_SCOPE)
endfunction()

# The runtime package, extracted.
set(root "${WORK}/root")
run(extract COMMAND dpkg-deb -x "${runtime_deb}" "${root}")
set(command "${root}/usr/bin/surecover")
set(shared_objects "${command}")
if(PYTHON)
  file(GLOB module "${root}/usr/${PYTHON_INSTALL_DIR}/surecover*.so")
  if(NOT module)
    message(FATAL_ERROR "no Python module under ${root}/usr/${PYTHON_INSTALL_DIR}")
  endif()
  list(APPEND shared_objects "${module}")
endif()

# The path ldd resolves `library` (a DT_NEEDED name) to in `ldd_output`: a line
# "NAME => PATH (address)", or "PATH (address)" for the dynamic loader.
function(resolved_path ldd_output library out_var)
  string(REGEX REPLACE "([][+.*()^$?|\\])" "\\\\\\1" name "${library}")
  string(REPLACE "\n" ";" lines "${ldd_output}")
  foreach(line IN LISTS lines)
    # (Two tests, not one with OR: a failed MATCHES clears CMAKE_MATCH_1.)
    if(line MATCHES "^[ \t]*${name} => (/[^ ]+) \\(")
      set(${out_var} "${CMAKE_MATCH_1}" PARENT_SCOPE)
      return()
    elseif(line MATCHES "^[ \t]*(/[^ ]*/${name}) \\(")
      set(${out_var} "${CMAKE_MATCH_1}" PARENT_SCOPE)
      return()
    endif()
  endforeach()
  message(FATAL_ERROR "ldd cannot resolve ${library}:\n${ldd_output}")
endfunction()

# Every library an ELF file loads directly (DT_NEEDED, resolved by ldd) comes from a package
# the runtime package depends on.
set(needed "")  # "OBJECT|LIBRARY|PATH" entries
foreach(object IN LISTS shared_objects)
  run(readelf COMMAND readelf -d "${object}")
  string(REGEX MATCHALL "\\(NEEDED\\)[^\n]*" needed_lines "${run_output}")
  if(NOT needed_lines)
    message(FATAL_ERROR "${object}: readelf lists no needed library:\n${run_output}")
  endif()
  run(ldd COMMAND ldd "${object}")
  set(ldd_output "${run_output}")
  foreach(line IN LISTS needed_lines)
    string(REGEX REPLACE ".*\\[(.+)\\].*" "\\1" library "${line}")
    resolved_path("${ldd_output}" "${library}" path)
    list(APPEND needed "${object}|${library}|${path}")
  endforeach()
endforeach()
# The names dpkg may know each path under (under /lib or /usr/lib, the symbolic links
# resolved or not: usrmerge), asked in one dpkg -S (it reads its whole database each time).
set(candidates "")
foreach(entry IN LISTS needed)
  string(REGEX REPLACE ".*[|]" "" path "${entry}")
  file(REAL_PATH "${path}" real)
  foreach(name IN ITEMS "${path}" "${real}")
    string(REGEX REPLACE "^/usr/" "/" without_usr "${name}")
    list(APPEND candidates "${without_usr}" "/usr${without_usr}")
  endforeach()
endforeach()
list(REMOVE_DUPLICATES candidates)
execute_process(COMMAND dpkg -S ${candidates} OUTPUT_VARIABLE owners ERROR_QUIET)  # exit 1: some unknown
string(REPLACE "\n" ";" owner_lines "${owners}")
foreach(line IN LISTS owner_lines)
  if(line MATCHES "^([^:, ]+)[^ ]*: (/.+)$")  # "package:arch: /path"
    set("owner_${CMAKE_MATCH_2}" "${CMAKE_MATCH_1}")
  endif()
endforeach()
depends_of("${runtime_deb}" runtime_depends)
foreach(entry IN LISTS needed)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 object)
  list(GET parts 1 library)
  list(GET parts 2 path)
  file(REAL_PATH "${path}" real)
  set(package "")
  foreach(name IN ITEMS "${path}" "${real}")
    string(REGEX REPLACE "^/usr/" "/" without_usr "${name}")
    foreach(candidate IN ITEMS "${without_usr}" "/usr${without_usr}")
      if(NOT package AND DEFINED "owner_${candidate}")
        set(package "${owner_${candidate}}")
      endif()
    endforeach()
  endforeach()
  if(NOT package)
    message(FATAL_ERROR "${object} loads ${library} (${path}), which no Debian package installed")
  endif()
  if(NOT package IN_LIST runtime_depends)
    message(FATAL_ERROR "${object} loads ${library} (package ${package}), not in Depends: ${runtime_depends}")
  endif()
endforeach()
list(LENGTH needed needed_count)
message(STATUS "${needed_count} needed libraries, each from a package in Depends")
foreach(package IN ITEMS fonts-dejavu-core)  # read by path at run time, not linked
  if(NOT package IN_LIST runtime_depends)
    message(FATAL_ERROR "runtime package does not depend on ${package}: ${runtime_depends}")
  endif()
endforeach()

# The extracted command runs.
run(version COMMAND "${command}" --version)
string(REGEX MATCH "^surecover ${VERSION}( \\([^)]+\\))?\n$" version_line "${run_output}")
if(NOT version_line)
  message(FATAL_ERROR "surecover --version printed '${run_output}', expected surecover ${VERSION}")
endif()
set(map "${SOURCE_DIR}/maps/small/square.yaml")
run(plan COMMAND "${command}" plan "${map}" --theta-max 1 --threads 2 --out "${WORK}/plan")
file(READ "${WORK}/plan/plan.json" plan_json)
string(JSON coverage GET "${plan_json}" coverage_ratio)

# The extracted Python module plans the same.
if(PYTHON)
  list(GET module 0 module)
  # (Lines, not semicolons: CMake would split the argument at them.)
  set(script "import surecover\nassert surecover.__file__ == '${module}', surecover.__file__\n\
print('%.17g' % surecover.plan(surecover.read_map('${map}'), 1).coverage_ratio)")
  run(python_module COMMAND ${CMAKE_COMMAND} -E env "PYTHONPATH=${root}/usr/${PYTHON_INSTALL_DIR}" PYTHONNOUSERSITE=1
                            PYTHONDONTWRITEBYTECODE=1 "${PYTHON}" -c "${script}")
  expect_equal("${run_output}" "${coverage}\n" "the packaged module's coverage against the packaged command's")
endif()

# The -dev package: the CMake package, headers and libraries under /usr; its Depends are
# packages this machine knows (and has installed: the build used them).
run(contents COMMAND dpkg-deb -c "${dev_deb}")
foreach(file IN ITEMS ./usr/lib/cmake/surecover/surecoverConfig.cmake ./usr/lib/cmake/surecover/surecoverTargets.cmake
                      ./usr/include/surecover/planner/plan/planner.h ./usr/lib/libsurecover_planner.a)
  expect_in("${run_output}" " ${file}\n" "surecover-dev contents")
endforeach()
depends_of("${dev_deb}" dev_depends)
foreach(package IN LISTS dev_depends)
  execute_process(COMMAND dpkg-query -W -f=\${Status} "${package}" OUTPUT_VARIABLE status ERROR_QUIET)
  if(NOT status STREQUAL "install ok installed")
    message(FATAL_ERROR "surecover-dev depends on ${package}, which is not an installed Debian package")
  endif()
endforeach()
message(STATUS "Debian package test passed: coverage ${coverage}")
