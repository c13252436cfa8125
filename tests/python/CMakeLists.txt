# Purpose: the pytest suites of the surecover Python module, one CTest test per file, run by
# the interpreter the module was built for (Debian's python3 -m pytest: python3-pytest)
# against build/python/; the command they compare with is build/surecover.
set(suites read_map plan validate docs_example)
foreach(suite IN LISTS suites)
  add_test(NAME python_${suite}
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_${suite}.py)
  set_tests_properties(python_${suite} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;SURECOVER_SOURCE_DIR=${PROJECT_SOURCE_DIR};SURECOVER_BINARY=$<TARGET_FILE:surecover>;MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1;PYTHONNOUSERSITE=1"
    LABELS python TIMEOUT 300)
endforeach()
