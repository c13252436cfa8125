# Purpose: end-to-end tests of the command line: build/surecover run as a subprocess.
surecover_test(cli_test SOURCES plan_command_test.cpp DEPS surecover_io surecover_batch)
add_dependencies(cli_test surecover)
# `surecover import` and the map formats of `surecover plan`.
surecover_test(cli_import_test SOURCES import_command_test.cpp DEPS surecover_io)
add_dependencies(cli_import_test surecover)
# The re-execution with glibc's huge-page tunable (src/cli/huge_pages.h).
surecover_test(cli_huge_pages_test SOURCES huge_pages_test.cpp ${PROJECT_SOURCE_DIR}/src/cli/huge_pages.cpp DEPS surecover_io)
target_include_directories(cli_huge_pages_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
add_dependencies(cli_huge_pages_test surecover)
