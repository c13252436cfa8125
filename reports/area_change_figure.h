// Purpose: the picture of one run's area change: W, the region both results certainly
// cover, what the new result gained (bluish green) and what it lost (vermillion), with a
// legend of the areas and a scale bar. Drawn through render/'s Canvas like every figure.
#pragma once

#include "reports/area_change.h"
#include "render/figure.h"
#include "render/legend.h"
#include "render/map_transform.h"

#include <optional>
#include <string>

namespace surecover::reports {

inline constexpr render::Colour kGained = render::Colour::hex(0x009E73);  // Okabe-Ito bluish green
inline constexpr render::Colour kLost = render::Colour::hex(0xD55E00);    // Okabe-Ito vermillion
inline constexpr render::Colour kKept = render::Colour::hex(0x9DB8D2);    // covered by both (light blue)

// Keeps references to its arguments: they must outlive the figure.
class AreaChangeFigure final : public render::Figure {
 public:
  // environment: W; new_region: the new certainly covered region; change: area_change(old, new).
  AreaChangeFigure(const Polygon& environment, const MultiPolygon& new_region, const AreaChange& change,
                   std::string title, const render::FigureSize& size);

  int width() const override { return width_; }
  int height() const override { return height_; }
  void draw(render::Canvas& canvas) const override;

 private:
  const Polygon* environment_;
  const MultiPolygon* new_region_;
  const AreaChange* change_;
  std::string title_;
  double em_;
  int width_ = 0;
  int height_ = 0;
  render::Box map_box_;
  render::MapTransform transform_;
  std::optional<render::Legend> legend_;
  render::Point legend_at_;
};

}  // namespace surecover::reports
