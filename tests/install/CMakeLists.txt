# Purpose: the installed tree and the Debian packages, tested as a user gets them
# (install_test.cmake, debian_package_test.cmake; scratch folders under build/install-tests/).
# Both read the whole build tree, so they need every target built (ci/build) and run one
# at a time.
set(work ${PROJECT_BINARY_DIR}/install-tests)
if(SURECOVER_PYTHON)
  set(python ${Python_EXECUTABLE})
else()
  set(python "")
endif()
add_test(NAME install_tree_and_consumer_project
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK=${work}/install "-DGENERATOR=${CMAKE_GENERATOR}" -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
          -DEXPECTED_HEADERS=${PROJECT_BINARY_DIR}/package/installed_headers.txt
          -DPYTHON=${python} -DPYTHON_INSTALL_DIR=${SURECOVER_PYTHON_INSTALL_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
add_test(NAME debian_packages
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK=${work}/debian -DVERSION=${PROJECT_VERSION}
          -DPYTHON=${python} -DPYTHON_INSTALL_DIR=${SURECOVER_PYTHON_INSTALL_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/debian_package_test.cmake)
set_tests_properties(install_tree_and_consumer_project debian_packages PROPERTIES
  RESOURCE_LOCK surecover_build_tree TIMEOUT 300 LABELS install)
# Seconds they take, about: CTest starts costly tests first (on a fresh build tree it has
# no timings of its own and would start these last).
set_tests_properties(install_tree_and_consumer_project PROPERTIES COST 15)
set_tests_properties(debian_packages PROPERTIES COST 10)
