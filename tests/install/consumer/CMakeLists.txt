# Purpose: a project outside surecover that uses its installed CMake package the way a
# user's project would. tests/install/install_test.cmake configures and builds it against a
# fresh install (CMAKE_PREFIX_PATH = the install prefix) and runs plan_wkt.
cmake_minimum_required(VERSION 3.25)
project(surecover_consumer LANGUAGES CXX)

find_package(surecover 0.1 CONFIG REQUIRED COMPONENTS planner io)
message(STATUS "surecover ${surecover_VERSION} from ${surecover_DIR}")

add_executable(plan_wkt plan_wkt.cpp)
target_link_libraries(plan_wkt PRIVATE surecover::planner surecover::io)

# Every installed header in one translation unit with nothing but the package's targets:
# the install holds every header the public ones include.
get_target_property(include_dir surecover::planner INTERFACE_INCLUDE_DIRECTORIES)
file(GLOB_RECURSE headers RELATIVE "${include_dir}" "${include_dir}/*.h")
list(TRANSFORM headers PREPEND "#include \"")
list(TRANSFORM headers APPEND "\"\n")
string(JOIN "" text ${headers})
file(WRITE "${CMAKE_BINARY_DIR}/all_headers.cpp" "${text}")
add_library(all_headers OBJECT "${CMAKE_BINARY_DIR}/all_headers.cpp")
target_link_libraries(all_headers PRIVATE surecover::reports surecover::validate)
