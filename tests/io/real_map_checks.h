// Purpose: test helper: what every real map of maps/real must pass after import:
// a valid polygon, its area never more than the chosen component's free cells and within 3 % of
// their reachable part,
// no obstacle cell's centre inside, and a plan at theta_max 1 degree that the independent
// simulator confirms. Prints the figures (areas, vertices, plan) for the record.
#pragma once

#include "io/grid_art.h"
#include "io/map_reader.h"
#include "io/occupancy_grid.h"
#include "planner/geometry/boost_geometry.h"
#include "support/claimed_plan.h"

#include <boost/geometry/algorithms/is_valid.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

namespace surecover::testing {

// The real public maps copied into the repository (maps/real/SOURCES.md).
inline std::filesystem::path real_maps_dir() {
  return std::filesystem::path(SURECOVER_SOURCE_DIR) / "maps" / "real";
}

// Every file under real_maps_dir() with this extension, sorted (empty if the folder is missing).
inline std::vector<std::string> real_map_files(const std::string& extension) {
  std::vector<std::string> files;
  std::error_code ec;
  if (!std::filesystem::is_directory(real_maps_dir(), ec)) return files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(real_maps_dir()))
    if (e.is_regular_file() && e.path().extension() == extension) files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

// Test-name friendly stem: letters and digits only.
inline std::string test_name_of(const std::string& file) {
  std::string name = std::filesystem::path(file).stem().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

// The options a map is imported and planned with. The robot is the default 0.3 m disk,
// except in the TurtleBot3 sandbox, built for TurtleBot3 (a Burger is 0.105 m in radius):
// with 0.3 m its gaps between pillars leave the planner no step at 1 degree. Moving AI
// cells are sized as configs/real-maps.yaml and configs/held-out.yaml size them, so that
// gaps are wider than the robot's 0.6 m: 0.5 m for 4-cell corridors, 0.65 m where one cell
// must let the robot through (the doors of room-32-32-4, the warehouse's gap between shelf
// halves, the random maps' gaps), 0.25 m for the 84-cell cave lak307d.
inline io::MapReadOptions real_map_options(const std::string& file) {
  io::MapReadOptions o;
  const std::string stem = std::filesystem::path(file).stem().string();
  if (stem == "tb3_sandbox") o.grid.robot_radius = 0.1;
  if (std::filesystem::path(file).extension() == ".map") {
    const auto named = [&](const char* part) { return stem.find(part) != std::string::npos; };
    o.cell_size = named("room-32-32-4") || named("warehouse") || named("random-") ? 0.65 : named("lak307d") ? 0.25 : 0.5;
  }
  return o;
}

inline void check_real_map(const std::string& file, const io::OccupancyGrid& grid, const io::MapReadOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const io::ImportedMap imported = io::import_map(file, options);
  const double import_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(imported.grid.has_value());
  const Environment& env = imported.map.environment;
  const io::GridImportReport& g = *imported.grid;

  std::string reason;
  EXPECT_TRUE(boost::geometry::is_valid(bgx::to_boost(env.polygon()), reason)) << reason;
  EXPECT_LE(env.area(), g.free_area * (1 + 1e-12)) << "simplification added area";
  // Free space no position of the robot reaches is cut on purpose (reachable_region); of the
  // rest, straightening and simplification may give up at most 3 %.
  EXPECT_LE(g.unreachable_area, g.free_area - env.area() + 1e-9);
  EXPECT_GE(env.area(), 0.97 * (g.free_area - g.unreachable_area)) << "more than 3 % of the reachable free area lost";
  EXPECT_EQ(obstacle_centres_inside(grid, env.polygon()), 0u);

  PlannerOptions po;
  po.robot_radius = options.grid.robot_radius;
  po.theta_max = 1.0 * std::numbers::pi / 180.0;
  po.threads = 2;
  const auto t1 = std::chrono::steady_clock::now();
  const PlanResult result = plan_coverage(env, po);
  const double plan_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  ASSERT_FALSE(result.steps.empty()) << file;
  sim::ValidationOptions v;
  v.random_trials = 2;
  v.region_points = 200;
  const sim::ValidationReport report = sim::validate_plan(claimed_plan(env, po, result), v);
  EXPECT_EQ(report.violation_count, 0) << file << ": worst position error " << report.worst_position_error
                                       << " m, worst coverage gap " << report.worst_coverage_gap << " m";
  EXPECT_GT(report.points_checked, 0);
  std::cout << "[real map] " << std::filesystem::path(file).filename().string() << ": " << g.width << "x" << g.height
            << " cells of " << g.cell_size << " m, free cells of the component " << g.chosen_cells << " = "
            << g.free_area << " m^2, polygon " << env.area() << " m^2 ("
            << 100.0 * (env.area() - g.free_area) / g.free_area << " %), vertices " << g.vertices_traced << " -> "
            << g.vertices << ", holes " << g.holes_traced << " -> " << g.holes << ", import " << import_s
            << " s; plan (rho " << po.robot_radius << " m, 1 deg): " << result.steps.size() << " steps, coverage "
            << result.coverage_ratio << ", " << plan_s << " s\n";
}

}  // namespace surecover::testing
