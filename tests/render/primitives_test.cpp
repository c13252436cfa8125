// Purpose: the small parts the figures are built from: palette order, dashes, stroke
// triangles, markers, round numbers, the font's metrics and UTF-8 decoding.
#include "render/dash.h"
#include "render/font.h"
#include "render/marker.h"
#include "render/nice_numbers.h"
#include "render/palette.h"
#include "render/stroke_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace surecover::render {
namespace {

double luminance(const Colour& c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

double length(const Path& p) {
  double l = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) l += std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y);
  return l;
}

double ring_area(const Path& r) {
  double a = 0.0;
  for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++) a += r[j].x * r[i].y - r[i].x * r[j].y;
  return std::fabs(a / 2.0);
}

TEST(Palette, ThetaColoursAreOrderedDistinctAndExactIn8Bits) {
  const std::vector<Colour> c = ordered_colours(9);
  ASSERT_EQ(c.size(), 9u);
  for (std::size_t i = 1; i < c.size(); ++i) EXPECT_GT(luminance(c[i]), luminance(c[i - 1]) + 0.02) << i;
  for (const Colour& k : c)
    for (const double v : {k.r, k.g, k.b}) EXPECT_DOUBLE_EQ(v * 255.0, std::round(v * 255.0));
  EXPECT_EQ(luminance(viridis(0.0)), luminance(Colour::hex(0x440154)));
  EXPECT_EQ(luminance(viridis(1.0)), luminance(Colour::hex(0xFDE725)));
  const ThetaPalette p({3.0, 1.0, 2.0, 1.0});
  EXPECT_EQ(p.thetas(), (std::vector<double>{1.0, 2.0, 3.0}));
  EXPECT_LT(luminance(p.colour(1.0)), luminance(p.colour(3.0)));
  EXPECT_EQ(luminance(p.colour(2.0)), luminance(viridis(0.5)));
}

TEST(Dash, DashesAndGapsAlternateAlongTheLine) {
  const Path line{{0, 0}, {10, 0}, {10, 10}};
  const std::vector<Path> dashes = dash_polyline(line, 2.0, 1.0, false);
  double drawn = 0.0;
  for (const Path& d : dashes) drawn += length(d);
  EXPECT_NEAR(drawn, 14.0, 1e-9);  // 20 units: 6 full periods of 3 (12) plus a last dash of 2
  EXPECT_EQ(dashes.size(), 7u);
  EXPECT_NEAR(length(dashes[3]), 2.0, 1e-9);  // the dash over the corner keeps its length
  const std::vector<Path> ring = dash_polyline({{0, 0}, {4, 0}, {4, 4}, {0, 4}}, 1.0, 1.0, true);
  double around = 0.0;
  for (const Path& d : ring) around += length(d);
  EXPECT_NEAR(around, 8.0, 1e-9);
  EXPECT_EQ(dash_polyline(line, 2.0, 0.0, false).size(), 1u);
}

TEST(StrokeGeometry, TrianglesCoverTheStrokeAndItsRoundEnds) {
  const std::vector<Point> t = stroke_triangles({{0, 0}, {100, 0}}, 4.0, false);
  ASSERT_EQ(t.size() % 3, 0u);
  double sum = 0.0;  // rectangle + two discs, overlapping in two half discs
  for (std::size_t i = 0; i < t.size(); i += 3) sum += ring_area({t[i], t[i + 1], t[i + 2]});
  EXPECT_NEAR(sum, 400.0 + 2 * std::numbers::pi * 4.0, 1.0);  // discs are inscribed polygons
  EXPECT_TRUE(stroke_triangles({}, 4.0, false).empty());
}

TEST(Marker, ShapesOfOneSizeHaveSimilarWeight) {
  const double circle = ring_area(marker_outline({0, 0}, MarkerShape::kCircle, 10.0));
  EXPECT_NEAR(circle, std::numbers::pi * 25.0, 0.02 * std::numbers::pi * 25.0);
  for (const MarkerShape s : {MarkerShape::kSquare, MarkerShape::kTriangle, MarkerShape::kDiamond,
                              MarkerShape::kInvertedTriangle}) {
    const double a = ring_area(marker_outline({3, 4}, s, 10.0));
    EXPECT_GT(a / circle, 0.6);
    EXPECT_LT(a / circle, 1.4);
  }
}

TEST(NiceNumbers, StepsLengthsAndLabels) {
  EXPECT_DOUBLE_EQ(nice_step(0.44), 0.5);
  EXPECT_DOUBLE_EQ(nice_step(0.21), 0.25);
  EXPECT_DOUBLE_EQ(nice_step(3.0), 5.0);
  EXPECT_DOUBLE_EQ(nice_step(1.0), 1.0);
  EXPECT_DOUBLE_EQ(nice_length(7.3), 5.0);
  EXPECT_DOUBLE_EQ(nice_length(1.9), 1.0);
  EXPECT_DOUBLE_EQ(nice_length(0.35), 0.2);
  EXPECT_EQ(tick_label(1.5, 0.5), "1.5");
  EXPECT_EQ(tick_label(2.0, 0.5), "2.0");
  EXPECT_EQ(tick_label(0.75, 0.25), "0.75");
  EXPECT_EQ(tick_label(10.0, 5.0), "10");
  EXPECT_EQ(tick_label(-1e-17, 0.2), "0.0");
}

TEST(Font, MetricsScaleWithSizeAndOutlinesFillTheText) {
  const Font& font = Font::standard();
  const double w10 = font.text_width("coverage 0.5\u00B0", 10.0);
  EXPECT_GT(w10, 40.0);
  EXPECT_NEAR(font.text_width("coverage 0.5\u00B0", 20.0), 2 * w10, 1e-9);
  EXPECT_GT(font.ascent(10.0), 7.0);
  EXPECT_GT(font.descent(10.0), 1.0);
  const std::vector<Path> glyphs = font.outline("\u03B8", 100.0, 0.05);
  ASSERT_GE(glyphs.size(), 2u);  // theta: outer contour and two counters
  for (const Path& g : glyphs)
    for (const Point& p : g) {
      EXPECT_LE(p.y, font.descent(100.0) + 1e-9);  // y down: glyphs above the baseline are negative
      EXPECT_GE(p.x, -1.0);
    }
}

TEST(Font, DecodesUtf8AndReplacesMalformedBytes) {
  EXPECT_EQ(decode_utf8("a\u03B8\u00B0"), (std::vector<char32_t>{'a', 0x3B8, 0xB0}));
  EXPECT_EQ(decode_utf8("\xFF" "b"), (std::vector<char32_t>{0xFFFD, 'b'}));
  EXPECT_EQ(decode_utf8("\xCE"), (std::vector<char32_t>{0xFFFD}));  // truncated sequence
}

}  // namespace
}  // namespace surecover::render
