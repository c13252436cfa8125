// Purpose: animated GIF encoding with giflib into memory: per frame the rectangle that
// changed since the previous one, quantised to 256 colours by giflib.
#include "render/gif_encoder.h"

#include <gif_lib.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace surecover::render {
namespace {

int write_bytes(GifFileType* gif, const GifByteType* data, int size) {
  static_cast<std::string*>(gif->UserData)->append(reinterpret_cast<const char*>(data), static_cast<std::size_t>(size));
  return size;
}

[[noreturn]] void fail(const char* what, int code) {
  const char* why = GifErrorString(code);
  throw std::runtime_error(std::string("giflib: ") + what + ": " + (why != nullptr ? why : "unknown error"));
}

struct Rect {
  int x = 0, y = 0, width = 0, height = 0;
};

// Bounding box of the pixels that differ between two frames of one size; empty if none.
Rect changed(const RgbImage& before, const RgbImage& after) {
  int x0 = after.width, y0 = after.height, x1 = -1, y1 = -1;
  const std::size_t row_bytes = static_cast<std::size_t>(after.width) * 3;
  for (int y = 0; y < after.height; ++y) {
    const std::uint8_t* a = before.rgb.data() + static_cast<std::size_t>(y) * row_bytes;
    const std::uint8_t* b = after.rgb.data() + static_cast<std::size_t>(y) * row_bytes;
    if (std::equal(a, a + row_bytes, b)) continue;
    y0 = std::min(y0, y), y1 = y;
    for (int x = 0; x < after.width; ++x)
      if (a[3 * x] != b[3 * x] || a[3 * x + 1] != b[3 * x + 1] || a[3 * x + 2] != b[3 * x + 2]) {
        x0 = std::min(x0, x);
        break;
      }
    for (int x = after.width - 1; x >= 0; --x)
      if (a[3 * x] != b[3 * x] || a[3 * x + 1] != b[3 * x + 1] || a[3 * x + 2] != b[3 * x + 2]) {
        x1 = std::max(x1, x);
        break;
      }
  }
  if (y1 < 0) return {};
  return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

}  // namespace

struct GifEncoder::Impl {
  int width = 0, height = 0, fps = 1;
  std::string bytes;
  GifFileType* gif = nullptr;
  RgbImage previous;
  long frames = 0;
  bool finished = false;

  ~Impl() {
    if (gif != nullptr) EGifCloseFile(gif, nullptr);  // only after an error: the file is dropped
  }

  // Hundredths of a second frame i is shown: the frame start times rounded, so the
  // rounding never adds up.
  int delay_of(long i) const {
    const auto start = [&](long k) { return std::lround(100.0 * static_cast<double>(k) / fps); };
    return static_cast<int>(start(i + 1) - start(i));
  }

  void put_control(int delay, int transparent) {
    GraphicsControlBlock gcb{};
    gcb.DisposalMode = DISPOSE_DO_NOT;  // later frames draw over this one
    gcb.UserInputFlag = false;
    gcb.DelayTime = delay;
    gcb.TransparentColor = transparent;
    GifByteType extension[4];
    const std::size_t length = EGifGCBToExtension(&gcb, extension);
    if (EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(length), extension) == GIF_ERROR)
      fail("writing a frame's delay", gif->Error);
  }

  // One image of the rectangle `r` of `frame`, with its own colour table.
  void put_image(const RgbImage& frame, const Rect& r) {
    const std::size_t n = static_cast<std::size_t>(r.width) * static_cast<std::size_t>(r.height);
    std::vector<GifByteType> red(n), green(n), blue(n), indices(n);
    for (int y = 0; y < r.height; ++y)
      for (int x = 0; x < r.width; ++x) {
        const std::uint8_t* px = frame.rgb.data() + (static_cast<std::size_t>(r.y + y) * frame.width + r.x + x) * 3;
        const std::size_t i = static_cast<std::size_t>(y) * r.width + x;
        red[i] = px[0], green[i] = px[1], blue[i] = px[2];
      }
    int colours = 256;
    std::vector<GifColorType> table(256);
    if (GifQuantizeBuffer(static_cast<unsigned>(r.width), static_cast<unsigned>(r.height), &colours, red.data(),
                          green.data(), blue.data(), indices.data(), table.data()) == GIF_ERROR)
      throw std::runtime_error("giflib: cannot quantise a frame to 256 colours");
    const int size = 1 << std::max(1, GifBitSize(colours));  // tables hold a power of two
    ColorMapObject* map = GifMakeMapObject(size, table.data());
    if (map == nullptr) throw std::runtime_error("giflib: out of memory");
    const bool ok = EGifPutImageDesc(gif, r.x, r.y, r.width, r.height, false, map) != GIF_ERROR;
    GifFreeMapObject(map);
    if (!ok) fail("writing a frame", gif->Error);
    for (int y = 0; y < r.height; ++y)
      if (EGifPutLine(gif, indices.data() + static_cast<std::size_t>(y) * r.width, r.width) == GIF_ERROR)
        fail("writing a frame", gif->Error);
  }

  // A frame equal to the previous one: one transparent pixel (GIF has no empty image).
  void put_unchanged() {
    GifColorType table[2] = {{0, 0, 0}, {0, 0, 0}};
    ColorMapObject* map = GifMakeMapObject(2, table);
    if (map == nullptr) throw std::runtime_error("giflib: out of memory");
    const bool ok = EGifPutImageDesc(gif, 0, 0, 1, 1, false, map) != GIF_ERROR;
    GifFreeMapObject(map);
    GifPixelType transparent = 0;
    if (!ok || EGifPutLine(gif, &transparent, 1) == GIF_ERROR) fail("writing a frame", gif->Error);
  }
};

GifEncoder::GifEncoder(int width, int height, int fps) : impl_(std::make_unique<Impl>()) {
  if (width < 1 || height < 1 || width > 65535 || height > 65535)
    throw std::invalid_argument("GIF frames must be 1 .. 65535 pixels a side");
  if (fps < 1 || fps > 50) throw std::invalid_argument("GIF: fps must be 1 .. 50 (frame delays are hundredths of a second)");
  Impl& m = *impl_;
  m.width = width, m.height = height, m.fps = fps;
  int error = 0;
  m.gif = EGifOpen(&m.bytes, &write_bytes, &error);
  if (m.gif == nullptr) fail("cannot start a GIF", error);
  EGifSetGifVersion(m.gif, true);  // GIF89a: delays, transparency, looping
  if (EGifPutScreenDesc(m.gif, width, height, 8, 0, nullptr) == GIF_ERROR) fail("writing the screen", m.gif->Error);
  // NETSCAPE2.0 application extension: loop forever (count 0).
  const GifByteType loop[3] = {1, 0, 0};
  if (EGifPutExtensionLeader(m.gif, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
      EGifPutExtensionBlock(m.gif, 11, "NETSCAPE2.0") == GIF_ERROR || EGifPutExtensionBlock(m.gif, 3, loop) == GIF_ERROR ||
      EGifPutExtensionTrailer(m.gif) == GIF_ERROR)
    fail("writing the loop extension", m.gif->Error);
}

GifEncoder::~GifEncoder() = default;

void GifEncoder::add_frame(const RgbImage& frame) {
  Impl& m = *impl_;
  if (m.finished) throw std::logic_error("GifEncoder: frame after finish()");
  if (frame.width != m.width || frame.height != m.height ||
      frame.rgb.size() != static_cast<std::size_t>(m.width) * static_cast<std::size_t>(m.height) * 3)
    throw std::invalid_argument("GifEncoder: frame of " + std::to_string(frame.width) + " x " +
                                std::to_string(frame.height) + ", expected " + std::to_string(m.width) + " x " +
                                std::to_string(m.height));
  const Rect r = m.frames == 0 ? Rect{0, 0, m.width, m.height} : changed(m.previous, frame);
  const int delay = m.delay_of(m.frames);
  if (r.width == 0) {
    m.put_control(delay, 0);
    m.put_unchanged();
  } else {
    m.put_control(delay, NO_TRANSPARENT_COLOR);
    m.put_image(frame, r);
  }
  m.previous = frame;
  ++m.frames;
}

std::string GifEncoder::finish() {
  Impl& m = *impl_;
  if (m.finished) throw std::logic_error("GifEncoder: finish() twice");
  m.finished = true;
  int error = 0;
  GifFileType* gif = m.gif;
  m.gif = nullptr;
  if (EGifCloseFile(gif, &error) == GIF_ERROR) fail("finishing the GIF", error);  // writes the trailer
  return std::move(m.bytes);
}

}  // namespace surecover::render
