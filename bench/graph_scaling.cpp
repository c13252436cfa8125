// Purpose: graph-construction time against node count (issue 8): for each map given, the
// C-space, the nodes of Table I and the segment graph, timed (median of --repeat runs), one
// CSV line per map: series,nodes,seconds,edges,faces,wall_seconds,map, where seconds is the
// process CPU time (steadier than wall time on a shared machine; equal to it with one
// thread on an idle one). Feed to scaling_plot.
//
// --all-pairs tests every node pair (TargetSearch::kAllPairs) instead of the automatic
// choice (rays on large maps), to measure the pruning in one run; --rays forces rays.
//
// Usage: graph_scaling [--theta DEG] [--threads N] [--repeat K] [--all-pairs | --rays] SERIES=MAP...
#include "io/map_reader.h"
#include "planner/cspace/configuration_space.h"
#include "planner/cspace/ray_shooter.h"
#include "planner/graph/layers.h"
#include "planner/graph/segment_graph.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  using namespace surecover;
  double theta_deg = 1.0;
  int threads = 1, repeat = 3;
  bool all_pairs = false, by_rays = false;
  std::vector<std::string> maps;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--theta" && i + 1 < argc) theta_deg = std::stod(argv[++i]);
    else if (a == "--threads" && i + 1 < argc) threads = std::stoi(argv[++i]);
    else if (a == "--repeat" && i + 1 < argc) repeat = std::max(1, std::stoi(argv[++i]));
    else if (a == "--all-pairs") all_pairs = true;
    else if (a == "--rays") by_rays = true;
    else maps.push_back(a);
  }
  if (maps.empty()) {
    std::cerr << "usage: graph_scaling [--theta DEG] [--threads N] [--repeat K] [--all-pairs | --rays] SERIES=MAP...\n";
    return 2;
  }
  std::cout << "series,nodes,seconds,edges,faces,wall_seconds,map\n";
  for (const std::string& arg : maps) {
    const auto eq = arg.find('=');
    const std::string series = eq == std::string::npos ? "maps" : arg.substr(0, eq);
    const std::string path = eq == std::string::npos ? arg : arg.substr(eq + 1);
    const Environment env = io::read_map(path).environment;
    const ConfigurationSpace cs = ConfigurationSpace::build(env, 0.3);
    const RayShooter rays(cs);
    const std::vector<Node> nodes = place_layers(cs, table_one_layers());
    std::vector<double> seconds, wall;
    std::size_t edges = 0;
    for (int r = 0; r < repeat; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      const std::clock_t c0 = std::clock();
      const SegmentGraph g = SegmentGraph::build(rays, nodes, {theta_deg * std::numbers::pi / 180.0, threads, all_pairs ? TargetSearch::kAllPairs : by_rays ? TargetSearch::kRays : TargetSearch::kAuto});
      seconds.push_back(static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
      wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      edges = g.edges().size();
    }
    std::sort(seconds.begin(), seconds.end());
    std::sort(wall.begin(), wall.end());
    std::printf("%s,%zu,%.6g,%zu,%zu,%.6g,%s\n", series.c_str(), nodes.size(), seconds[seconds.size() / 2], edges,
                cs.faces().size(), wall[wall.size() / 2], path.c_str());
    std::fflush(stdout);
  }
  return 0;
}
