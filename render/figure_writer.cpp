// Purpose: backend selection and figure files.
#include "render/figure_writer.h"

#include "io/atomic_file.h"
#include "render/cairo_canvas.h"
#include "render/font.h"
#include "render/osmesa_canvas.h"

#include <algorithm>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace surecover::render {

Format parse_format(const std::string& name) {
  if (name == "png") return Format::kPng;
  if (name == "svg") return Format::kSvg;
  if (name == "pdf") return Format::kPdf;
  throw std::invalid_argument("unknown figure format '" + name + "' (expected png, svg or pdf)");
}

Backend parse_backend(const std::string& name) {
  if (name == "cairo") return Backend::kCairo;
  if (name == "osmesa") return Backend::kOsmesa;
  throw std::invalid_argument("unknown render backend '" + name + "' (expected cairo or osmesa)");
}

std::vector<Format> parse_formats(const std::string& list) {
  std::vector<Format> formats;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    const Format f = parse_format(item);
    if (std::find(formats.begin(), formats.end(), f) == formats.end()) formats.push_back(f);
  }
  if (formats.empty()) throw std::invalid_argument("no figure format given (expected png, svg or pdf)");
  return formats;
}

std::string extension(Format format) {
  switch (format) {
    case Format::kPng: return "png";
    case Format::kSvg: return "svg";
    case Format::kPdf: return "pdf";
  }
  return "";
}

std::string name(Backend backend) { return backend == Backend::kCairo ? "cairo" : "osmesa"; }

std::string render_figure(const Figure& figure, Format format, Backend backend, double dpi) {
  const Font& font = Font::standard();
  std::unique_ptr<Canvas> canvas;
  if (format == Format::kPng && backend == Backend::kOsmesa) {
    canvas = std::make_unique<OsmesaCanvas>(figure.width(), figure.height(), font);
  } else {
    const CairoTarget target = format == Format::kPng   ? CairoTarget::kPng
                               : format == Format::kSvg ? CairoTarget::kSvg
                                                        : CairoTarget::kPdf;
    canvas = std::make_unique<CairoCanvas>(target, figure.width(), figure.height(), font, 72.0 / dpi);
  }
  figure.draw(*canvas);
  return canvas->finish();
}

void write_figure(const Figure& figure, Format format, Backend backend, double dpi,
                  const std::filesystem::path& path) {
  io::write_file_atomically(path, render_figure(figure, format, backend, dpi));
}

}  // namespace surecover::render
