// Purpose: the figures of a result directory.
#include "render/render_result_dir.h"

#include "io/input_error.h"
#include "render/coverage_chart.h"
#include "render/palette.h"
#include "render/result_set.h"

#include <chrono>

namespace surecover::render {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

RenderReport render_result_dir(const std::filesystem::path& dir, const RenderOptions& options) {
  RenderReport report;
  auto start = std::chrono::steady_clock::now();
  const bool want_paths = options.map.path;
  const ResultSet results = read_result_dir(dir, want_paths);
  report.read_s = seconds_since(start);
  start = std::chrono::steady_clock::now();

  const std::filesystem::path out = dir / "figures";
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) throw io::InputError(out.string() + ": cannot create the figure folder: " + ec.message());
  const ThetaPalette palette(results.thetas());
  const auto write_all = [&](const Figure& figure, const std::string& stem) {
    for (const Format f : options.formats) {
      const std::filesystem::path file = out / (stem + "." + extension(f));
      write_figure(figure, f, options.backend, options.size.dpi, file);
      report.files.push_back(file);
    }
  };
  for (const EnvironmentResult& env : results.environments) {
    if (env.runs.empty()) continue;
    if (options.heat_maps && !results.single_plan)
      write_all(HeatMapFigure::stacked(env, palette, options.map, options.size), "heatmap_" + env.name);
    if (options.run_figures || results.single_plan)
      for (std::size_t i = 0; i < env.runs.size(); ++i)
        write_all(HeatMapFigure::single(env, i, palette, options.map, options.size),
                  "run_" + env.name + "_" + env.runs[i].folder);
  }
  if (options.chart && !results.single_plan) write_all(CoverageChartFigure(results, options.size), "coverage_ratio");
  report.render_s = seconds_since(start);
  return report;
}

}  // namespace surecover::render
