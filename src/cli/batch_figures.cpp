// Purpose: figure settings of a batch -> render options, and drawing them.
#include "cli/batch_figures.h"

namespace surecover::cli {

render::RenderOptions render_options(const batch::FigureSettings& settings) {
  render::RenderOptions options;
  options.formats.clear();
  for (const std::string& f : settings.formats) options.formats.push_back(render::parse_format(f));
  options.backend = render::parse_backend(settings.backend);
  options.size.width_px = settings.width_px;
  options.size.dpi = settings.dpi;
  options.run_figures = settings.run_figures;
  options.map.envelope = settings.envelope;
  options.map.path = settings.path;
  return options;
}

render::RenderReport draw_batch_figures(const std::filesystem::path& dir, const batch::FigureSettings& settings,
                                        int threads) {
  render::RenderOptions options = render_options(settings);
  options.threads = threads;
  return render::render_result_dir(dir, options);
}

}  // namespace surecover::cli
