// Purpose: Netpbm image decoding (PBM, PGM, PPM, PAM; plain and raw) with libnetpbm.
#pragma once

#include "io/raster_image.h"

#include <filesystem>

namespace surecover::io {

// Throws InputError "FILE: problem" for malformed or truncated images and for raw images
// with data after the last row (the header's size does not match the data).
RasterImage read_pnm_image(const std::filesystem::path& path);

}  // namespace surecover::io
