# Purpose: tests of src/io, one file per module (map_reader, wkt, plan_writer, atomic_file).
surecover_test(io_test
  SOURCES map_reader_test.cpp wkt_test.cpp plan_writer_test.cpp atomic_file_test.cpp
  DEPS surecover_io
  LABELS sanitizer-fast)
# Map import: grid to polygon, ROS map_server, Moving AI, GeoJSON; the real maps of
# maps/real are planned and checked by the simulator.
surecover_test(io_import_test
  SOURCES occupancy_grid_test.cpp ros_map_test.cpp movingai_map_test.cpp geojson_map_test.cpp
  DEPS surecover_io surecover_sim PNG::PNG)
