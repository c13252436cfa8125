// Purpose: render test helpers. Also makes every render test run without a display:
// DISPLAY and WAYLAND_DISPLAY are removed before any test starts.
#include "render/render_test_support.h"

#include "support/shared_results.h"

#include <nlohmann/json.hpp>
#include <png.h>

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <stdexcept>

namespace surecover::testing {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

// Runs before main(): the tests must pass with no display, as on a headless machine.
const bool kNoDisplay = [] {
  ::unsetenv("DISPLAY");
  ::unsetenv("WAYLAND_DISPLAY");
  return true;
}();

void write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

std::string square_ring(double a, double b, bool ccw) {
  const std::string lo = std::to_string(a), hi = std::to_string(b);
  const std::string a00 = lo + " " + lo, a10 = hi + " " + lo, a11 = hi + " " + hi, a01 = lo + " " + hi;
  return ccw ? "(" + a00 + ", " + a10 + ", " + a11 + ", " + a01 + ", " + a00 + ")"
             : "(" + a00 + ", " + a01 + ", " + a11 + ", " + a10 + ", " + a00 + ")";
}

std::string quote(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

void write_run(const fs::path& dir, const std::string& env, double theta, double hole, const json& steps) {
  const double area = 9.6 * 9.6 - (10.0 - 2.0 * hole) * (10.0 - 2.0 * hole);
  const json plan = {{"format", "surecover-plan/1"},
                     {"map_name", env},
                     {"environment_wkt", "POLYGON(" + square_ring(0, 10, true) + ", " + square_ring(4, 6, false) + ")"},
                     {"robot_radius", 0.3},
                     {"theta_max_deg", theta},
                     {"start", {0.3, 5.0}},
                     {"steps", steps},
                     {"ccr_area", area},
                     {"free_area", 96.0},
                     {"coverage_ratio", area / 96.0}};
  write(dir / "plan.json", plan.dump(1));
  write(dir / "ccr.wkt",
        "MULTIPOLYGON((" + square_ring(0.2, 9.8, true) + ", " + square_ring(hole, 10.0 - hole, false) + "))\n");
  write(dir / "envelope.wkt", "MULTIPOLYGON((" + square_ring(0.5, 9.5, true) + ", " + square_ring(3.5, 6.5, false) + "))\n");
  const json job = {{"format", "surecover-job/1"}, {"environment", env}, {"theta_max_deg", theta}, {"status", "ok"}};
  write(dir / "job.json", job.dump(1));
}

}  // namespace

Image decode_png(const std::string& bytes) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, bytes.data(), bytes.size()))
    throw std::runtime_error(std::string("not a PNG: ") + image.message);
  image.format = PNG_FORMAT_RGB;
  Image out;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  out.rgb.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, out.rgb.data(), 0, nullptr))
    throw std::runtime_error(std::string("cannot decode PNG: ") + image.message);
  return out;
}

int distance(const Image& image, int x, int y, const render::Colour& colour) {
  const unsigned char* p = image.at(x, y);
  const double c[3] = {colour.r, colour.g, colour.b};
  int worst = 0;
  for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(p[k] - static_cast<int>(std::lround(c[k] * 255.0))));
  return worst;
}

double agreement(const Image& a, const Image& b, int tolerance) {
  if (a.width != b.width || a.height != b.height) return 0.0;
  std::size_t same = 0;
  for (std::size_t i = 0; i < a.rgb.size(); i += 3) {
    int worst = 0;
    for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(a.rgb[i + k] - b.rgb[i + k]));
    same += worst <= tolerance;
  }
  return static_cast<double>(same) / (static_cast<double>(a.width) * a.height);
}

std::size_t count_nearest(const Image& image, double x0, double y0, double x1, double y1,
                          const std::vector<render::Colour>& palette, std::size_t target) {
  std::vector<std::array<int, 3>> colours;
  for (const render::Colour& c : palette)
    colours.push_back({static_cast<int>(std::lround(c.r * 255)), static_cast<int>(std::lround(c.g * 255)),
                       static_cast<int>(std::lround(c.b * 255))});
  const int xa = std::max(0, static_cast<int>(std::ceil(x0))), xb = std::min(image.width, static_cast<int>(std::floor(x1)));
  const int ya = std::max(0, static_cast<int>(std::ceil(y0))), yb = std::min(image.height, static_cast<int>(std::floor(y1)));
  std::size_t count = 0;
  for (int y = ya; y < yb; ++y)
    for (int x = xa; x < xb; ++x) {
      const unsigned char* p = image.at(x, y);
      std::size_t best = 0;
      int best_d = 1 << 30;
      for (std::size_t i = 0; i < colours.size(); ++i) {
        const int dr = p[0] - colours[i][0], dg = p[1] - colours[i][1], db = p[2] - colours[i][2];
        const int d = dr * dr + dg * dg + db * db;
        if (d < best_d) best_d = d, best = i;
      }
      count += best == target;
    }
  return count;
}

double painted_area(const Image& image, double x0, double y0, double x1, double y1, const render::Colour& base,
                    const render::Colour& colour, double tolerance) {
  const double b[3] = {base.r * 255, base.g * 255, base.b * 255};
  const double d[3] = {colour.r * 255 - b[0], colour.g * 255 - b[1], colour.b * 255 - b[2]};
  const double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  const int xa = std::max(0, static_cast<int>(std::ceil(x0))), xb = std::min(image.width, static_cast<int>(std::floor(x1)));
  const int ya = std::max(0, static_cast<int>(std::ceil(y0))), yb = std::min(image.height, static_cast<int>(std::floor(y1)));
  double total = 0.0;
  for (int y = ya; y < yb; ++y)
    for (int x = xa; x < xb; ++x) {
      const unsigned char* p = image.at(x, y);
      const double v[3] = {p[0] - b[0], p[1] - b[1], p[2] - b[2]};
      const double t = std::clamp((v[0] * d[0] + v[1] * d[1] + v[2] * d[2]) / dd, 0.0, 1.0);
      const double r[3] = {v[0] - t * d[0], v[1] - t * d[1], v[2] - t * d[2]};
      // Shares below 0.1 or above 0.9 are the codec's noise on flat colours: a ramp between
      // them keeps the mean share of edge pixels.
      if (r[0] * r[0] + r[1] * r[1] + r[2] * r[2] <= tolerance * tolerance) total += std::clamp((t - 0.1) / 0.8, 0.0, 1.0);
    }
  return total;
}

void write_synthetic_results(const fs::path& dir) {
  const json steps = json::array({
      {{"u_deg", 0.0}, {"from", {{0.3, 5.0}, {0.3, 5.0}}}, {"to", {{9.7, 4.0}, {9.7, 6.0}}}},         // -> (9.7, 5)
      {{"u_deg", 90.0}, {"from", {{9.7, 4.0}, {9.7, 6.0}}}, {"to", {{8.0, 9.7}, {9.0, 9.7}}}},        // -> (8.5, 9.7)
      {{"u_deg", 225.0}, {"from", {{8.0, 9.7}, {9.0, 9.7}}}, {"to", {{0.3, 0.3}, {0.3, 1.3}}}},       // -> (0.3, 0.8)
  });
  write_run(dir / "runs/synthetic/theta_1.0", "synthetic", 1.0, 3.6, steps);
  write_run(dir / "runs/synthetic/theta_2.0", "synthetic", 2.0, 2.5, json::array());
  write_run(dir / "runs/synthetic/theta_3.0", "synthetic", 3.0, 1.5, json::array());
  write(dir / "runs/synthetic/theta_4.0/job.json",
        json{{"format", "surecover-job/1"}, {"environment", "synthetic"}, {"theta_max_deg", 4.0}, {"status", "failed"},
             {"error", "no plan"}}.dump(1));
  write_run(dir / "runs/alpha/theta_2.0", "alpha", 2.0, 1.5, json::array());
  write(dir / "manifest.json",
        json{{"format", "surecover-batch/1"}, {"environments", {{{"name", "synthetic"}}, {{"name", "alpha"}}}}}.dump(1));
}

const fs::path& smoke_results() {
  // In the build tree, shared by the test processes: the first to find it stale replans it
  // (--resume: quick once planned), the others read it as it is (tests/support/shared_results.h).
  static const fs::path dir = [] {
    const fs::path out = SURECOVER_RENDER_TEST_RESULTS;
    const std::string source = SURECOVER_SOURCE_DIR;
    refresh_shared_results(out, {SURECOVER_BINARY, source + "/configs/smoke.yaml", source + "/maps/small"}, [&] {
      const TempDir scratch;
      const Outcome o = run_surecover(
          // No report: no render test reads it, and its step viewers would cost every process.
          {"batch", source + "/configs/smoke.yaml", "--out", out.string(), "--resume", "--quiet", "--no-report"},
          scratch);
      if (o.exit_code != 0) throw std::runtime_error("surecover batch configs/smoke.yaml failed: " + o.err);
    });
    return out;
  }();
  return dir;
}

Outcome run_surecover(const std::vector<std::string>& args, const TempDir& scratch) {
  std::string command = "env -u DISPLAY -u WAYLAND_DISPLAY " + quote(SURECOVER_BINARY);
  // Appended piecewise: GCC 12 warns falsely on " " + string.
  for (const std::string& a : args) {
    command += ' ';
    command += quote(a);
  }
  const fs::path out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  command += " >";
  command += quote(out.string());
  command += " 2>";
  command += quote(err.string());
  const int status = std::system(command.c_str());
  Outcome r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

}  // namespace surecover::testing
