// Purpose: Netpbm decoding through libnetpbm's PAM interface, with its error exits turned
// into InputError (libnetpbm reports errors by longjmp to a caller-supplied jmp_buf).
#include "io/pnm_image.h"

#include "io/input_error.h"

#include <pam.h>

#include <sys/stat.h>

#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <string>

namespace surecover::io {
namespace {

constexpr int kMaxSide = 30000;  // pixels; larger images are not maps we can plan on

// libnetpbm's error hook and jump buffer are process-wide: one image at a time.
std::mutex netpbm_mutex;
std::string netpbm_problem;  // the last message libnetpbm gave, guarded by netpbm_mutex

extern "C" void keep_problem(const char* message) { netpbm_problem = message ? message : ""; }
extern "C" void drop_message(const char*) {}

struct Decoded {
  int width = 0;
  int height = 0;
  int format = 0;
  bool too_large = false;
  bool truncated = false;  // the header promises more samples than the rest of the file holds
};

bool is_raw(int format) {
  return format == RPBM_FORMAT || format == RPGM_FORMAT || format == RPPM_FORMAT || format == PAM_FORMAT;
}

// True when the file cannot hold the samples its header promises: raw formats need their
// exact byte count, plain ones at least one character per sample. Checked before the
// pixel arrays are allocated: a 29-byte file claiming 20020 x 20020 pixels would otherwise
// take 1.6 GB (fuzz_raster_image found it).
bool cannot_hold(std::FILE* file, const struct pam& pam) {
  const long here = std::ftell(file);
  struct stat st {};
  if (here < 0 || ::fstat(::fileno(file), &st) != 0 || !S_ISREG(st.st_mode)) return false;
  const auto remaining = static_cast<std::uint64_t>(st.st_size > here ? st.st_size - here : 0);
  const auto w = static_cast<std::uint64_t>(pam.width), h = static_cast<std::uint64_t>(pam.height);
  std::uint64_t needed = w * h * pam.depth;  // plain formats: one character per sample at least
  if (pam.format == RPBM_FORMAT) needed = (w + 7) / 8 * h;
  else if (is_raw(pam.format)) needed = w * h * pam.depth * pam.bytes_per_sample;
  return remaining < needed;
}

// Reads the header and every row into `image`. Returns false when libnetpbm reported an
// error (the message is in netpbm_problem). No object with a destructor lives in this
// frame between setjmp and the return: pm_error longjmps back into it from libnetpbm.
bool decode(std::FILE* file, RasterImage& image, Decoded& info) {
  std::jmp_buf jump;
  std::jmp_buf* saved = nullptr;
  tuple* volatile row = nullptr;
  pm_setjmpbufsave(&jump, &saved);
  if (setjmp(jump) != 0) {
    pm_setjmpbuf(saved);
    if (row != nullptr) pnm_freepamrow(row);
    return false;
  }
  // Zeroed: pnm_readpaminit stores the header's comments through pam.comment_p when it is not
  // null, so garbage there makes it write to a random address (ASan found this).
  struct pam pam {};
  // PAM_STRUCT_SIZE(opacity_plane), spelled with offsetof: the macro's null-pointer member
  // access is undefined behaviour (UBSan reports it).
  pnm_readpaminit(file, &pam, static_cast<int>(offsetof(struct pam, opacity_plane) + sizeof(pam.opacity_plane)));
  info.width = pam.width;
  info.height = pam.height;
  info.format = pam.format;
  if (pam.width > kMaxSide || pam.height > kMaxSide) {
    info.too_large = true;
    pm_setjmpbuf(saved);
    return true;
  }
  if (cannot_hold(file, pam)) {
    info.truncated = true;
    pm_setjmpbuf(saved);
    return true;
  }
  const unsigned colour_planes = pam.visual ? pam.color_depth : (pam.depth >= 3 ? 3u : 1u);
  const bool opacity = pam.visual && pam.have_opacity;
  const std::size_t pixels = static_cast<std::size_t>(pam.width) * static_cast<std::size_t>(pam.height);
  try {
    image.colour.assign(pixels, 0.0f);
    if (opacity) image.alpha.assign(pixels, 1.0f);
  } catch (...) {
    pm_setjmpbuf(saved);
    throw;
  }
  image.width = pam.width;
  image.height = pam.height;
  image.has_alpha = opacity;
  row = pnm_allocpamrow(&pam);
  const double maxval = static_cast<double>(pam.maxval);
  for (int r = 0; r < pam.height; ++r) {
    pnm_readpamrow(&pam, row);
    const std::size_t base = static_cast<std::size_t>(r) * static_cast<std::size_t>(pam.width);
    for (int c = 0; c < pam.width; ++c) {
      double sum = 0.0;
      for (unsigned p = 0; p < colour_planes; ++p) sum += static_cast<double>(row[c][p]);
      image.colour[base + c] = static_cast<float>(sum / colour_planes / maxval);
      if (opacity) image.alpha[base + c] = static_cast<float>(row[c][pam.opacity_plane] / maxval);
    }
  }
  pnm_freepamrow(row);
  row = nullptr;
  pm_setjmpbuf(saved);
  return true;
}

}  // namespace

RasterImage read_pnm_image(const std::filesystem::path& path) {
  const std::string origin = path.string();
  std::lock_guard<std::mutex> lock(netpbm_mutex);
  static std::once_flag initialised;
  std::call_once(initialised, [] { pm_init("surecover", 0); });
  pm_setusererrormsgfn(keep_problem);
  pm_setusermessagefn(drop_message);
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) throw InputError(origin + ": cannot open image: " + std::strerror(errno));
  RasterImage image;
  Decoded info;
  netpbm_problem.clear();
  bool ok = false;
  try {
    ok = decode(file, image, info);
  } catch (...) {
    std::fclose(file);
    throw;
  }
  // After the last row only whitespace may follow in plain formats, nothing in raw ones:
  // more data means the header's size does not describe the data.
  bool extra = false;
  if (ok && !info.too_large && !info.truncated) {
    int ch = 0;
    while ((ch = std::fgetc(file)) != EOF) {
      if (is_raw(info.format) || !(ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r' || ch == '\f' || ch == '\v')) {
        extra = true;
        break;
      }
    }
  }
  std::fclose(file);
  if (!ok) {
    std::string problem = netpbm_problem.empty() ? "unreadable image" : netpbm_problem;
    if (info.width > 0 && info.height > 0)
      problem += " (header says " + std::to_string(info.width) + " x " + std::to_string(info.height) +
                 " pixels; the image is truncated or malformed)";
    throw InputError(origin + ": bad Netpbm image: " + problem);
  }
  if (info.truncated)
    throw InputError(origin + ": bad Netpbm image: truncated (header says " + std::to_string(info.width) + " x " +
                     std::to_string(info.height) + " pixels, the file holds fewer)");
  if (info.too_large)
    throw InputError(origin + ": image is " + std::to_string(info.width) + " x " + std::to_string(info.height) +
                     " pixels, more than " + std::to_string(kMaxSide) + " a side");
  if (extra)
    throw InputError(origin + ": wrong dimensions: data continues after the " + std::to_string(info.width) +
                     " x " + std::to_string(info.height) + " pixels the header announces");
  return image;
}

}  // namespace surecover::io
