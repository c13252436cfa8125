# Purpose: tests mirror the source tree, one test file per module.
add_subdirectory(sim)
add_subdirectory(planner)
add_subdirectory(io)
add_subdirectory(cli)
add_subdirectory(ci)
add_subdirectory(batch)
add_subdirectory(corpus)
add_subdirectory(render)
