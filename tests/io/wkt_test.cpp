// Purpose: wkt: POLYGON / MULTIPOLYGON text round-trips every coordinate bit for bit,
// empty regions are "MULTIPOLYGON EMPTY", and malformed text raises.
#include "io/wkt.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>

namespace surecover {
namespace {

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

void expect_same_ring(const Ring& expected, const Ring& actual) {
  ASSERT_EQ(expected.size(), actual.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_TRUE(same_bits(expected[i].x(), actual[i].x()) && same_bits(expected[i].y(), actual[i].y()))
        << "point " << i << ": expected (" << expected[i].x() << ", " << expected[i].y() << "), got ("
        << actual[i].x() << ", " << actual[i].y() << ")";
  }
}

void expect_same_polygon(const Polygon& expected, const Polygon& actual) {
  expect_same_ring(expected.outer, actual.outer);
  ASSERT_EQ(expected.holes.size(), actual.holes.size());
  for (std::size_t h = 0; h < expected.holes.size(); ++h) expect_same_ring(expected.holes[h], actual.holes[h]);
}

Polygon polygon_with_awkward_coordinates() {
  Polygon p;
  p.outer = {{0.1, 1.0 / 3.0}, {10.0 + 1e-7, 0.1 + 0.2}, {10.0, 10.0 / 3.0 + 5.0}, {-1e-7, 9.999999999999998}};
  p.holes = {{{1.0 / 7.0 + 2.0, 2.0}, {2.0, 2.0 + 1e-7}, {3.0, 3.0}},
             {{5.0, 5.0}, {5.0, 6.0}, {6.0, 6.0}, {6.000000000000001, 5.0}}};
  return p;
}

TEST(Wkt, PolygonTextIsClosedAndShortest) {
  Polygon square;
  square.outer = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  EXPECT_EQ(io::to_wkt(square), "POLYGON((0 0, 4 0, 4 4, 0 4, 0 0))");
  square.holes = {{{1, 1}, {1, 2}, {2, 2}}};
  EXPECT_EQ(io::to_wkt(square), "POLYGON((0 0, 4 0, 4 4, 0 4, 0 0), (1 1, 1 2, 2 2, 1 1))");
  Polygon awkward;
  awkward.outer = {{0.1, 1.0 / 3.0}, {1e-7, -2.5}, {1e21, 0.30000000000000004}};
  EXPECT_EQ(io::to_wkt(awkward),
            "POLYGON((0.1 0.3333333333333333, 1e-07 -2.5, 1e+21 0.30000000000000004, 0.1 0.3333333333333333))");
}

TEST(Wkt, PolygonWithHolesRoundTripsBitForBit) {
  const Polygon p = polygon_with_awkward_coordinates();
  const Polygon back = io::polygon_from_wkt(io::to_wkt(p));
  expect_same_polygon(p, back);
  EXPECT_EQ(io::to_wkt(back), io::to_wkt(p));
}

TEST(Wkt, ExtremeDoublesRoundTrip) {
  const double values[] = {0.1, 1.0 / 3.0, 1e-7, -0.0, 5e-324, 2.2250738585072014e-308,
                           std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(),
                           123456789.12345679, std::nextafter(1.0, 2.0), std::nextafter(0.3, 0.0)};
  for (const double v : values) {
    Polygon p;
    p.outer = {{v, 0.5}, {1.5, v}, {2.0, 2.0}};
    const Polygon back = io::polygon_from_wkt(io::to_wkt(p));
    SCOPED_TRACE(io::to_wkt(p));
    expect_same_polygon(p, back);
  }
}

TEST(Wkt, RandomDoublesRoundTrip) {
  std::mt19937_64 rng(20180901);
  for (int trial = 0; trial < 200; ++trial) {
    Polygon p;
    for (int i = 0; i < 6; ++i) {
      double x = 0.0;
      do x = std::bit_cast<double>(rng()); while (!std::isfinite(x));
      const double y = std::ldexp(std::uniform_real_distribution<double>(-1.0, 1.0)(rng),
                                  static_cast<int>(rng() % 80) - 40);
      p.outer.push_back({x, y});
    }
    expect_same_polygon(p, io::polygon_from_wkt(io::to_wkt(p)));
  }
}

TEST(Wkt, ParsingKeepsPointOrderAndDropsTheClosingPoint) {
  const Polygon p = io::polygon_from_wkt("  POLYGON((0 0, 0 4, 4 4, 4 0, 0 0), (1 1, 2 1, 2 2, 1 1))\n");
  const Ring outer = {{0, 0}, {0, 4}, {4, 4}, {4, 0}};  // clockwise stays clockwise here
  expect_same_ring(outer, p.outer);
  ASSERT_EQ(p.holes.size(), 1u);
  expect_same_ring({{1, 1}, {2, 1}, {2, 2}}, p.holes[0]);
  // Lower case, no spaces after commas, exponents.
  const Polygon q = io::polygon_from_wkt("polygon((0 0,1e1 0,1E1 1.5e+1,0 15,0 0))");
  expect_same_ring({{0, 0}, {10, 0}, {10, 15}, {0, 15}}, q.outer);
}

TEST(Wkt, EmptyRegionIsMultipolygonEmpty) {
  EXPECT_EQ(io::to_wkt(MultiPolygon{}), "MULTIPOLYGON EMPTY");
  EXPECT_EQ(io::to_wkt(MultiPolygon{Polygon{}}), "MULTIPOLYGON EMPTY");  // no ring: nothing to write
  EXPECT_EQ(io::to_wkt(Polygon{}), "POLYGON EMPTY");
  EXPECT_TRUE(io::multipolygon_from_wkt("MULTIPOLYGON EMPTY").empty());
  EXPECT_TRUE(io::multipolygon_from_wkt("MULTIPOLYGON EMPTY\n").empty());
}

TEST(Wkt, MultiPolygonRoundTripsBitForBit) {
  Polygon a = polygon_with_awkward_coordinates();
  Polygon b;
  b.outer = {{20.1, 20.2}, {21.0 / 3.0 + 20.0, 20.0}, {21.0, 21.0}};
  const MultiPolygon region = {a, b};
  const std::string text = io::to_wkt(region);
  EXPECT_EQ(text.rfind("MULTIPOLYGON(((", 0), 0u) << text;
  const MultiPolygon back = io::multipolygon_from_wkt(text);
  ASSERT_EQ(back.size(), 2u);
  expect_same_polygon(a, back[0]);
  expect_same_polygon(b, back[1]);
  EXPECT_EQ(area(back), area(region));
  EXPECT_EQ(io::to_wkt(MultiPolygon{b}),
            "MULTIPOLYGON(((20.1 20.2, 27 20, 21 21, 20.1 20.2)))");
}

TEST(Wkt, EmptyHolesAreLeftOut) {
  Polygon p;
  p.outer = {{0, 0}, {1, 0}, {0, 1}};
  p.holes = {Ring{}};
  EXPECT_EQ(io::to_wkt(p), "POLYGON((0 0, 1 0, 0 1, 0 0))");
}

TEST(Wkt, MalformedTextRaises) {
  for (const char* text : {"", "   ", "POLYGON", "POLYGON(", "POLYGON((0 0, 4 0, 4 4, 0 0)", "POLYGON((0 0, 4 0, 4 4, 0 0)))",
                           "POLYGON((0 0, 4 x, 4 4, 0 0))", "POLYGON((0 0, 4 0, 4 4, 0 0),)", "POLYGON(())",
                           "POLYGON((1))", "POLYGON((0 0 0 0, 4 0, 4 4, 0 0))", "POLYGON((0 0 7, 4 0 8, 4 4 9, 0 0 7))",
                           "POLYGON Z((0 0 1, 4 0 1, 4 4 1, 0 0 1))", "POLYGON((0,0), (4,0))", "POLYGON((0 0, 1e400 0, 4 4, 0 0))",
                           "POLYGON((0 0, nan 0, 4 4, 0 0))", "POLYGON((0 0, 1-2 0, 4 4, 0 0))", "POLYGON((0 0, 0x10 0, 4 4, 0 0))",
                           "LINESTRING(0 0, 1 1)", "MULTIPOLYGON(((0 0, 1 0, 1 1, 0 0)))", "POLYGON EMPTY x",
                           "POLYGON((0 0, 4 0, 4 4, 0 0)) extra", "POLYGON((0 0, 1 0,\n 1 1 x))"}) {
    SCOPED_TRACE(text);
    EXPECT_THROW(io::polygon_from_wkt(text), io::WktError);
  }
  for (const char* text : {"", "MULTIPOLYGON", "MULTIPOLYGON(((0 0, 1 0, 1 1, 0 0))", "POLYGON((0 0, 1 0, 1 1, 0 0))",
                           "MULTIPOLYGON(((0 0, 1 0, 1 y, 0 0)))", "MULTIPOLYGON((0 0, 1 0, 1 1, 0 0))",
                           "MULTIPOLYGON(((0 0, 1 0, 1 1, 0 0)),)"}) {
    SCOPED_TRACE(text);
    EXPECT_THROW(io::multipolygon_from_wkt(text), std::runtime_error);
  }
}

TEST(Wkt, ErrorsSayWhereAndWhat) {
  try {
    io::polygon_from_wkt("POLYGON((0 0, 4 0,\n  4 x, 0 0))");
    FAIL() << "expected io::WktError";
  } catch (const io::WktError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.column(), 5);
    EXPECT_EQ(std::string(e.what()), "malformed WKT: expected a number at line 2, column 5");
  }
  try {
    io::polygon_from_wkt("POLYGON((0 0 0, 4 0 0, 4 4 0, 0 0 0))");
    FAIL() << "expected io::WktError";
  } catch (const io::WktError& e) {
    EXPECT_EQ(e.column(), 14);
    EXPECT_NE(e.problem().find("two numbers"), std::string::npos) << e.what();
  }
  try {
    io::polygon_from_wkt("polygon zm ((0 0 1 1))");
    FAIL() << "expected io::WktError";
  } catch (const io::WktError& e) {
    EXPECT_NE(e.problem().find("only 2D"), std::string::npos) << e.what();
  }
}

TEST(Wkt, AcceptedForms) {
  EXPECT_TRUE(io::polygon_from_wkt("POLYGON EMPTY").outer.empty());
  EXPECT_TRUE(io::polygon_from_wkt(" polygon  empty \n").outer.empty());
  // Open rings are accepted as they are; signs, exponents and bare fractions.
  const Polygon p = io::polygon_from_wkt("POLYGON ( ( +1 -2 , .5 3. , -1.5E-1 4e+0 ) )");
  expect_same_ring({{1, -2}, {0.5, 3}, {-0.15, 4}}, p.outer);
  // Line breaks and tabs between tokens.
  const Polygon q = io::polygon_from_wkt("POLYGON((0 0,\n\t4 0,\r\n4 4,\n0 0))");
  expect_same_ring({{0, 0}, {4, 0}, {4, 4}}, q.outer);
}

}  // namespace
}  // namespace surecover
