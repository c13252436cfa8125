surecover_test(ci_examples_test SOURCES ci_examples_test.cpp DEPS surecover_io surecover_reports yaml-cpp::yaml-cpp)
add_dependencies(ci_examples_test surecover)
