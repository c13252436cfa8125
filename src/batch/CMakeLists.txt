# The batch runner: configs, jobs, run folders, tables, manifest (yaml-cpp, OpenSSL).
set(version_cpp ${PROJECT_BINARY_DIR}/generated/surecover_version.cpp)
add_custom_target(surecover_version_file
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${version_cpp}
          -DPACKAGE=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${version_cpp}
  COMMENT "Reading the tool version from git describe")
surecover_library(surecover_batch
  SOURCES batch_config.cpp hashing.cpp job.cpp job_record.cpp progress.cpp batch_runner.cpp
          ${version_cpp}
  PUBLIC_DEPS surecover_io surecover_validate
  PRIVATE_DEPS yaml-cpp::yaml-cpp OpenSSL::Crypto)
add_dependencies(surecover_batch surecover_version_file)
