// Purpose: the render subcommand: options -> render::RenderOptions, then
// render::render_result_dir; one line on stdout, or one error line on stderr.
#include "cli/render_command.h"

#include "cli/exit_codes.h"
#include "io/input_error.h"
#include "render/render_result_dir.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

namespace surecover::cli {
namespace {

struct RenderArgs {
  std::string dir;
  std::string formats = "png,svg";
  std::string backend = "cairo";
  int width = 0;        // 0: not given
  int height = 0;
  double dpi = 0.0;     // 0: not given
  double width_in = 0.0;
  double font_pt = 0.0;
  bool envelope = false;
  bool path = false;
  std::optional<double> overlay_theta;
  bool no_start = false;
  bool no_runs = false;
  int threads = 0;  // 0: one per core
  bool quiet = false;
};

render::RenderOptions to_options(const RenderArgs& args) {
  render::RenderOptions options;
  try {
    options.formats = render::parse_formats(args.formats);
  } catch (const std::invalid_argument& e) {
    throw io::InputError(std::string("--format: ") + e.what());
  }
  try {
    options.backend = render::parse_backend(args.backend);
  } catch (const std::invalid_argument& e) {
    throw io::InputError(std::string("--backend: ") + e.what());
  }
  if (args.dpi < 0.0 || !std::isfinite(args.dpi)) throw io::InputError("--dpi: must be a positive number");
  if (args.width_in > 0.0) {
    if (args.width > 0) throw io::InputError("--width and --width-in: give one of them");
    options.size = render::physical_size(args.width_in, args.dpi > 0.0 ? args.dpi : 300.0,
                                         args.font_pt > 0.0 ? args.font_pt : 8.0);
  } else if (args.width_in < 0.0) {
    throw io::InputError("--width-in: must be a positive number of inches");
  } else {
    if (args.width != 0) options.size.width_px = args.width;
    if (args.dpi > 0.0) options.size.dpi = args.dpi;
    options.size.font_pt = args.font_pt;
  }
  if (options.size.width_px < 200 || options.size.width_px > 16384)
    throw io::InputError("--width: must be 200 .. 16384 pixels, got " + std::to_string(options.size.width_px));
  if (args.height != 0 && (args.height < 200 || args.height > 16384))
    throw io::InputError("--height: must be 200 .. 16384 pixels, got " + std::to_string(args.height));
  if (args.font_pt < 0.0) throw io::InputError("--font-pt: must be a positive number of points");
  options.size.height_px = args.height;
  options.run_figures = !args.no_runs;
  options.map.start_marker = !args.no_start;
  options.map.envelope = args.envelope;
  options.map.path = args.path;
  options.map.overlay_theta = args.overlay_theta;
  if (args.threads < 0) throw io::InputError("--threads: must be 0 (one per core) or more, got " + std::to_string(args.threads));
  options.threads = args.threads > 0 ? args.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return options;
}

int run_render(const RenderArgs& args) {
  try {
    const render::RenderOptions options = to_options(args);
    const render::RenderReport report = render::render_result_dir(args.dir, options);
    if (!args.quiet)
      std::cout << "surecover render: " << report.files.size() << " files (read " << report.read_s << " s, drawn "
                << report.render_s << " s) -> " << (std::filesystem::path(args.dir) / "figures").string() << "\n";
    return kExitOk;
  } catch (const io::InputError& e) {
    std::cerr << "surecover render: error: " << io::one_line(e.what()) << "\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "surecover render: error: " << io::one_line(e.what()) << "\n";
    return kExitBadInput;
  }
}

}  // namespace

void add_render_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", "Draw the figures of saved results into RESULT_DIR/figures/");
  cmd->add_option("dir", args->dir, "Result directory of `surecover batch` (or the folder of one `surecover plan`)")
      ->required();
  cmd->add_option("--format", args->formats, "Comma-separated formats: png, svg, pdf")->capture_default_str();
  cmd->add_option("--backend", args->backend, "PNG backend: cairo or osmesa (SVG and PDF always use Cairo)")
      ->capture_default_str();
  cmd->add_option("--width", args->width, "Figure width in pixels (default 1600)");
  cmd->add_option("--height", args->height, "Figure height in pixels (default: as the map needs)");
  cmd->add_option("--dpi", args->dpi, "Pixels per inch: page size of SVG/PDF (default 200; 300 with --width-in)");
  cmd->add_option("--width-in", args->width_in, "Physical width in inches: width = width-in x dpi, text in points");
  cmd->add_option("--font-pt", args->font_pt, "Text size in points (default: 1/60 of the width; 8 pt with --width-in)");
  cmd->add_flag("--envelope", args->envelope, "Outline the Theorem-2 envelope of the overlay run");
  cmd->add_flag("--path", args->path, "Draw the nominal path of the overlay run");
  cmd->add_option("--overlay-theta", args->overlay_theta,
                  "Run whose start, envelope and path the heat maps show, degrees (default, or when an "
                  "environment lacks it: its smallest)");
  cmd->add_flag("--no-start", args->no_start, "Leave out the start marker");
  cmd->add_flag("--no-runs", args->no_runs, "Only the heat maps and the chart, no per-run figures");
  cmd->add_option("--threads", args->threads,
                  "Figures drawn at once (default 0: one per core; PNGs from OSMesa one at a time); the files do not "
                  "depend on it");
  cmd->add_flag("--quiet", args->quiet, "Print nothing on success");
  cmd->callback([args, &exit_code] { exit_code = run_render(*args); });
}

}  // namespace surecover::cli
