# Independent simulator: depends on nothing of the planner, by design.
surecover_library(surecover_sim
  SOURCES disk_simulator.cpp plan_validator.cpp)
