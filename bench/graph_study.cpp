// Purpose: what the adaptive graph's mechanisms and its node budget buy, measured one by
// one (docs/PLANNER.md, "Measurements"). For each map at one error bound it plans with the
// tour router on: the paper graph; the layers plus face segments; plus corner segments;
// plus one, then two rounds of landing segments, then landing segments on arcs too, then a
// third round (the default), each at the default budget; then the default mechanisms at
// node budgets 1, 1.5, 2, 3 and 5 (no minimum of extra nodes). Writes OUT_STEM.csv (one row per plan) and, from the budget rows, two charts
// with our own chart code: coverage ratio against nodes (OUT_STEM_coverage.{svg,png}) and
// planning time against nodes (OUT_STEM_time.{svg,png}).
//
// Usage: graph_study THETA_DEG OUT_STEM MAP[:CELL_SIZE] ...
#include "io/map_reader.h"
#include "planner/plan/planner.h"
#include "render/figure_writer.h"
#include "render/line_chart.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

namespace {

using namespace surecover;

struct Variant {
  std::string name;
  GraphSettings graph;
};

std::vector<Variant> mechanism_variants() {
  std::vector<Variant> v;
  GraphSettings g;
  g.kind = GraphKind::kPaper;
  v.push_back({"paper graph", g});
  g.kind = GraphKind::kAdaptive;
  g.adaptive.corner_segments = false;
  g.adaptive.arc_segments = false;
  g.adaptive.landing_rounds = 0;
  v.push_back({"+ face segments", g});
  g.adaptive.corner_segments = true;
  v.push_back({"+ corner segments", g});
  g.adaptive.landing_rounds = 1;
  v.push_back({"+ landing (1 round)", g});
  g.adaptive.landing_rounds = 2;
  v.push_back({"+ landing (2 rounds)", g});
  g.adaptive.arc_segments = true;
  v.push_back({"+ landing on arcs (2 rounds)", g});
  g.adaptive.landing_rounds = 3;
  v.push_back({"+ a third round (default)", g});
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::cerr << "usage: graph_study THETA_DEG OUT_STEM MAP[:CELL_SIZE] ...\n";
    return 2;
  }
  const double theta_deg = std::stod(argv[1]);
  const std::string stem = argv[2];
  std::ofstream csv(stem + ".csv");
  if (!csv) {
    std::cerr << stem << ".csv: cannot write\n";
    return 1;
  }
  csv << "map,theta_max_deg,variant,node_budget,nodes,edges,coverage_ratio,plan_length,planning_s\n";
  render::LogLogChart coverage{"Coverage against graph size (theta_max " + std::string(argv[1]) + " deg)", "nodes",
                               "coverage ratio", {}};
  render::LogLogChart time{"Planning time against graph size (theta_max " + std::string(argv[1]) + " deg)", "nodes",
                           "planning time (s)", {}};
  for (int i = 3; i < argc; ++i) {
    std::string spec = argv[i];
    io::MapReadOptions read;
    if (const auto colon = spec.rfind(':'); colon != std::string::npos && colon > 1) {
      read.cell_size = std::stod(spec.substr(colon + 1));
      spec = spec.substr(0, colon);
    }
    const io::ImportedMap imported = io::import_map(spec, read);
    const std::string name = std::filesystem::path(spec).stem().string();
    const auto plan = [&](const std::string& variant, const GraphSettings& graph) {
      PlannerOptions o;
      o.theta_max = theta_deg * std::numbers::pi / 180.0;
      o.graph = graph;
      o.start = imported.map.start;
      o.threads = 2;
      const auto t0 = std::chrono::steady_clock::now();
      const PlanResult r = plan_coverage(imported.map.environment, o);
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      char row[512];
      std::snprintf(row, sizeof row, "%s,%g,%s,%g,%zu,%zu,%.6f,%.1f,%.2f\n", name.c_str(), theta_deg, variant.c_str(),
                    graph.kind == GraphKind::kPaper ? 1.0 : graph.adaptive.node_budget, r.nodes, r.edges,
                    r.coverage_ratio, r.plan_length, s);
      csv << row;
      std::cout << row << std::flush;
      return std::pair{r, s};
    };
    for (const Variant& v : mechanism_variants()) plan(v.name, v.graph);
    render::ChartSeries cov{name, {}, false}, sec{name, {}, false};
    for (const double budget : {1.0, 1.5, 2.0, 3.0, 5.0}) {
      GraphSettings g;
      g.adaptive.node_budget = budget;
      g.adaptive.min_extra_nodes = 0;
      const auto [r, s] = plan("budget", g);
      cov.points.emplace_back(static_cast<double>(r.nodes), std::max(r.coverage_ratio, 1e-3));
      sec.points.emplace_back(static_cast<double>(r.nodes), std::max(s, 1e-3));
    }
    coverage.series.push_back(cov);
    time.series.push_back(sec);
  }
  const render::LogLogChartFigure coverage_figure(std::move(coverage), render::FigureSize{1600, 960});
  const render::LogLogChartFigure time_figure(std::move(time), render::FigureSize{1600, 960});
  for (const auto& [figure, suffix] : {std::pair{&coverage_figure, "_coverage"}, std::pair{&time_figure, "_time"}}) {
    render::write_figure(*figure, render::Format::kSvg, render::Backend::kCairo, 200.0, stem + suffix + ".svg");
    render::write_figure(*figure, render::Format::kPng, render::Backend::kCairo, 200.0, stem + suffix + ".png");
  }
  return 0;
}
