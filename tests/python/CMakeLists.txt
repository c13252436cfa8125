# Purpose: the pytest suites of the surecover Python module, run by the interpreter the
# module was built for (Debian's python3 -m pytest: python3-pytest) against build/python/;
# the command they compare with is build/surecover. One CTest test per file, but
# test_plan.py, the longest (about 50 s), is split in two by pytest's -k so that CTest can
# run the halves side by side.
# Each entry: CTest name, file, -k expression ("" for the whole file), COST (seconds, about
# what it takes: CTest starts the costly tests first, and on a fresh build tree, with no
# timings of its own yet, it would start these last, after every GoogleTest test).
set(suites
  "read_map|test_read_map.py||2"
  "plan_same_as_command|test_plan.py|same_plan_as_the_command|30"
  "plan|test_plan.py|not same_plan_as_the_command|25"
  "validate|test_validate.py||6"
  "docs_example|test_docs_example.py||4")
foreach(entry IN LISTS suites)
  string(REPLACE "|" ";" fields "${entry}")
  list(GET fields 0 name)
  list(GET fields 1 file)
  list(GET fields 2 expression)
  list(GET fields 3 cost)
  set(select "")
  if(expression)
    set(select -k "${expression}")
  endif()
  add_test(NAME python_${name}
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${select} ${CMAKE_CURRENT_SOURCE_DIR}/${file})
  set_tests_properties(python_${name} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;SURECOVER_SOURCE_DIR=${PROJECT_SOURCE_DIR};SURECOVER_BINARY=$<TARGET_FILE:surecover>;MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1;PYTHONNOUSERSITE=1"
    LABELS python TIMEOUT 300 COST ${cost})
endforeach()
