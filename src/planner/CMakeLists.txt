# The planner library: Boost.Geometry, Clipper and Eigen only, no I/O, no rendering.
surecover_library(surecover_planner
  SOURCES
    geometry/vec2.cpp
    geometry/polygon.cpp
    geometry/boost_geometry.cpp
    geometry/convex_clip.cpp
    geometry/environment.cpp
    cspace/configuration_space.cpp
    cspace/ray_shooter.cpp
    motion/safe_action.cpp
    coverage/stadium.cpp
    coverage/step_region.cpp
    coverage/coverage_grid.cpp
    coverage/certainly_covered.cpp
    coverage/envelope.cpp
    coverage/region_union.cpp
    coverage/coverage_tracker.cpp
    graph/layers.cpp
    graph/heading_interval.cpp
    graph/segment_graph.cpp
    plan/reachability.cpp
    plan/forays.cpp
    plan/planner.cpp
    plan/resource_usage.cpp
  PUBLIC_DEPS Eigen3::Eigen Boost::headers Threads::Threads
  PRIVATE_DEPS PkgConfig::POLYCLIPPING)
