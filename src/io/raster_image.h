// Purpose: a decoded raster image as map_server reads it (per pixel the mean of its colour
// channels and its opacity), and the reader that picks the decoder by the file's signature.
#pragma once

#include <filesystem>
#include <vector>

namespace surecover::io {

// Rows run top-down, as in the file. Samples are scaled to [0, 1] by the image's maxval.
struct RasterImage {
  int width = 0;
  int height = 0;
  bool has_alpha = false;     // the file has an alpha channel (or a PNG transparency chunk)
  std::vector<float> colour;  // width * height: mean of the colour channels, 0 black, 1 white
  std::vector<float> alpha;   // width * height when has_alpha: opacity, 0 transparent, 1 opaque
};

// Netpbm (PBM, PGM, PPM: P1-P6, and PAM) or PNG, chosen by the file's first bytes. Throws
// InputError "FILE: problem" for a missing or unreadable file, an unknown image format,
// a malformed or truncated image, and sizes beyond what a map needs (> 30000 pixels a side).
RasterImage read_raster_image(const std::filesystem::path& path);

}  // namespace surecover::io
