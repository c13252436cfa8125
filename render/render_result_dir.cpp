// Purpose: the figures of a result directory.
#include "render/render_result_dir.h"

#include "io/input_error.h"
#include "render/coverage_chart.h"
#include "render/palette.h"
#include "render/result_set.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <functional>
#include <memory>
#include <thread>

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
  // The figures as jobs, in the order of report.files: each makes one figure (its layout).
  struct Job {
    std::string stem;  // file name without the extension
    std::function<std::unique_ptr<Figure>()> make;
  };
  std::vector<Job> jobs;
  for (const EnvironmentResult& env : results.environments) {
    if (env.runs.empty()) continue;
    if (options.heat_maps && !results.single_plan)
      jobs.push_back({"heatmap_" + env.name, [&] {
                        return std::make_unique<HeatMapFigure>(HeatMapFigure::stacked(env, palette, options.map, options.size));
                      }});
    if (options.run_figures || results.single_plan)
      for (std::size_t i = 0; i < env.runs.size(); ++i)
        jobs.push_back({"run_" + env.name + "_" + env.runs[i].folder, [&, i] {
                          return std::make_unique<HeatMapFigure>(
                              HeatMapFigure::single(env, i, palette, options.map, options.size));
                        }});
  }
  if (options.chart && !results.single_plan)
    jobs.push_back({"coverage_ratio", [&] { return std::make_unique<CoverageChartFigure>(results, options.size); }});
  // Two passes: the figures and their PNGs on `threads` threads, then their SVGs and PDFs
  // one after another in the order of the jobs. Cairo numbers every surface it makes, and
  // an SVG names its own by that number: made in a fixed order, after a fixed count of
  // surfaces, the SVGs are the same bytes whatever the thread count.
  std::vector<std::unique_ptr<Figure>> figures(jobs.size());
  std::vector<std::exception_ptr> errors(jobs.size());
  const auto file_of = [&](std::size_t j, Format f) { return out / (jobs[j].stem + "." + extension(f)); };
  std::atomic<std::size_t> next{0};
  const auto rasters = [&] {
    for (std::size_t j = next++; j < jobs.size(); j = next++) {
      try {
        figures[j] = jobs[j].make();
        for (const Format f : options.formats)
          if (f == Format::kPng) write_figure(*figures[j], f, options.backend, options.size.dpi, file_of(j, f));
      } catch (...) {
        errors[j] = std::current_exception();
      }
    }
  };
  const bool one_context = options.backend == Backend::kOsmesa;  // its contexts were never tried on several threads
  const int threads = one_context ? 1 : std::clamp(options.threads, 1, static_cast<int>(std::max<std::size_t>(1, jobs.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(rasters);
  rasters();
  for (std::thread& t : pool) t.join();
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    if (errors[j]) std::rethrow_exception(errors[j]);  // the first in order, as one at a time would
    for (const Format f : options.formats)
      if (f != Format::kPng) write_figure(*figures[j], f, options.backend, options.size.dpi, file_of(j, f));
    for (const Format f : options.formats) report.files.push_back(file_of(j, f));
    figures[j].reset();
  }
  report.render_s = seconds_since(start);
  return report;
}

}  // namespace surecover::render
