// Purpose: libpng encoder into memory.
#include "render/png_writer.h"

#include <png.h>

#include <csetjmp>
#include <stdexcept>

namespace surecover::render {
namespace {

void append(png_structp png, png_bytep data, png_size_t length) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), length);
}

void flush(png_structp) {}

[[noreturn]] void fail(png_structp png, png_const_charp message) {
  *static_cast<std::string*>(png_get_error_ptr(png)) = message;
  png_longjmp(png, 1);
}

}  // namespace

std::string encode_png(const RasterRows& raster, int level) {
  if (raster.width <= 0 || raster.rows.empty() || (raster.bytes_per_pixel != 3 && raster.bytes_per_pixel != 4))
    throw std::runtime_error("PNG encoder: empty image or unsupported pixel layout");
  std::string out;
  std::string error;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, &fail, nullptr);
  if (png == nullptr) throw std::runtime_error("PNG encoder: cannot create libpng writer");
  png_infop info = png_create_info_struct(png);
  // Nothing with a destructor may be created between setjmp and the libpng calls below.
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("PNG encoder: " + (error.empty() ? std::string("libpng failed") : error));
  }
  png_set_write_fn(png, &out, &append, &flush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(raster.width), static_cast<png_uint_32>(raster.rows.size()), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, level);
  // No row filters: figures are mostly flat colour, which deflate packs well as it is;
  // adaptive filtering would double the time for a larger file.
  png_set_filter(png, 0, PNG_FILTER_NONE);
  png_write_info(png, info);
  if (raster.bytes_per_pixel == 4) png_set_filler(png, 0, PNG_FILLER_AFTER);
  png_write_rows(png, const_cast<png_bytepp>(raster.rows.data()), static_cast<png_uint_32>(raster.rows.size()));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

}  // namespace surecover::render
