// Purpose: the look shared by the charts (coverage_chart, line_chart): marker shapes in
// series order and sizes in em (the figure's body text size).
#pragma once

#include "render/marker.h"

#include <array>

namespace surecover::render::chart_style {

inline constexpr std::array<MarkerShape, 5> kShapes = {MarkerShape::kCircle, MarkerShape::kSquare,
                                                       MarkerShape::kTriangle, MarkerShape::kDiamond,
                                                       MarkerShape::kInvertedTriangle};
inline constexpr double kMargin = 1.0;      // around the plot area
inline constexpr double kTitleSize = 1.2;   // title text
inline constexpr double kTick = 0.9;        // tick label text
inline constexpr double kLineWidth = 0.13;  // series lines
inline constexpr double kMarkerSize = 0.7;  // series markers

}  // namespace surecover::render::chart_style
