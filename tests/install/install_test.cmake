# Purpose: CTest script (cmake -P): installs the build into a fresh prefix under WORK, checks
# what the install holds, then builds tests/install/consumer against it as a user's project
# would and checks that its plan, the installed command's and the installed Python module's
# agree. Arguments (-D): BUILD_DIR, SOURCE_DIR, WORK, GENERATOR, CXX_COMPILER,
# EXPECTED_HEADERS (file listing the public header closure), PYTHON (interpreter, or empty
# without the module), PYTHON_INSTALL_DIR (relative to the prefix).
cmake_minimum_required(VERSION 3.25)
include("${CMAKE_CURRENT_LIST_DIR}/test_support.cmake")

file(REMOVE_RECURSE "${WORK}")
set(prefix "${WORK}/prefix")
run(install COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")

# The command, the libraries, the package files.
foreach(file IN ITEMS bin/surecover lib/libsurecover_planner.a lib/libsurecover_io.a lib/libsurecover_sim.a
                      lib/libsurecover_validate.a lib/libsurecover_batch.a lib/libsurecover_render.a
                      lib/libsurecover_reports.a
                      lib/cmake/surecover/surecoverConfig.cmake lib/cmake/surecover/surecoverConfigVersion.cmake
                      lib/cmake/surecover/surecoverTargets.cmake lib/cmake/surecover/surecoverDependencies.cmake)
  if(NOT EXISTS "${prefix}/${file}")
    message(FATAL_ERROR "not installed: ${file}")
  endif()
endforeach()

# Exactly the public headers and what they include, nothing else under include/.
file(GLOB_RECURSE installed RELATIVE "${prefix}/include/surecover" "${prefix}/include/*")
list(SORT installed)
file(STRINGS "${EXPECTED_HEADERS}" expected)
list(SORT expected)
if(NOT installed STREQUAL expected)
  message(FATAL_ERROR "installed headers differ from the public closure:\n installed: ${installed}\n expected: ${expected}")
endif()
list(LENGTH installed header_count)
message(STATUS "${header_count} headers installed")

# The package is relocatable: no path into the source or build tree.
file(GLOB package_files "${prefix}/lib/cmake/surecover/*.cmake")
foreach(file IN LISTS package_files)
  file(READ "${file}" text)
  foreach(tree IN ITEMS "${SOURCE_DIR}" "${BUILD_DIR}")
    string(FIND "${text}" "${tree}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "${file} names ${tree}")
    endif()
  endforeach()
endforeach()

# The installed command plans the map the consumer plans.
set(map "${SOURCE_DIR}/maps/small/square_ccw.wkt")
run(version COMMAND "${prefix}/bin/surecover" --version)
run(command_plan COMMAND "${prefix}/bin/surecover" plan "${map}" --theta-max 1 --threads 2 --out "${WORK}/command_plan")
file(READ "${WORK}/command_plan/plan.json" plan_json)
string(JSON coverage GET "${plan_json}" coverage_ratio)
string(JSON steps LENGTH "${plan_json}" steps)
set(expected_line "coverage ${coverage} steps ${steps}")

# A project of its own, finding surecover only in the prefix.
run(consumer_configure
    COMMAND ${CMAKE_COMMAND} -S "${SOURCE_DIR}/tests/install/consumer" -B "${WORK}/consumer" -G "${GENERATOR}"
            -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}" "-DCMAKE_PREFIX_PATH=${prefix}"
            -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF)
expect_in("${run_output}" "from ${prefix}/lib/cmake/surecover" "consumer configure")
run(consumer_build COMMAND ${CMAKE_COMMAND} --build "${WORK}/consumer" -j 2)
run(consumer_run COMMAND "${WORK}/consumer/plan_wkt" "${map}" 1)
expect_equal("${run_output}" "${expected_line}\n" "the consumer's plan against the command's")

# The installed Python module, alone on its path, gives the same plan.
if(PYTHON)
  # (Lines, not semicolons: CMake would split the argument at them.)
  set(script "import surecover\nassert surecover.__file__.startswith('${prefix}/'), surecover.__file__\n\
p = surecover.plan(surecover.read_map('${map}'), 1)\nprint('coverage %.17g steps %d' % (p.coverage_ratio, len(p.headings_deg)))")
  run(python_module COMMAND ${CMAKE_COMMAND} -E env "PYTHONPATH=${prefix}/${PYTHON_INSTALL_DIR}" PYTHONNOUSERSITE=1
                            PYTHONDONTWRITEBYTECODE=1 "${PYTHON}" -c "${script}")
  expect_equal("${run_output}" "${expected_line}\n" "the installed Python module's plan against the command's")
endif()
message(STATUS "install test passed: ${expected_line}")
