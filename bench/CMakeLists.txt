# Purpose: Google Benchmark targets (built when libbenchmark-dev is installed; not run by CTest).

# render_bench: 4000 x 4000 heat map of the largest map per backend (render/README.md).
add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE surecover_render benchmark::benchmark)
target_compile_definitions(render_bench PRIVATE
  SURECOVER_BINARY="$<TARGET_FILE:surecover>"
  SURECOVER_BENCH_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/render_bench.yaml"
  SURECOVER_BENCH_RESULTS="${PROJECT_BINARY_DIR}/bench-results/render")
add_dependencies(render_bench surecover)
surecover_common_options(render_bench)

# import_bench: a 1000 x 1000 occupancy grid to W (src/io/grid_import.h), target < 1 s.
add_executable(import_bench import_bench.cpp)
target_link_libraries(import_bench PRIVATE surecover_io benchmark::benchmark)
surecover_common_options(import_bench)

# planner_bench: the planner's kernels and whole plans per map (docs/PERFORMANCE.md).
add_executable(planner_bench planner_bench.cpp)
target_link_libraries(planner_bench PRIVATE surecover_io surecover_planner benchmark::benchmark)
target_compile_definitions(planner_bench PRIVATE SURECOVER_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")
surecover_common_options(planner_bench)

# scaling_plot: docs/performance_scaling.{svg,png} from bench/graph_scaling.sh's CSV.
add_executable(scaling_plot scaling_plot.cpp)
target_link_libraries(scaling_plot PRIVATE surecover_render)
surecover_common_options(scaling_plot)

# graph_scaling: graph-construction time against node count, CSV for scaling_plot.
add_executable(graph_scaling graph_scaling.cpp)
target_link_libraries(graph_scaling PRIVATE surecover_io surecover_planner)
surecover_common_options(graph_scaling)

# graph_study: the adaptive graph's mechanisms one by one and coverage and planning time
# against the node budget, CSV and charts (docs/PLANNER.md, "Measurements").
add_executable(graph_study graph_study.cpp)
target_link_libraries(graph_study PRIVATE surecover_io surecover_planner surecover_render)
surecover_common_options(graph_study)
