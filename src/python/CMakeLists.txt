# Purpose: the `surecover` Python module (pybind11, numpy arrays) over the planner, the map
# readers and the simulator; built for the interpreter FindPython found (Debian's
# /usr/bin/python3 by default: CMakeLists.txt), into build/python/, installed into
# SURECOVER_PYTHON_INSTALL_DIR with the `runtime` component.
find_package(pybind11 2.10 CONFIG REQUIRED)

pybind11_add_module(surecover_python NO_EXTRAS
  module.cpp numpy_geometry.cpp environment_binding.cpp plan_keywords.cpp plan_binding.cpp validation_binding.cpp)
set_target_properties(surecover_python PROPERTIES
  OUTPUT_NAME surecover
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(surecover_python PRIVATE surecover_io surecover_validate surecover_batch)
# Only the shared libraries the module calls become its dependencies (the batch library is
# linked for the version alone), and it exports nothing of the static libraries in it.
target_link_options(surecover_python PRIVATE -Wl,--as-needed -Wl,--exclude-libs,ALL)
surecover_common_options(surecover_python)

# Relative to the install prefix. The default is where Debian's python3 finds modules
# under /usr (the Debian package's prefix); for another prefix add
# PREFIX/lib/python3/dist-packages to PYTHONPATH.
set(SURECOVER_PYTHON_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages" CACHE STRING
    "Where cmake --install puts the surecover Python module, relative to the prefix")
install(TARGETS surecover_python LIBRARY DESTINATION ${SURECOVER_PYTHON_INSTALL_DIR} COMPONENT runtime)
