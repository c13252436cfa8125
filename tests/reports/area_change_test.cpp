// Purpose: gained and lost regions of two certainly covered regions, and their picture.
#include "reports/area_change.h"
#include "reports/area_change_figure.h"
#include "render/figure_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace surecover::reports {
namespace {

// How often a Cairo SVG fills something with the colour (fill:rgb(a%,b%,c%), 8-bit rounded).
int fills(const std::string& svg, const render::Colour& colour) {
  int n = 0;
  for (std::size_t at = svg.find("fill:rgb("); at != std::string::npos; at = svg.find("fill:rgb(", at + 1)) {
    double c[3];
    if (std::sscanf(svg.c_str() + at, "fill:rgb(%lf%%,%lf%%,%lf%%)", &c[0], &c[1], &c[2]) != 3) continue;
    if (std::lround(c[0] * 2.55) == std::lround(colour.r * 255) && std::lround(c[1] * 2.55) == std::lround(colour.g * 255) &&
        std::lround(c[2] * 2.55) == std::lround(colour.b * 255))
      ++n;
  }
  return n;
}

Polygon box(double x0, double y0, double x1, double y1) { return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}}; }

TEST(AreaChange, ShiftedBoxGainsAndLosesOneSquareMetre) {
  const AreaChange c = area_change({box(0, 0, 2, 1)}, {box(1, 0, 3, 1)});
  EXPECT_NEAR(c.gained_area, 1.0, 1e-12);
  EXPECT_NEAR(c.lost_area, 1.0, 1e-12);
  ASSERT_EQ(c.gained.size(), 1u);
  EXPECT_NEAR(area(c.gained), 1.0, 1e-12);
}

TEST(AreaChange, IdenticalAndEmptyRegions) {
  const AreaChange same = area_change({box(0, 0, 2, 1)}, {box(0, 0, 2, 1)});
  EXPECT_EQ(same.gained_area, 0.0);
  EXPECT_EQ(same.lost_area, 0.0);
  const AreaChange gone = area_change({box(0, 0, 2, 1)}, {});
  EXPECT_NEAR(gone.lost_area, 2.0, 1e-12);
  EXPECT_EQ(gone.gained_area, 0.0);
}

TEST(AreaChange, HoleFilledIsGained) {
  Polygon with_hole = box(0, 0, 4, 4);
  with_hole.holes.push_back({{1, 1}, {1, 2}, {2, 2}, {2, 1}});  // clockwise
  const AreaChange c = area_change({with_hole}, {box(0, 0, 4, 4)});
  EXPECT_NEAR(c.gained_area, 1.0, 1e-12);
  EXPECT_EQ(c.lost_area, 0.0);
  // Orientation is corrected: a clockwise outer ring reads the same.
  Polygon cw = box(0, 0, 4, 4);
  std::reverse(cw.outer.begin(), cw.outer.end());
  EXPECT_NEAR(area_change({with_hole}, {cw}).gained_area, 1.0, 1e-12);
}

TEST(AreaChange, InvalidRegionIsAnError) {
  const Polygon bow_tie{{{0, 0}, {1, 1}, {1, 0}, {0, 1}}, {}};
  EXPECT_THROW(area_change({bow_tie}, {box(0, 0, 1, 1)}), GeometryError);
}

TEST(AreaChangeFigure, DrawsGainedAndLostInTheirColours) {
  const Polygon w = box(0, 0, 4, 2);
  const MultiPolygon new_region{box(1, 0, 3, 2)};
  const AreaChange c = area_change({box(0, 0, 2, 2)}, new_region);
  render::FigureSize size;
  size.width_px = 600;
  const AreaChangeFigure figure(w, new_region, c, "test", size);
  EXPECT_EQ(figure.width(), 600);
  const std::string svg = render::render_figure(figure, render::Format::kSvg, render::Backend::kCairo, 200);
  // The legend's swatch, and the region.
  EXPECT_GE(fills(svg, kGained), 2) << "no gained (bluish green) fill";
  EXPECT_GE(fills(svg, kLost), 2) << "no lost (vermillion) fill";
  // Without a change only the legend has the colour.
  const AreaChange none = area_change(new_region, new_region);
  const std::string plain =
      render::render_figure(AreaChangeFigure(w, new_region, none, "test", size), render::Format::kSvg, render::Backend::kCairo, 200);
  EXPECT_EQ(fills(plain, kLost), 1);
  const std::string png = render::render_figure(figure, render::Format::kPng, render::Backend::kCairo, 200);
  EXPECT_EQ(png.substr(1, 3), "PNG");
}

}  // namespace
}  // namespace surecover::reports
