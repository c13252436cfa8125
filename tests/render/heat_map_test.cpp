// Purpose: the figure composers (render/heat_map.h, render/coverage_chart.h) on the
// synthetic results of known geometry: colours at known points of the decoded PNGs of both
// backends, the SVG's structure (well-formed XML, one filled path per layer) and a PDF that
// pdfinfo opens.
#include "render/coverage_chart.h"
#include "render/figure_writer.h"
#include "render/heat_map.h"
#include "render/palette.h"
#include "render/render_test_support.h"
#include "render/result_set.h"

#include <gtest/gtest.h>
#include <libxml/parser.h>
#include <libxml/tree.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

namespace surecover::render {
namespace {

using testing::decode_png;
using testing::distance;
using testing::Image;

class Synthetic : public ::testing::Test {
 protected:
  void SetUp() override {
    testing::write_synthetic_results(scratch_.path());
    results_ = read_result_dir(scratch_.path(), true);
    palette_ = std::make_unique<ThetaPalette>(results_.thetas());
    size_.width_px = 1600;
  }
  const EnvironmentResult& synthetic() const { return results_.environments.at(0); }

  testing::TempDir scratch_;
  ResultSet results_;
  std::unique_ptr<ThetaPalette> palette_;
  FigureSize size_;
};

class SyntheticPng : public Synthetic, public ::testing::WithParamInterface<Backend> {
 protected:
  Image png(const Figure& figure) const { return decode_png(render_figure(figure, Format::kPng, GetParam(), 200.0)); }
  // Distance between the colour at map point (x, y) and `colour`.
  static int at(const Image& image, const HeatMapFigure& f, double x, double y, const Colour& colour) {
    const Point p = f.transform()(Vec2{x, y});
    return distance(image, static_cast<int>(p.x), static_cast<int>(p.y), colour);
  }
};

TEST_P(SyntheticPng, StackedLayersShowEachThetaAsTheRingItAdds) {
  HeatMapOptions options;
  options.start_marker = false;
  const HeatMapFigure f = HeatMapFigure::stacked(synthetic(), *palette_, options, size_);
  const Image image = png(f);
  ASSERT_EQ(image.width, 1600);
  ASSERT_EQ(f.layer_colours().size(), 3u);
  EXPECT_LE(at(image, f, 5.0, 5.0, kBackground), 1) << "inside the hole: background";
  EXPECT_LE(at(image, f, 3.0, 5.0, palette_->colour(1.0)), 1) << "in the smallest-theta-only ring";
  EXPECT_LE(at(image, f, 7.0, 3.0, palette_->colour(1.0)), 1);
  EXPECT_LE(at(image, f, 2.0, 5.0, palette_->colour(2.0)), 1) << "in the ring theta 2 adds";
  EXPECT_LE(at(image, f, 0.8, 5.0, palette_->colour(3.0)), 1) << "largest theta on top";
  EXPECT_LE(at(image, f, 9.2, 9.2, palette_->colour(3.0)), 1);
  EXPECT_LE(at(image, f, 3.8, 5.0, kUncovered), 1) << "free but covered by no plan";
  EXPECT_LE(at(image, f, 0.1, 5.0, kUncovered), 1);
  EXPECT_LE(at(image, f, 4.0, 5.0, kWall), 1) << "hole outline";
  EXPECT_LE(at(image, f, 10.0, 5.0, kWall), 1) << "outer wall";
  EXPECT_LE(distance(image, 2, 2, kBackground), 0) << "margin";
  EXPECT_GT(image.height, 1000);  // square map plus title and scale bar
}

TEST_P(SyntheticPng, RunPictureShowsOneTheta) {
  HeatMapOptions options;
  options.start_marker = false;
  const HeatMapFigure f = HeatMapFigure::single(synthetic(), 1, *palette_, options, size_);
  const Image image = png(f);
  EXPECT_LE(at(image, f, 2.0, 5.0, palette_->colour(2.0)), 1);
  EXPECT_LE(at(image, f, 0.8, 5.0, palette_->colour(2.0)), 1);
  EXPECT_LE(at(image, f, 3.0, 5.0, kUncovered), 1);
  EXPECT_LE(at(image, f, 5.0, 5.0, kBackground), 1);
}

TEST_P(SyntheticPng, StartMarkerAndOverlaysAreDrawnWhereAsked) {
  HeatMapOptions plain;
  plain.start_marker = false;
  HeatMapOptions overlays;
  overlays.path = true;
  overlays.envelope = true;
  overlays.overlay_theta = 1.0;
  const HeatMapFigure a = HeatMapFigure::stacked(synthetic(), *palette_, plain, size_);
  const HeatMapFigure b = HeatMapFigure::stacked(synthetic(), *palette_, overlays, size_);
  const Image without = png(a), with = png(b);
  // The start (0.3, 5): the marker's white fill over the theta-3 layer.
  EXPECT_LE(at(without, a, 0.3, 5.0, palette_->colour(3.0)), 1);
  EXPECT_LE(at(with, b, 0.3, 5.0, kStart), 2);
  // The nominal path (start, then landing midpoints (9.7, 5), (8.5, 9.7), (0.3, 0.8)) crosses
  // the hole with its first and last legs: translucent over the background there.
  EXPECT_LE(at(without, a, 5.0, 5.0, kBackground), 1);
  EXPECT_GT(at(with, b, 5.0, 5.0, kBackground), 20);
  EXPECT_LE(at(without, a, 4.4, 5.25, kBackground), 1);
  EXPECT_GT(at(with, b, 4.4, 5.25, kBackground), 15);
  // The envelope outline: vermillion dashes, only where asked for.
  const auto envelope_pixels = [](const Image& image) {
    int n = 0;
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x) n += distance(image, x, y, kEnvelope) <= 8;
    return n;
  };
  EXPECT_EQ(envelope_pixels(without), 0);
  EXPECT_GT(envelope_pixels(with), 2000);  // 52 m of outline, half of it dashes, ~3 px wide
}

INSTANTIATE_TEST_SUITE_P(Backends, SyntheticPng, ::testing::Values(Backend::kCairo, Backend::kOsmesa),
                         [](const ::testing::TestParamInfo<Backend>& param) { return name(param.param); });

// fill:rgb(a%,b%,c%) of a Cairo SVG style attribute, as 0..255 channels; false if none.
bool style_fill(const std::string& style, int rgb[3]) {
  const auto at = style.find("fill:rgb(");
  if (at == std::string::npos) return false;
  double c[3];
  if (std::sscanf(style.c_str() + at, "fill:rgb(%lf%%,%lf%%,%lf%%)", &c[0], &c[1], &c[2]) != 3) return false;
  for (int k = 0; k < 3; ++k) rgb[k] = static_cast<int>(std::lround(c[k] * 2.55));
  return true;
}

struct PathCount {
  int filled = 0;    // paths with this fill colour
  int unstroked = 0; // ... and no stroke
};

// Filled <path> elements outside <defs> (glyph outlines live there), by fill colour.
void count_paths(xmlNode* node, bool in_defs, std::map<std::array<int, 3>, PathCount>& counts) {
  for (xmlNode* n = node; n != nullptr; n = n->next) {
    if (n->type != XML_ELEMENT_NODE) continue;
    const std::string tag = reinterpret_cast<const char*>(n->name);
    const bool defs = in_defs || tag == "defs";
    if (tag == "path" && !defs) {
      xmlChar* style = xmlGetProp(n, reinterpret_cast<const xmlChar*>("style"));
      const std::string s = style != nullptr ? reinterpret_cast<const char*>(style) : "";
      xmlFree(style);
      int rgb[3];
      if (style_fill(s, rgb) && s.find("fill:none") == std::string::npos) {
        PathCount& c = counts[{rgb[0], rgb[1], rgb[2]}];
        ++c.filled;
        if (s.find("stroke:none") != std::string::npos) ++c.unstroked;
      }
    }
    count_paths(n->children, defs, counts);
  }
}

std::map<std::array<int, 3>, PathCount> svg_paths(const std::string& svg) {
  xmlDoc* doc = xmlReadMemory(svg.data(), static_cast<int>(svg.size()), "figure.svg", nullptr, XML_PARSE_NONET);
  EXPECT_NE(doc, nullptr) << "SVG is not well-formed XML";
  std::map<std::array<int, 3>, PathCount> counts;
  if (doc == nullptr) return counts;
  xmlNode* root = xmlDocGetRootElement(doc);
  EXPECT_STREQ(reinterpret_cast<const char*>(root->name), "svg");
  count_paths(root, false, counts);
  xmlFreeDoc(doc);
  return counts;
}

std::array<int, 3> channels(const Colour& c) {
  return {static_cast<int>(std::lround(c.r * 255)), static_cast<int>(std::lround(c.g * 255)),
          static_cast<int>(std::lround(c.b * 255))};
}

TEST_F(Synthetic, SvgIsWellFormedWithOneFilledPathPerLayer) {
  HeatMapOptions options;
  options.legend = false;
  const HeatMapFigure f = HeatMapFigure::stacked(synthetic(), *palette_, options, size_);
  const std::string svg = render_figure(f, Format::kSvg, Backend::kCairo, 200.0);
  const auto counts = svg_paths(svg);
  for (const double theta : {1.0, 2.0, 3.0}) {
    const auto c = counts.find(channels(palette_->colour(theta)));
    ASSERT_NE(c, counts.end()) << theta;
    EXPECT_EQ(c->second.filled, 1) << "theta " << theta;
  }
  // Vector output stays vector: page = 1600 px / 200 dpi = 8 in = 576 pt wide.
  EXPECT_NE(svg.find("width=\"576pt\""), std::string::npos);

  // With the legend each layer colour also fills its (outlined) swatch: still one unstroked path.
  const HeatMapFigure g = HeatMapFigure::stacked(synthetic(), *palette_, HeatMapOptions{}, size_);
  const auto with_legend = svg_paths(render_figure(g, Format::kSvg, Backend::kCairo, 200.0));
  for (const double theta : {1.0, 2.0, 3.0}) {
    const auto c = with_legend.find(channels(palette_->colour(theta)));
    ASSERT_NE(c, with_legend.end()) << theta;
    EXPECT_EQ(c->second.unstroked, 1) << "theta " << theta;
  }
}

TEST_F(Synthetic, PdfOpensInPdfinfo) {
  const HeatMapFigure f = HeatMapFigure::stacked(synthetic(), *palette_, HeatMapOptions{}, size_);
  const std::filesystem::path file = scratch_ / "figure.pdf";
  write_figure(f, Format::kPdf, Backend::kCairo, 200.0, file);
  const std::string command = "pdfinfo '" + file.string() + "' > '" + (scratch_ / "pdfinfo.txt").string() + "' 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << testing::slurp(scratch_ / "pdfinfo.txt");
  const std::string info = testing::slurp(scratch_ / "pdfinfo.txt");
  EXPECT_NE(info.find("Pages:           1"), std::string::npos) << info;
  EXPECT_NE(info.find("Page size:       576 x"), std::string::npos) << info;
  EXPECT_NE(info.find("surecover render"), std::string::npos) << info;
}

TEST_P(SyntheticPng, ChartPutsEachEnvironmentsMarkersAtItsRatios) {
  const CoverageChartFigure chart(results_, size_);
  const Image image = png(chart);
  EXPECT_EQ(image.height, 960);  // 0.6 x width
  for (std::size_t e = 0; e < results_.environments.size(); ++e)
    for (const RunResult& r : results_.environments[e].runs) {
      const Point p = chart.at(r.theta_max_deg, r.coverage_ratio);
      EXPECT_LE(distance(image, static_cast<int>(p.x), static_cast<int>(p.y), category_colour(e)), 2)
          << results_.environments[e].name << " " << r.theta_max_deg;
    }
}

}  // namespace
}  // namespace surecover::render
