# Purpose: tests of src/batch (config, jobs, records, runner) and, as subprocesses, of the
# batch and merge commands (resume, shards, a real SIGKILL).
surecover_test(batch_test
  SOURCES batch_config_test.cpp job_test.cpp job_record_test.cpp batch_runner_test.cpp
  DEPS surecover_batch)
surecover_test(batch_command_test SOURCES batch_command_test.cpp DEPS nlohmann_json::nlohmann_json)
add_dependencies(batch_command_test surecover)
