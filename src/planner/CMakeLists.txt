# The planner library: Boost.Geometry, Clipper, Eigen and LEMON only, no I/O, no rendering.
surecover_library(surecover_planner
  SOURCES
    geometry/vec2.cpp
    geometry/polygon.cpp
    geometry/boost_geometry.cpp
    geometry/convex_clip.cpp
    geometry/clipper_paths.cpp
    geometry/polygon_offset.cpp
    geometry/polygon_intersection.cpp
    geometry/environment.cpp
    cspace/configuration_space.cpp
    cspace/ray_shooter.cpp
    motion/safe_action.cpp
    coverage/stadium.cpp
    coverage/step_region.cpp
    coverage/coverage_grid.cpp
    coverage/coverage_counts.cpp
    coverage/certainly_covered.cpp
    coverage/envelope.cpp
    coverage/region_union.cpp
    coverage/growing_union.cpp
    coverage/coverage_tracker.cpp
    graph/layers.cpp
    graph/heading_interval.cpp
    graph/segment_graph.cpp
    graph/adaptive_nodes.cpp
    graph/graph_builder.cpp
    plan/conditioned_map.cpp
    plan/components.cpp
    plan/start_choice.cpp
    plan/edge_regions.cpp
    plan/reachability.cpp
    plan/scan_ahead.cpp
    plan/forays.cpp
    plan/route.cpp
    plan/route_paper.cpp
    plan/reverse_delete.cpp
    plan/route_graph.cpp
    plan/coverage_candidates.cpp
    plan/component_chain.cpp
    plan/euler_path.cpp
    plan/prefix_search.cpp
    plan/component_walker.cpp
    plan/route_tour.cpp
    plan/lemon_graphs.cpp
    plan/coverage_curve.cpp
    plan/planner.cpp
    plan/resource_usage.cpp
  PUBLIC_DEPS Eigen3::Eigen Boost::headers Threads::Threads
  PRIVATE_DEPS PkgConfig::POLYCLIPPING lemon::lemon)
# LEMON 1.3's maps use std::allocator::construct, removed in C++20: its one bridge file is
# built as C++17 (plan/lemon_graphs.h).
set_source_files_properties(plan/lemon_graphs.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17")
