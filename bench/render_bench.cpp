// Purpose: Google Benchmark of the figures: a 4000 x 4000 stacked heat map of the largest
// map (open, nine theta_max layers) per backend, drawn only and drawn + PNG-encoded, and
// reading its result directory. Results come from `surecover batch bench/render_bench.yaml`
// (run once into the build tree if missing) or from $SURECOVER_RENDER_BENCH_RESULTS.
#include "render/cairo_canvas.h"
#include "render/font.h"
#include "render/heat_map.h"
#include "render/osmesa_canvas.h"
#include "render/result_set.h"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

namespace {

namespace fs = std::filesystem;
using namespace surecover::render;

constexpr int kSide = 4000;  // pixels

fs::path results_dir() {
  if (const char* dir = std::getenv("SURECOVER_RENDER_BENCH_RESULTS")) return dir;
  const fs::path dir = SURECOVER_BENCH_RESULTS;
  if (!fs::exists(dir / "summary.csv")) {
    std::cerr << "render_bench: planning the benchmark's results into " << dir << " (once)\n";
    const std::string command = std::string("'") + SURECOVER_BINARY + "' batch '" + SURECOVER_BENCH_CONFIG +
                                "' --out '" + dir.string() + "' --resume --quiet";
    if (std::system(command.c_str()) != 0) throw std::runtime_error("render_bench: " + command + " failed");
  }
  return dir;
}

const ResultSet& results() {
  static const ResultSet set = read_result_dir(results_dir(), false);
  return set;
}

// The stacked heat map of the environment with the largest map area.
const HeatMapFigure& heat_map() {
  static const HeatMapFigure figure = [] {
    const ResultSet& set = results();
    const EnvironmentResult* largest = &set.environments.front();
    for (const EnvironmentResult& e : set.environments)
      if (surecover::area(e.environment) > surecover::area(largest->environment)) largest = &e;
    FigureSize size;
    size.width_px = kSide;
    size.height_px = kSide;
    return HeatMapFigure::stacked(*largest, ThetaPalette(set.thetas()), HeatMapOptions{}, size);
  }();
  return figure;
}

void set_counters(benchmark::State& state) {
  std::size_t vertices = 0;
  for (const EnvironmentResult& e : results().environments)
    for (const RunResult& r : e.runs)
      for (const surecover::Polygon& p : r.ccr) {
        vertices += p.outer.size();
        for (const auto& h : p.holes) vertices += h.size();
      }
  state.counters["layers"] = static_cast<double>(heat_map().layer_colours().size());
  state.counters["ccr_vertices"] = static_cast<double>(vertices);
  state.counters["Mpixels"] = heat_map().width() * static_cast<double>(heat_map().height()) / 1e6;
}

void BM_ReadResults(benchmark::State& state) {
  const fs::path dir = results_dir();
  for (auto _ : state) benchmark::DoNotOptimize(read_result_dir(dir, false));
}
BENCHMARK(BM_ReadResults)->Unit(benchmark::kMillisecond)->Iterations(3);

// encode = 0: draw and wait for the raster; 1: draw and encode the PNG file's bytes.
void BM_HeatMap4000_Cairo(benchmark::State& state) {
  const HeatMapFigure& figure = heat_map();
  std::size_t bytes = 0;
  for (auto _ : state) {
    CairoCanvas canvas(CairoTarget::kPng, figure.width(), figure.height(), Font::standard());
    figure.draw(canvas);
    if (state.range(0) == 1) bytes = canvas.finish().size();
    else canvas.flush();
  }
  set_counters(state);
  if (bytes > 0) state.counters["png_MB"] = bytes / 1e6;
}
BENCHMARK(BM_HeatMap4000_Cairo)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_HeatMap4000_OSMesa(benchmark::State& state) {
  const HeatMapFigure& figure = heat_map();
  std::size_t bytes = 0;
  for (auto _ : state) {
    OsmesaCanvas canvas(figure.width(), figure.height(), Font::standard());
    figure.draw(canvas);
    if (state.range(0) == 1) bytes = canvas.finish().size();
    else benchmark::DoNotOptimize(canvas.pixels());
  }
  set_counters(state);
  if (bytes > 0) state.counters["png_MB"] = bytes / 1e6;
}
BENCHMARK(BM_HeatMap4000_OSMesa)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace

BENCHMARK_MAIN();
