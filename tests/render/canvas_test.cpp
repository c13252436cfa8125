// Purpose: the two backends (render/cairo_canvas.h, render/osmesa_canvas.h) against the
// geometry and against each other: a layer's rasterised area equals its polygon area within
// 1 %, Cairo and OSMesa PNGs of the same figures agree on at least 99.5 % of pixels, and
// both render with no display.
#include "planner/geometry/polygon.h"
#include "render/cairo_canvas.h"
#include "render/coverage_chart.h"
#include "render/figure_writer.h"
#include "render/heat_map.h"
#include "render/map_transform.h"
#include "render/osmesa_canvas.h"
#include "render/palette.h"
#include "render/render_test_support.h"
#include "render/result_set.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>
#include <memory>

namespace surecover::render {
namespace {

using testing::decode_png;
using testing::Image;

std::unique_ptr<Canvas> make_canvas(Backend backend, int width, int height) {
  if (backend == Backend::kOsmesa) return std::make_unique<OsmesaCanvas>(width, height, Font::standard());
  return std::make_unique<CairoCanvas>(CairoTarget::kPng, width, height, Font::standard());
}

// Area covered by black on white, in pixels: each pixel counts by its darkness, so
// anti-aliased edges count by their coverage.
double ink_area(const Image& image) {
  double sum = 0.0;
  for (std::size_t i = 0; i < image.rgb.size(); i += 3) sum += (255.0 - image.rgb[i]) / 255.0;
  return sum;
}

class BackendTest : public ::testing::TestWithParam<Backend> {};

TEST_P(BackendTest, RendersWithNoDisplay) {
  ASSERT_EQ(std::getenv("DISPLAY"), nullptr);
  ASSERT_EQ(std::getenv("WAYLAND_DISPLAY"), nullptr);
  std::unique_ptr<Canvas> canvas = make_canvas(GetParam(), 64, 48);
  canvas->fill_polygon({{{8, 8}, {56, 8}, {56, 40}, {8, 40}}}, Colour::hex(0x0072B2));
  canvas->draw_text({10, 30}, "\u03B8 1.0\u00B0", 12, kInk, TextAlign::kLeft, 0.0);
  const Image image = decode_png(canvas->finish());
  EXPECT_EQ(image.width, 64);
  EXPECT_EQ(image.height, 48);
  EXPECT_LE(testing::distance(image, 50, 12, Colour::hex(0x0072B2)), 1);  // inside, off the text
  EXPECT_LE(testing::distance(image, 2, 2, kBackground), 0);               // outside
}

// Guards the fill rule, the transform and the anti-aliasing of each backend, and the cell
// decomposition of the OSMesa backend (these layers are larger than its cells).
TEST_P(BackendTest, RasterisedLayerAreaMatchesPolygonArea) {
  testing::TempDir scratch;
  testing::write_synthetic_results(scratch.path());
  std::vector<ResultSet> sets = {read_result_dir(testing::smoke_results(), false),
                                 read_result_dir(scratch.path(), false)};
  int checked = 0;
  for (const ResultSet& set : sets) {
    for (const EnvironmentResult& env : set.environments) {
      const MapTransform t(bounding_box(env.environment), {10, 10, 990, 990});
      for (const RunResult& run : env.runs) {
        std::unique_ptr<Canvas> canvas = make_canvas(GetParam(), 1000, 1000);
        canvas->fill_polygon(t.rings(run.ccr), kInk);
        const double expected = area(run.ccr) * t.scale() * t.scale();
        const double measured = ink_area(decode_png(canvas->finish()));
        EXPECT_NEAR(measured / expected, 1.0, 0.01) << env.name << " " << run.folder << ": " << measured
                                                    << " px against " << expected << " px";
        ++checked;
      }
    }
  }
  EXPECT_GE(checked, 11);
}

INSTANTIATE_TEST_SUITE_P(Backends, BackendTest, ::testing::Values(Backend::kCairo, Backend::kOsmesa),
                         [](const ::testing::TestParamInfo<Backend>& param) { return name(param.param); });

// Pixels agree when no channel differs by more than this (of 255): anti-aliased edges differ
// a little (Cairo computes exact coverage, OSMesa takes 4 samples per pixel).
constexpr int kTolerance = 24;

double backend_agreement(const Figure& figure) {
  const Image cairo = decode_png(render_figure(figure, Format::kPng, Backend::kCairo, 200.0));
  const Image osmesa = decode_png(render_figure(figure, Format::kPng, Backend::kOsmesa, 200.0));
  EXPECT_EQ(cairo.width, osmesa.width);
  EXPECT_EQ(cairo.height, osmesa.height);
  return testing::agreement(cairo, osmesa, kTolerance);
}

TEST(BackendAgreement, CairoAndOsmesaPngsOfTheSameFiguresAgreeOn995PercentOfPixels) {
  const ResultSet set = read_result_dir(testing::smoke_results(), false);
  const ThetaPalette palette(set.thetas());
  FigureSize size;
  size.width_px = 1200;
  double worst = 1.0;
  for (const EnvironmentResult& env : set.environments) {
    HeatMapOptions options;
    options.envelope = true;
    const double stacked = backend_agreement(HeatMapFigure::stacked(env, palette, options, size));
    EXPECT_GE(stacked, 0.995) << env.name;
    const double single = backend_agreement(HeatMapFigure::single(env, 0, palette, options, size));
    EXPECT_GE(single, 0.995) << env.name;
    worst = std::min({worst, stacked, single});
    std::cout << "agreement " << env.name << ": heat map " << stacked << ", run " << single << "\n";
  }
  const double chart = backend_agreement(CoverageChartFigure(set, size));
  EXPECT_GE(chart, 0.995);
  std::cout << "agreement chart: " << chart << "; worst " << std::min(worst, chart) << "\n";
}

}  // namespace
}  // namespace surecover::render
