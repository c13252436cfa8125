# Readers and writers around the planner: yaml-cpp, nlohmann-json, libpng and libnetpbm live
# here only.
surecover_library(surecover_io
  SOURCES input_error.cpp number_format.cpp wkt.cpp atomic_file.cpp yaml_errors.cpp map_reader.cpp
          plan_writer.cpp
          occupancy_grid.cpp grid_components.cpp grid_trace.cpp
          wall_straightening.cpp inside_simplify.cpp reachable_region.cpp grid_import.cpp
          raster_image.cpp pnm_image.cpp png_image.cpp ros_map.cpp movingai_map.cpp geojson_map.cpp
          map_writer.cpp grid_map_settings.cpp plan_front_end.cpp
  PUBLIC_DEPS surecover_planner nlohmann_json::nlohmann_json
  PRIVATE_DEPS yaml-cpp::yaml-cpp PNG::PNG PkgConfig::NETPBM)
