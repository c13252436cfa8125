// Purpose: paths into the source tree for tests (SURECOVER_SOURCE_DIR is set per test
// binary by surecover_test in cmake/SurecoverTargets.cmake).
#pragma once

#include <string>

namespace surecover::testing {

// "maps/maze.yaml" -> "<source dir>/maps/maze.yaml".
inline std::string repo_path(const std::string& relative) {
  return std::string(SURECOVER_SOURCE_DIR) + "/" + relative;
}

}  // namespace surecover::testing
