// Purpose: turns a Figure into a file: picks the backend's canvas for the format, draws,
// encodes and writes atomically.
#pragma once

#include "render/figure.h"

#include <filesystem>
#include <string>
#include <vector>

namespace surecover::render {

enum class Format { kPng, kSvg, kPdf };
// Raster backend for PNG. SVG and PDF always come from Cairo (the vector backend).
enum class Backend { kCairo, kOsmesa };

// "png" -> kPng, ...; "cairo" / "osmesa". Throw std::invalid_argument naming the word and
// the accepted ones.
Format parse_format(const std::string& name);
Backend parse_backend(const std::string& name);
// "png,svg" -> formats in that order, duplicates dropped.
std::vector<Format> parse_formats(const std::string& list);
std::string extension(Format format);  // "png", "svg", "pdf"
std::string name(Backend backend);     // "cairo", "osmesa"

// The encoded file. `dpi` sets the vector page size (width / dpi inches).
std::string render_figure(const Figure& figure, Format format, Backend backend, double dpi);

// render_figure() written to `path` atomically (readers never see half a figure); throws
// io::InputError naming the file when it cannot be written.
void write_figure(const Figure& figure, Format format, Backend backend, double dpi,
                  const std::filesystem::path& path);

}  // namespace surecover::render
