// Purpose: a program built against the installed surecover package: plans a WKT map at
// THETA degrees and prints the coverage ratio (%.17g, as CMake reads plan.json numbers)
// and the number of steps. Usage: plan_wkt MAP.wkt THETA
#include "io/map_reader.h"
#include "planner/plan/planner.h"

#include <cstdio>
#include <exception>
#include <numbers>
#include <string>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: plan_wkt MAP.wkt THETA_DEGREES\n");
    return 2;
  }
  try {
    const surecover::io::MapFile map = surecover::io::read_map(argv[1]);
    surecover::PlannerOptions options;
    options.theta_max = std::stod(argv[2]) * std::numbers::pi / 180.0;
    const surecover::PlanResult plan = surecover::plan_coverage(map.environment, options);
    std::printf("coverage %.17g steps %zu\n", plan.coverage_ratio, plan.steps.size());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "plan_wkt: %s\n", e.what());
    return 1;
  }
}
