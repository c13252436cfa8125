# Purpose: the modules, in the order data flows through them (docs/ARCHITECTURE.md).
add_subdirectory(planner)
add_subdirectory(sim)
add_subdirectory(io)
add_subdirectory(batch)
add_subdirectory(validate)
add_subdirectory(cli)
