# Purpose: `cmake --install`: the surecover command, the static libraries with their public
# headers (docs/ARCHITECTURE.md, "Public headers") and the CMake package that
# find_package(surecover CONFIG) reads (targets surecover::planner, surecover::io, ...).
# Components: `runtime` (the command; the Python module, src/python) and `development`
# (libraries, headers, CMake package); cmake/SurecoverPackaging.cmake makes one Debian
# package of each.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Where the CMake package goes, relative to the prefix (find_package looks in
# <prefix>/lib/cmake/surecover).
set(SURECOVER_CMAKE_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/surecover")

# The planner's API and the entry points of the other libraries; installed with every
# project header they include (surecover_public_header_closure). Keep docs/ARCHITECTURE.md's
# list the same.
set(SURECOVER_PUBLIC_HEADERS
  planner/plan/planner.h
  io/input_error.h io/map_reader.h io/grid_map_settings.h io/wkt.h io/plan_writer.h io/map_writer.h
  validate/run_validation.h
  batch/batch_runner.h batch/version.h
  render/render_result_dir.h
  reports/index_html.h reports/ompl_log.h reports/run_diff.h reports/diff_markdown.h reports/diff_html.h)

# The library targets, in dependency order: exported as surecover::<name without the prefix>.
set(SURECOVER_INSTALLED_LIBRARIES
  surecover_planner surecover_sim surecover_io surecover_validate surecover_batch
  surecover_render surecover_reports)

# A project header "dir/name.h" lives in src/ (planner, io, ...) or at the top (render,
# reports): its path in the source tree, or "" for a header of another project.
function(surecover_header_source header out_var)
  set(found "")
  foreach(root "${PROJECT_SOURCE_DIR}/src" "${PROJECT_SOURCE_DIR}")
    if(EXISTS "${root}/${header}" AND NOT IS_DIRECTORY "${root}/${header}")
      set(found "${root}/${header}")
      break()
    endif()
  endforeach()
  set(${out_var} "${found}" PARENT_SCOPE)
endfunction()

# Every project header reachable from `headers` through `#include "..."`, themselves
# included, as paths relative to an include root ("planner/plan/planner.h", ...). A public
# header naming a file that does not exist is a configure error.
function(surecover_public_header_closure out_var)
  set(pending ${ARGN})
  set(closure "")
  foreach(header IN LISTS pending)
    surecover_header_source("${header}" source)
    if(source STREQUAL "")
      message(FATAL_ERROR "public header ${header} not found under src/ or the source root")
    endif()
  endforeach()
  while(pending)
    list(POP_FRONT pending header)
    if(header IN_LIST closure)
      continue()
    endif()
    surecover_header_source("${header}" source)
    if(source STREQUAL "")
      continue()  # another project's header that happens to use quotes
    endif()
    list(APPEND closure "${header}")
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${source}")
    file(STRINGS "${source}" includes REGEX "^[ \t]*#[ \t]*include[ \t]*\"")
    foreach(line IN LISTS includes)
      string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"([^\"]+)\".*$" "\\1" included "${line}")
      list(APPEND pending "${included}")
    endforeach()
  endwhile()
  list(SORT closure)
  set(${out_var} "${closure}" PARENT_SCOPE)
endfunction()

# The command.
install(TARGETS surecover RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)

# The libraries and their export set.
install(TARGETS ${SURECOVER_INSTALLED_LIBRARIES}
        EXPORT surecoverTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/surecover)
install(EXPORT surecoverTargets
        NAMESPACE surecover::
        DESTINATION ${SURECOVER_CMAKE_INSTALL_DIR}
        COMPONENT development)

# Public headers under include/surecover/, keeping their directories.
surecover_public_header_closure(SURECOVER_INSTALLED_HEADERS ${SURECOVER_PUBLIC_HEADERS})
foreach(header IN LISTS SURECOVER_INSTALLED_HEADERS)
  surecover_header_source("${header}" source)
  get_filename_component(subdir "${header}" DIRECTORY)
  install(FILES "${source}" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/surecover/${subdir}" COMPONENT development)
endforeach()

# The package: surecoverConfig.cmake (dependencies, then the targets) and its version file.
configure_package_config_file(
  "${PROJECT_SOURCE_DIR}/cmake/surecoverConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/package/surecoverConfig.cmake"
  INSTALL_DESTINATION "${SURECOVER_CMAKE_INSTALL_DIR}")
# 0.x releases: a new minor version may change the API.
write_basic_package_version_file(
  "${PROJECT_BINARY_DIR}/package/surecoverConfigVersion.cmake"
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/package/surecoverConfig.cmake"
              "${PROJECT_BINARY_DIR}/package/surecoverConfigVersion.cmake"
        DESTINATION "${SURECOVER_CMAKE_INSTALL_DIR}"
        COMPONENT development)
install(FILES "${PROJECT_SOURCE_DIR}/cmake/SurecoverDependencies.cmake"
        DESTINATION "${SURECOVER_CMAKE_INSTALL_DIR}"
        RENAME surecoverDependencies.cmake
        COMPONENT development)

# The installed header list, for tests/install to compare the install with.
list(JOIN SURECOVER_INSTALLED_HEADERS "\n" surecover_header_lines)
file(CONFIGURE OUTPUT "${PROJECT_BINARY_DIR}/package/installed_headers.txt" CONTENT "${surecover_header_lines}\n")
