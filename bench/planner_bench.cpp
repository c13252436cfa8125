// Purpose: Google Benchmark of the planner's kernels and of whole plans (issue 8): ray
// shooting, the safe-action test, edge construction per node pair, Theorem-1 regions, region
// union, and plan_coverage per map. Maps are read from maps/ (SURECOVER_MAPS_DIR); the
// default set is the small and paper maps at 1 degree, so a run takes a minute or two.
// Figures: docs/PERFORMANCE.md.
#include "io/map_reader.h"
#include "planner/coverage/certainly_covered.h"
#include "planner/coverage/region_union.h"
#include "planner/cspace/configuration_space.h"
#include "planner/cspace/ray_shooter.h"
#include "planner/graph/layers.h"
#include "planner/graph/segment_graph.h"
#include "planner/motion/safe_action.h"
#include "planner/plan/planner.h"

#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <numbers>
#include <string>

namespace {

using namespace surecover;

constexpr double kRho = 0.3;                                // metres
constexpr double kTheta = std::numbers::pi / 180.0;         // 1 degree

// A map's C-space, ray shooter, nodes and graph at 1 degree, built once per process.
struct Fixture {
  Environment environment;
  std::unique_ptr<ConfigurationSpace> cspace;
  std::unique_ptr<RayShooter> rays;
  std::vector<Node> nodes;
  std::unique_ptr<SegmentGraph> graph;
  std::vector<MultiPolygon> regions;  // Theorem-1 polygons of the first edges (<= 4000)
};

const Fixture& fixture(const std::string& map) {
  static std::map<std::string, std::unique_ptr<Fixture>> cache;
  auto& slot = cache[map];
  if (!slot) {
    slot = std::make_unique<Fixture>();
    slot->environment = io::read_map(std::string(SURECOVER_MAPS_DIR) + "/" + map + ".yaml").environment;
    slot->cspace = std::make_unique<ConfigurationSpace>(ConfigurationSpace::build(slot->environment, kRho));
    slot->rays = std::make_unique<RayShooter>(*slot->cspace);
    slot->nodes = place_layers(*slot->cspace, table_one_layers());
    slot->graph = std::make_unique<SegmentGraph>(SegmentGraph::build(*slot->rays, slot->nodes, {kTheta, 1}));
    const auto& edges = slot->graph->edges();
    const std::size_t step = std::max<std::size_t>(1, edges.size() / 4000);
    for (std::size_t e = 0; e < edges.size(); e += step) {
      const Node& from = slot->graph->nodes()[static_cast<std::size_t>(edges[e].source)];
      slot->regions.push_back(certainly_covered(from.p, from.q, edges[e].p, edges[e].q, kRho, 64));
    }
  }
  return *slot;
}

// One ray per node: from its middle, along the inward normal turned by a fixed pattern.
void BM_ShootRay(benchmark::State& state, const std::string& map) {
  const Fixture& f = fixture(map);
  std::size_t i = 0;
  for (auto _ : state) {
    const Node& n = f.nodes[i++ % f.nodes.size()];
    const Vec2 inward = f.cspace->faces()[static_cast<std::size_t>(n.face)].inward_normal();
    const double angle = angle_of(inward) + 0.7 * std::sin(static_cast<double>(i));
    benchmark::DoNotOptimize(f.rays->shoot(0.5 * (n.p + n.q), angle));
  }
  state.SetItemsProcessed(state.iterations());
}

// next_possible_states for the graph's edges (all safe): two rays and the clear-quad test.
void BM_SafeAction(benchmark::State& state, const std::string& map) {
  const Fixture& f = fixture(map);
  const auto& edges = f.graph->edges();
  std::size_t i = 0;
  for (auto _ : state) {
    const Edge& e = edges[(i++ * 7919) % edges.size()];
    const StateSegment from = f.graph->state_of(e.source, *f.cspace);
    benchmark::DoNotOptimize(next_possible_states(*f.rays, from, e.u, kTheta));
  }
  state.SetItemsProcessed(state.iterations());
}

// All edges out of one node (edges_from): items are node pairs (node x all nodes).
void BM_EdgesFromNode(benchmark::State& state, const std::string& map) {
  const Fixture& f = fixture(map);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto v = static_cast<int>((i++ * 131) % f.nodes.size());
    benchmark::DoNotOptimize(f.graph->edges_from(*f.rays, f.graph->state_of(v, *f.cspace), v, kTheta));
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(f.nodes.size()));
}

// The whole graph (state.range(0) threads).
void BM_BuildGraph(benchmark::State& state, const std::string& map) {
  const Fixture& f = fixture(map);
  const int threads = static_cast<int>(state.range(0));
  std::size_t edges = 0;
  for (auto _ : state) {
    const SegmentGraph g = SegmentGraph::build(*f.rays, f.nodes, {kTheta, threads});
    edges = g.edges().size();
  }
  state.counters["nodes"] = static_cast<double>(f.nodes.size());
  state.counters["edges"] = static_cast<double>(edges);
}

// Theorem-1 region (intersection of the four inscribed corner stadia) of graph edges.
void BM_CertainlyCovered(benchmark::State& state, const std::string& map) {
  const Fixture& f = fixture(map);
  const auto& edges = f.graph->edges();
  std::size_t i = 0;
  for (auto _ : state) {
    const Edge& e = edges[(i++ * 7919) % edges.size()];
    const Node& from = f.graph->nodes()[static_cast<std::size_t>(e.source)];
    benchmark::DoNotOptimize(certainly_covered(from.p, from.q, e.p, e.q, kRho, 64));
  }
  state.SetItemsProcessed(state.iterations());
}

// Union of up to 4000 Theorem-1 polygons: the Clipper merge tree (state.range(0) threads).
void BM_UnionTree(benchmark::State& state, const std::string& map) {
  const Fixture& f = fixture(map);
  for (auto _ : state) benchmark::DoNotOptimize(union_all(f.regions, static_cast<int>(state.range(0))));
  state.counters["regions"] = static_cast<double>(f.regions.size());
}

// The same polygons accumulated one by one (the paper's literal union).
void BM_UnionAccumulated(benchmark::State& state, const std::string& map) {
  const Fixture& f = fixture(map);
  for (auto _ : state) benchmark::DoNotOptimize(union_accumulated(f.regions));
  state.counters["regions"] = static_cast<double>(f.regions.size());
}

// plan_coverage end to end; the per-phase seconds of the last run as counters.
void BM_Plan(benchmark::State& state, const std::string& map, bool reference) {
  const Environment env = io::read_map(std::string(SURECOVER_MAPS_DIR) + "/" + map + ".yaml").environment;
  PlannerOptions options;
  options.theta_max = kTheta;
  options.reference = reference;
  options.threads = static_cast<int>(state.range(0));
  PlanResult result;
  for (auto _ : state) result = plan_coverage(env, options);
  for (const auto& [phase, seconds] : result.timings_s) state.counters[phase + "_s"] = seconds;
  state.counters["coverage"] = result.coverage_ratio;
  state.counters["edges"] = static_cast<double>(result.edges);
}

void register_all() {
  const auto ms = benchmark::kMillisecond;
  for (const std::string map : {"small/l_shape", "maze"}) {
    benchmark::RegisterBenchmark(("ShootRay/" + map).c_str(), BM_ShootRay, map);
    benchmark::RegisterBenchmark(("SafeAction/" + map).c_str(), BM_SafeAction, map);
    benchmark::RegisterBenchmark(("EdgesFromNode/" + map).c_str(), BM_EdgesFromNode, map);
    benchmark::RegisterBenchmark(("BuildGraph/" + map).c_str(), BM_BuildGraph, map)
        ->Arg(1)->Arg(2)->Unit(ms)->UseRealTime();
    benchmark::RegisterBenchmark(("CertainlyCovered/" + map).c_str(), BM_CertainlyCovered, map);
    benchmark::RegisterBenchmark(("UnionTree/" + map).c_str(), BM_UnionTree, map)
        ->Arg(1)->Arg(2)->Unit(ms)->UseRealTime();
  }
  benchmark::RegisterBenchmark("UnionAccumulated/small/l_shape", BM_UnionAccumulated, "small/l_shape")
      ->Unit(ms)->Iterations(1);
  for (const std::string map : {"small/l_shape", "simple", "open", "cave", "maze"})
    benchmark::RegisterBenchmark(("Plan/" + map).c_str(), BM_Plan, map, false)
        ->Arg(1)->Arg(2)->Unit(ms)->UseRealTime()->Iterations(1);
  benchmark::RegisterBenchmark("PlanReference/maze", BM_Plan, "maze", true)
      ->Arg(1)->Arg(2)->Unit(ms)->UseRealTime()->Iterations(1);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  register_all();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
