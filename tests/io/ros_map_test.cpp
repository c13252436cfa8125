// Purpose: ROS map_server maps: the YAML keys and their errors, PGM (P5, P2) and PNG images
// with map_server's semantics (image rows top-down, origin of the lower-left pixel,
// negate, thresholds, trinary/scale/raw, alpha, unknown = obstacle), image errors
// (missing, truncated, wrong size, unknown format), and every real ROS map of
// maps/real imported and planned.
#include "io/input_error.h"
#include "io/map_reader.h"
#include "io/real_map_checks.h"
#include "io/ros_map.h"
#include "io/temp_dir.h"

#include <gtest/gtest.h>
#include <png.h>

#include <cstring>
#include <functional>
#include <string>
#include <vector>

namespace surecover {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

// A 6 x 4 image, rows top-down: a 3 x 2 block of near-white (free) pixels at the top,
// columns 1-3; a grey (unknown) block below it; black (occupied) elsewhere.
const int kW = 6, kH = 4;
const std::vector<unsigned char> kPixels = {
    0, 254, 254, 254, 0, 0,  //
    0, 254, 254, 254, 0, 0,  //
    0, 205, 205, 205, 0, 0,  //
    0, 0,   0,   0,   0, 0,
};

std::string p5(const std::vector<unsigned char>& pixels, int w = kW, int h = kH) {
  std::string s = "P5\n# a comment\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
  s.append(pixels.begin(), pixels.end());
  return s;
}

std::string p2(const std::vector<unsigned char>& pixels, int w = kW, int h = kH) {
  std::string s = "P2\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) s += std::to_string(pixels[static_cast<std::size_t>(r) * w + c]) + " ";
    s += "\n";
  }
  return s;
}

// Writes an 8-bit PNG (gray, or gray + alpha when `alpha` is given) with libpng.
fs::path write_png(const fs::path& path, const std::vector<unsigned char>& gray,
                   const std::vector<unsigned char>& alpha = {}) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  image.width = kW;
  image.height = kH;
  image.format = alpha.empty() ? PNG_FORMAT_GRAY : PNG_FORMAT_GA;
  std::vector<unsigned char> buffer;
  for (std::size_t i = 0; i < gray.size(); ++i) {
    buffer.push_back(gray[i]);
    if (!alpha.empty()) buffer.push_back(alpha[i]);
  }
  if (!png_image_write_to_file(&image, path.c_str(), 0, buffer.data(), 0, nullptr))
    throw std::runtime_error(std::string("png write failed: ") + image.message);
  return path;
}

std::string yaml(const std::string& image, const std::string& extra = "", const std::string& origin = "[1.0, 2.0, 0.0]") {
  return "image: " + image + "\nresolution: 0.5\norigin: " + origin +
         "\noccupied_thresh: 0.65\nfree_thresh: 0.196\n" + extra;
}

// Exact cells (no simplification), a small robot: the tests see the cells themselves.
io::MapReadOptions exact() {
  io::MapReadOptions o;
  o.grid.simplify = 0.0;
  o.grid.robot_radius = 0.1;
  return o;
}

void expect_box(const Environment& env, double x0, double y0, double x1, double y1) {
  EXPECT_DOUBLE_EQ(env.min_corner().x(), x0);
  EXPECT_DOUBLE_EQ(env.min_corner().y(), y0);
  EXPECT_DOUBLE_EQ(env.max_corner().x(), x1);
  EXPECT_DOUBLE_EQ(env.max_corner().y(), y1);
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "no error";
}

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

TEST(RosMap, TrinaryPgmPlacesTheFreeBlockByOriginAndResolutionRowsTopDown) {
  TempDir dir;
  dir.write("m.pgm", p5(kPixels));
  const io::ImportedMap m = io::import_map(dir.write("m.yaml", yaml("m.pgm")), exact());
  EXPECT_EQ(m.format, io::MapFormat::kRosMap);
  EXPECT_EQ(m.map.name, "m");
  ASSERT_EQ(m.sources.size(), 2u);
  EXPECT_EQ(m.sources[1], dir / "m.pgm");
  // Only the 3 x 2 white block is free (grey is unknown, which counts as obstacle): columns
  // 1-3, image rows 0-1 = grid rows 2-3 from the bottom.
  EXPECT_DOUBLE_EQ(m.map.environment.area(), 6 * 0.25);
  expect_box(m.map.environment, 1.0 + 0.5, 2.0 + 1.0, 1.0 + 2.0, 2.0 + 2.0);
  ASSERT_TRUE(m.grid.has_value());
  EXPECT_EQ(m.grid->width, kW);
  EXPECT_EQ(m.grid->height, kH);
  EXPECT_EQ(m.grid->free_cells, 6u);
}

TEST(RosMap, PlainPgmAndPngGiveTheSameMapAsRawPgm) {
  TempDir dir;
  dir.write("raw.pgm", p5(kPixels));
  dir.write("plain.pgm", p2(kPixels));
  write_png(dir / "gray.png", kPixels);
  const Environment raw = io::read_map(dir.write("raw.yaml", yaml("raw.pgm")), exact()).environment;
  for (const char* image : {"plain.pgm", "gray.png"}) {
    const Environment other = io::read_map(dir.write(std::string(image) + ".yaml", yaml(image)), exact()).environment;
    EXPECT_EQ(other.polygon().outer, raw.polygon().outer) << image;
    EXPECT_DOUBLE_EQ(other.area(), raw.area()) << image;
  }
}

TEST(RosMap, NegateAndThresholdsChangeWhatIsFree) {
  TempDir dir;
  dir.write("m.pgm", p5(kPixels));
  // negate: dark is free. The 6 white and 3 grey pixels are now occupied.
  const Environment negated = io::read_map(dir.write("n.yaml", yaml("m.pgm", "negate: 1\n")), exact()).environment;
  EXPECT_DOUBLE_EQ(negated.area(), (24 - 9) * 0.25);
  const Environment negated_bool = io::read_map(dir.write("nb.yaml", yaml("m.pgm", "negate: true\n")), exact()).environment;
  EXPECT_DOUBLE_EQ(negated_bool.area(), negated.area());
  // free_thresh 0.25: grey 205 (occupancy 0.196) becomes free.
  const std::string loose = "image: m.pgm\nresolution: 0.5\norigin: [1, 2, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.25\n";
  EXPECT_DOUBLE_EQ(io::read_map(dir.write("t.yaml", loose), exact()).environment.area(), 9 * 0.25);
}

TEST(RosMap, RawModeReadsOccupancyPercentages) {
  TempDir dir;
  // Values are occupancy in percent: 0 and 19 free (< 19.6), 20 and 100 occupied, 255 unknown.
  std::vector<unsigned char> px(kW * kH, 100);
  for (int c = 1; c <= 3; ++c) px[c] = px[kW + c] = 0;
  px[kW + 4] = 19;  // joins the block
  px[4] = 20;
  px[5] = 255;
  dir.write("raw.pgm", p5(px));
  const Environment env = io::read_map(dir.write("r.yaml", yaml("raw.pgm", "mode: raw\n")), exact()).environment;
  EXPECT_DOUBLE_EQ(env.area(), 7 * 0.25);
}

TEST(RosMap, AlphaCountsAsMapServerDoes) {
  TempDir dir;
  std::vector<unsigned char> alpha(kW * kH, 255);
  alpha[1] = 0;  // one white pixel of the block fully transparent
  write_png(dir / "ga.png", kPixels, alpha);
  // trinary averages opacity in: the transparent white pixel gives (3 x 254 + 0) / 4 =
  // 190.5, occupancy 0.25: not free; the opaque grey ones give (3 x 205 + 255) / 4 = 217.5,
  // occupancy 0.147: free. 5 white + 3 grey cells.
  EXPECT_DOUBLE_EQ(io::read_map(dir.write("t.yaml", yaml("ga.png")), exact()).environment.area(), 8 * 0.25);
  // scale: a pixel that is not opaque is unknown.
  EXPECT_DOUBLE_EQ(io::read_map(dir.write("s.yaml", yaml("ga.png", "mode: scale\n")), exact()).environment.area(), 5 * 0.25);
  // An opaque alpha channel changes nothing.
  write_png(dir / "opaque.png", kPixels, std::vector<unsigned char>(kW * kH, 255));
  EXPECT_DOUBLE_EQ(io::read_map(dir.write("o.yaml", yaml("opaque.png", "mode: scale\n")), exact()).environment.area(), 6 * 0.25);
}

TEST(RosMap, ImagePathIsRelativeToTheYamlOrAbsoluteAndYawRotates) {
  TempDir dir;
  fs::create_directory(dir / "images");
  dir.write("images/m.pgm", p5(kPixels));
  fs::create_directory(dir / "maps");
  const Environment rel = io::read_map(dir.write("maps/rel.yaml", yaml("../images/m.pgm")), exact()).environment;
  EXPECT_DOUBLE_EQ(rel.area(), 1.5);
  const Environment abs = io::read_map(dir.write("abs.yaml", yaml((dir / "images/m.pgm").string())), exact()).environment;
  EXPECT_EQ(abs.polygon().outer, rel.polygon().outer);
  // yaw 90 degrees about the origin (0, 0): grid x runs along world +y.
  const Environment turned = io::read_map(dir.write("yaw.yaml", yaml("images/m.pgm", "", "[0, 0, 1.5707963267948966]")), exact()).environment;
  EXPECT_NEAR(turned.area(), 1.5, 1e-12);
  EXPECT_NEAR(turned.min_corner().x(), -2.0, 1e-12);  // grid rows 2-3 -> x in [-2, -1]
  EXPECT_NEAR(turned.max_corner().x(), -1.0, 1e-12);
  EXPECT_NEAR(turned.min_corner().y(), 0.5, 1e-12);   // grid columns 1-3 -> y in [0.5, 2]
  EXPECT_NEAR(turned.max_corner().y(), 2.0, 1e-12);
}

TEST(RosMap, OurYamlFormatIsStillReadFromYamlFiles) {
  TempDir dir;
  const io::ImportedMap m = io::import_map(dir.write("ours.yaml", "name: ours\nouter: [[0, 0], [4, 0], [4, 4]]\n"), {});
  EXPECT_EQ(m.format, io::MapFormat::kYamlMap);
  EXPECT_FALSE(m.grid.has_value());
  // parse_yaml_map (text only) cannot load an image: it says what the file is.
  EXPECT_NE(error_of([] { io::parse_yaml_map("image: m.pgm\n", "x.yaml"); }).find("ROS map_server file"), std::string::npos);
}

struct BadRos {
  const char* label;
  std::string yaml_text;     // the map file; its image is "m.pgm"
  std::string image_bytes;   // written to m.pgm unless empty
  bool message_names_image;  // the error is about the image file
  const char* words;
};

class RosMapBadInput : public ::testing::TestWithParam<BadRos> {};

TEST_P(RosMapBadInput, IsRejectedWithOneLineNamingTheFile) {
  const BadRos& c = GetParam();
  TempDir dir;
  if (!c.image_bytes.empty()) dir.write("m.pgm", c.image_bytes);
  const fs::path file = dir.write("map.yaml", c.yaml_text);
  const std::string message = error_of([&] { io::read_map(file, exact()); });
  const fs::path named = c.message_names_image ? dir / "m.pgm" : file;
  EXPECT_TRUE(starts_with(message, named.string() + ":")) << message;
  EXPECT_NE(message.find(c.words), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

const std::vector<unsigned char> kAllBlack(kW * kH, 0);
const std::vector<unsigned char> kOneFree = [] {
  std::vector<unsigned char> v(kW * kH, 0);
  v[kW + 2] = 255;
  return v;
}();

INSTANTIATE_TEST_SUITE_P(
    Cases, RosMapBadInput,
    ::testing::Values(
        BadRos{"missing_image", yaml("m.pgm"), "", true, "image file not found"},
        BadRos{"blank_image", yaml("m.pgm"), " ", true, "unknown image format"},
        BadRos{"truncated_p5", yaml("m.pgm"), p5(kPixels).substr(0, 30), true, "truncated"},
        BadRos{"truncated_p2", yaml("m.pgm"), p2(kPixels).substr(0, 40), true, "truncated"},
        BadRos{"data_after_last_row", yaml("m.pgm"), p5(kPixels) + "extra", true, "wrong dimensions"},
        BadRos{"bad_pgm_header", yaml("m.pgm"), "P5\n6 x\n255\n", true, "bad Netpbm image"},
        BadRos{"unknown_image_format", yaml("m.pgm"), "GIF89a......", true, "unknown image format"},
        BadRos{"truncated_png", yaml("m.pgm"), std::string("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR", 16), true, "bad PNG image"},
        BadRos{"missing_resolution", "image: m.pgm\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.2\n",
               p5(kPixels), false, "resolution: required key"},
        BadRos{"resolution_not_positive", yaml("m.pgm").replace(yaml("m.pgm").find("0.5"), 3, "-1"), p5(kPixels), false,
               "resolution: must be a positive"},
        BadRos{"origin_two_numbers", yaml("m.pgm", "", "[0, 0]"), p5(kPixels), false, "origin: expected [x, y, yaw]"},
        BadRos{"origin_text", yaml("m.pgm", "", "[a, 0, 0]"), p5(kPixels), false, "origin: expected a number"},
        BadRos{"thresholds_swapped", "image: m.pgm\nresolution: 0.5\norigin: [0, 0, 0]\noccupied_thresh: 0.2\nfree_thresh: 0.6\n",
               p5(kPixels), false, "free_thresh: must be smaller than occupied_thresh"},
        BadRos{"bad_mode", yaml("m.pgm", "mode: ternary\n"), p5(kPixels), false, "mode: expected trinary, scale or raw"},
        BadRos{"bad_negate", yaml("m.pgm", "negate: 2\n"), p5(kPixels), false, "negate: expected 0, 1"},
        BadRos{"empty_image_name", "image: ''\nresolution: 0.5\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.2\n",
               p5(kPixels), false, "image: expected the image file's name"},
        BadRos{"no_free_cell", yaml("m.pgm"), p5(kAllBlack), false, "no free cell"},
        BadRos{"free_space_too_small", yaml("m.pgm").replace(yaml("m.pgm").find("0.5"), 3, "0.05"), p5(kOneFree), false, "no free component large enough for the robot"}),
    [](const ::testing::TestParamInfo<BadRos>& param_info) { return std::string(param_info.param.label); });

TEST(RosMap, AnImageAloneIsRefused) {
  TempDir dir;
  const fs::path image = dir.write("m.pgm", p5(kPixels));
  EXPECT_NE(error_of([&] { io::read_map(image); }).find("read the ROS map_server YAML file"), std::string::npos);
}

// ---------------------------------------------------------------------------------------
// Every real ROS map.

TEST(RosRealMaps, TheFolderHoldsTheMaps) {
  EXPECT_GE(testing::real_map_files(".yaml").size(), 3u) << "no ROS maps in " << testing::real_maps_dir();
}

class RosRealMap : public ::testing::TestWithParam<std::string> {};

TEST_P(RosRealMap, ImportsToAValidPolygonAndPlans) {
  const std::string& file = GetParam();
  const io::RosMapMetadata metadata = io::parse_ros_map_yaml(testing::slurp(file), file);
  testing::check_real_map(file, io::read_ros_map(metadata), testing::real_map_options(file));
}

INSTANTIATE_TEST_SUITE_P(Maps, RosRealMap, ::testing::ValuesIn(testing::real_map_files(".yaml")),
                         [](const auto& param_info) { return testing::test_name_of(param_info.param); });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(RosRealMap);

}  // namespace
}  // namespace surecover
