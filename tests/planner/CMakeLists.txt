# One test file per planner module; the simulation test runs plans through src/sim.
surecover_test(planner_test
  SOURCES environment_test.cpp configuration_space_test.cpp ray_shooter_test.cpp
          safe_action_test.cpp coverage_test.cpp convex_clip_test.cpp polygon_offset_test.cpp polygon_intersection_test.cpp graph_test.cpp graph_builder_test.cpp
          route_test.cpp component_walker_test.cpp euler_path_test.cpp prefix_search_test.cpp reverse_delete_test.cpp planner_test.cpp
  DEPS surecover_io surecover_sim)
surecover_test(planner_simulation_test SOURCES plan_simulation_test.cpp
  DEPS surecover_io surecover_sim)
