# Readers and writers around the planner: yaml-cpp and nlohmann-json live here only.
surecover_library(surecover_io
  SOURCES input_error.cpp number_format.cpp wkt.cpp atomic_file.cpp map_reader.cpp plan_writer.cpp
  PUBLIC_DEPS surecover_planner nlohmann_json::nlohmann_json
  PRIVATE_DEPS yaml-cpp::yaml-cpp)
