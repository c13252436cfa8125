// Purpose: PNG decoding with libpng's simplified API into 8-bit RGBA, then map_server's
// channel mean and opacity.
#include "io/png_image.h"

#include "io/input_error.h"

#include <png.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace surecover::io {
namespace {

constexpr png_uint_32 kMaxSide = 30000;  // pixels, as for Netpbm images

}  // namespace

RasterImage read_png_image(const std::filesystem::path& path) {
  const std::string origin = path.string();
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    const std::string message = png.message;
    png_image_free(&png);
    throw InputError(origin + ": bad PNG image: " + message);
  }
  if (png.width > kMaxSide || png.height > kMaxSide) {
    png_image_free(&png);
    throw InputError(origin + ": image is " + std::to_string(png.width) + " x " + std::to_string(png.height) +
                     " pixels, more than " + std::to_string(kMaxSide) + " a side");
  }
  // Deflate packs at most about 1032:1, and a pixel takes at least one bit: a header
  // promising more pixels than 8 * 1100 per byte of file is a corrupt or truncated file, not
  // a reason to allocate gigabytes (as with Netpbm, fuzz_raster_image).
  std::error_code ec;
  const std::uintmax_t file_bytes = std::filesystem::file_size(path, ec);
  if (!ec && static_cast<std::uintmax_t>(png.width) * png.height > 8 * 1100 * file_bytes + 65536) {
    png_image_free(&png);
    throw InputError(origin + ": bad PNG image (" + std::to_string(png.width) + " x " + std::to_string(png.height) +
                     " pixels promised by a file of " + std::to_string(file_bytes) + " bytes): truncated or corrupt");
  }
  RasterImage image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.has_alpha = (png.format & PNG_FORMAT_FLAG_ALPHA) != 0;
  png.format = PNG_FORMAT_RGBA;  // gray is replicated, a missing alpha is opaque (255)
  std::vector<png_byte> rgba(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, rgba.data(), 0, nullptr)) {
    const std::string message = png.message;
    png_image_free(&png);
    throw InputError(origin + ": bad PNG image (" + std::to_string(image.width) + " x " +
                     std::to_string(image.height) + " pixels, truncated or corrupt): " + message);
  }
  png_image_free(&png);
  const std::size_t pixels = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  image.colour.resize(pixels);
  if (image.has_alpha) image.alpha.resize(pixels);
  for (std::size_t i = 0; i < pixels; ++i) {
    const png_byte* p = &rgba[4 * i];
    image.colour[i] = static_cast<float>((p[0] + p[1] + p[2]) / 3.0 / 255.0);
    if (image.has_alpha) image.alpha[i] = static_cast<float>(p[3] / 255.0);
  }
  return image;
}

}  // namespace surecover::io
