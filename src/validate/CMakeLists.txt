# Validation of saved results with the independent simulator (no planner geometry).
surecover_library(surecover_validate
  SOURCES run_validation.cpp
  PUBLIC_DEPS surecover_sim surecover_io)
