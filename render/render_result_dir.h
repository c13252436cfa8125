// Purpose: every figure of a result directory, re-rendered from the saved results into
// DIR/figures/ (render/README.md lists the files). The batch calls this after planning;
// `surecover render` calls it on an existing directory.
#pragma once

#include "render/figure.h"
#include "render/figure_writer.h"
#include "render/heat_map.h"

#include <filesystem>
#include <vector>

namespace surecover::render {

struct RenderOptions {
  std::vector<Format> formats{Format::kPng, Format::kSvg};
  Backend backend = Backend::kCairo;  // for PNG; SVG and PDF always come from Cairo
  FigureSize size;                    // every figure's width (the chart's height is 0.6 x it)
  bool heat_maps = true;              // DIR/figures/heatmap_<env>.<ext>
  bool run_figures = true;            // DIR/figures/run_<env>_theta_<v>.<ext>
  bool chart = true;                  // DIR/figures/coverage_ratio.<ext>
  HeatMapOptions map;                 // markers and overlays of the map figures
  // Figures drawn at once (each file is the same whatever the count). With PNGs from OSMesa
  // one at a time: its contexts were never tried on several threads at once.
  int threads = 1;
};

struct RenderReport {
  std::vector<std::filesystem::path> files;  // written, in order
  double read_s = 0.0;                       // wall seconds reading the results
  double render_s = 0.0;                     // wall seconds drawing, encoding and writing
};

// Reads `dir` (a batch result directory or one plan's folder: read_result_dir) and writes
// its figures into dir/figures/ (created), each file atomically; existing figures of the
// same names are replaced, others are left alone. A plan folder gets its run figure only.
// Throws io::InputError for an unreadable result directory or unwritable figure, and
// std::invalid_argument for options that give no figure (e.g. a width too small).
RenderReport render_result_dir(const std::filesystem::path& dir, const RenderOptions& options);

}  // namespace surecover::render
