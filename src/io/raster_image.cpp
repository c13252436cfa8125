// Purpose: choice of the image decoder by the file's signature.
#include "io/raster_image.h"

#include "io/input_error.h"
#include "io/png_image.h"
#include "io/pnm_image.h"

#include <cerrno>
#include <cstring>
#include <fstream>

namespace surecover::io {

RasterImage read_raster_image(const std::filesystem::path& path) {
  const std::string origin = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(origin + ": image file not found");
  if (std::filesystem::is_directory(path, ec)) throw InputError(origin + ": image is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(origin + ": cannot open image: " + std::strerror(errno));
  unsigned char head[8] = {};
  in.read(reinterpret_cast<char*>(head), sizeof head);
  const std::streamsize got = in.gcount();
  if (got == 0) throw InputError(origin + ": image file is empty");
  static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (got == 8 && std::memcmp(head, kPng, 8) == 0) return read_png_image(path);
  if (got >= 2 && head[0] == 'P' && head[1] >= '1' && head[1] <= '7') return read_pnm_image(path);
  throw InputError(origin + ": unknown image format (expected PGM, PPM, PBM or PNG)");
}

}  // namespace surecover::io
