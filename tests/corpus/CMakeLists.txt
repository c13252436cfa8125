# Purpose: the bad-input corpus (tests/corpus/bad/, indexed by its README.md) run through
# build/surecover, and the output-failure checks (unwritable or full output directory).
surecover_test(corpus_test SOURCES corpus_test.cpp output_failure_test.cpp DEPS surecover_io LABELS sanitizer-fast)
add_dependencies(corpus_test surecover)
# The cases are read from the README when the test binary lists them (gtest_discover_tests
# runs after each link): rebuild it when the index changes.
set_property(SOURCE corpus_test.cpp APPEND PROPERTY OBJECT_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bad/README.md)
