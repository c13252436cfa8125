# Purpose: tests of src/io, one file per module (map_reader, wkt, plan_writer, atomic_file).
surecover_test(io_test
  SOURCES map_reader_test.cpp wkt_test.cpp plan_writer_test.cpp atomic_file_test.cpp
  DEPS surecover_io)
