// Purpose: PNG image decoding with libpng (its simplified read API).
#pragma once

#include "io/raster_image.h"

#include <filesystem>

namespace surecover::io {

// Throws InputError "FILE: problem" for malformed or truncated PNG files.
RasterImage read_png_image(const std::filesystem::path& path);

}  // namespace surecover::io
