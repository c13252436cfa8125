// Purpose: helpers of the render tests: PNG decoding (libpng), pixel comparison, a
// hand-made result directory with known geometry, real results of configs/smoke.yaml
// planned once per test binary, and running build/surecover.
#pragma once

#include "io/temp_dir.h"
#include "render/colour.h"
#include "render/figure_writer.h"

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace surecover::testing {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<unsigned char> rgb;  // rows top first, 3 bytes per pixel

  // Channels of pixel (x, y).
  const unsigned char* at(int x, int y) const { return &rgb[(static_cast<std::size_t>(y) * width + x) * 3]; }
};

// Decodes PNG bytes to 8-bit RGB (throws std::runtime_error on a bad PNG).
Image decode_png(const std::string& bytes);

// Largest channel difference between pixel (x, y) and `colour` (0..255).
int distance(const Image& image, int x, int y, const render::Colour& colour);

// Fraction of pixels of two equally sized images whose channels differ by at most `tolerance`.
double agreement(const Image& a, const Image& b, int tolerance);

// Pixels inside the rectangle [x0, x1) x [y0, y1) (pixel units, clipped to the image) whose
// nearest colour among `palette` (Euclidean in RGB) is palette[target]: how much of a
// picture a colour covers, anti-aliased and lossy-coded edges counted by their nearest.
std::size_t count_nearest(const Image& image, double x0, double y0, double x1, double y1,
                          const std::vector<render::Colour>& palette, std::size_t target);

// Pixel area of `colour` painted over `base` inside the rectangle: each pixel on the line
// from base to colour (within `tolerance` of it, 0..255 units) counts by its share of
// `colour` (a share under 0.1 counts as none, over 0.9 as all: codec noise on flat
// colours), so anti-aliased edges count by how much of them is covered, and pixels of
// other colours (walls, text, their edges) not at all.
double painted_area(const Image& image, double x0, double y0, double x1, double y1, const render::Colour& base,
                    const render::Colour& colour, double tolerance);

// The synthetic result directory: one environment "synthetic" (W = 10 x 10 m square with a
// 2 x 2 m hole in the middle) with three runs whose CCRs are nested square annuli, plus a
// failed run; a second environment "alpha" listed after it in the manifest (one run, theta
// 2, with the CCR of theta 3 below). Geometry:
//   W: [0, 10]^2 minus [4, 6]^2
//   theta 1: [0.2, 9.8]^2 minus [3.6, 6.4]^2   (84.32 m^2)
//   theta 2: [0.2, 9.8]^2 minus [2.5, 7.5]^2   (67.16 m^2)
//   theta 3: [0.2, 9.8]^2 minus [1.5, 8.5]^2   (43.16 m^2)
//   theta 4: failed
//   envelope of every run: [0.5, 9.5]^2 minus [3.5, 6.5]^2
// The theta-1 run has three steps whose landing segments have known midpoints.
void write_synthetic_results(const std::filesystem::path& dir);

// Result directory of `surecover batch configs/smoke.yaml` in the build tree, brought up to
// date on first use in each test process.
const std::filesystem::path& smoke_results();

struct Outcome {
  int exit_code = -1;
  std::string out;
  std::string err;
};
// Runs build/surecover with `args` and no DISPLAY in its environment.
Outcome run_surecover(const std::vector<std::string>& args, const TempDir& scratch);

}  // namespace surecover::testing

namespace surecover::render {

// Test names and failure messages show a backend by name ("cairo", "osmesa").
inline void PrintTo(Backend backend, std::ostream* os) { *os << name(backend); }

}  // namespace surecover::render
