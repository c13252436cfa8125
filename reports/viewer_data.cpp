// Purpose: the step viewer's data: quantised, delta-coded integer lists in one JSON object.
#include "reports/viewer_data.h"

#include "planner/plan/planner.h"
#include "render/map_transform.h"
#include "reports/display_simplify.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <stdexcept>

namespace surecover::reports {
namespace {

using json = nlohmann::ordered_json;

// Map coordinates to integers of `unit` metres from the bounding box's lower-left corner.
class Quantiser {
 public:
  Quantiser(const render::Box& box, double unit) : x0_(box.x0), y0_(box.y0), unit_(unit) {}
  long x(double v) const { return std::lround((v - x0_) / unit_); }
  long y(double v) const { return std::lround((v - y0_) / unit_); }
  // A ring as x, y of its first point, then the differences to each next point (points
  // that round to the previous one are dropped).
  json ring(const Ring& ring, std::size_t* points) const {
    json out = json::array();
    long px = 0, py = 0;
    bool first = true;
    for (const Vec2& p : ring) {
      const long qx = x(p.x()), qy = y(p.y());
      if (!first && qx == px && qy == py) continue;
      out.push_back(first ? qx : qx - px);
      out.push_back(first ? qy : qy - py);
      px = qx, py = qy, first = false;
      ++*points;
    }
    return out;
  }

 private:
  double x0_, y0_, unit_;
};

}  // namespace

ViewerData viewer_data(const render::SavedPlan& plan, render::CoverageProgression& progression,
                       const ViewerDataOptions& options) {
  if (progression.current().steps != 0) throw std::invalid_argument("viewer_data: the progression has already run");
  const render::Box box = render::bounding_box(plan.environment);
  const double extent = std::max(box.width(), box.height());
  const double unit = options.unit_per_size * extent;
  const double tolerance = options.tolerance_per_size * extent;
  const Quantiser q(box, unit);
  std::size_t ignored = 0;

  json data;
  data["format"] = "surecover-viewer/1";
  data["map_name"] = plan.map_name;
  data["theta_max_deg"] = plan.theta_max_deg;
  data["robot_radius"] = plan.robot_radius;
  data["free_area"] = plan.free_area;
  data["ccr_area"] = plan.ccr_area;
  data["plan_length"] = plan.plan_length;
  data["steps"] = plan.steps.size();
  data["unit"] = unit;
  data["origin"] = {box.x0, box.y0};
  data["size"] = {q.x(box.x1), q.y(box.y1)};
  // The radius of the Theorem-1 regions as the planner builds them (planner.h).
  data["region_radius"] = (plan.robot_radius - kRegionMarginPerSize * extent) / unit;
  json walls = json::array();
  walls.push_back(q.ring(plan.environment.outer, &ignored));
  for (const Ring& h : plan.environment.holes) walls.push_back(q.ring(h, &ignored));
  data["walls"] = std::move(walls);
  data["start"] = {q.x(plan.start.x()), q.y(plan.start.y())};

  // Steps as indices of moves (from segment, to segment, heading in centidegrees), and
  // segments as four integers each: a plan repeats few of them very often.
  using Segment = std::array<long, 4>;
  std::map<Segment, std::size_t> segment_index;
  std::map<std::array<std::size_t, 3>, std::size_t> move_index;
  json segments = json::array(), moves = json::array(), step_moves = json::array(), new_steps = json::array();
  // Per move, how much smaller than region_radius its region's radius is (a sub-arc's
  // sagitta, SavedStep::region_radius), in hundredths of a unit rounded up; 0 for most.
  json move_shrink = json::array();
  bool any_arc = false;
  // Segments that are sub-arcs (the robot touching a convex corner): index, then the arc's
  // centre in units, three integers each; drawn as the shorter arc from p to q about it.
  json segment_arcs = json::array();
  const auto segment_of = [&](const Vec2& a, const Vec2& b, const std::optional<Vec2>& arc_centre) {
    const Segment s{q.x(a.x()), q.y(a.y()), q.x(b.x()), q.y(b.y())};
    const auto [it, inserted] = segment_index.emplace(s, segment_index.size());
    if (inserted) {
      for (const long v : s) segments.push_back(v);
      if (arc_centre) {
        segment_arcs.push_back(it->second);
        segment_arcs.push_back(q.x(arc_centre->x()));
        segment_arcs.push_back(q.y(arc_centre->y()));
      }
    }
    return it->second;
  };
  std::size_t last_new = 0;
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    const render::SavedStep& s = plan.steps[k];
    const std::size_t from = segment_of(s.from_p, s.from_q, s.from_arc_centre);
    const std::size_t to = segment_of(s.to_p, s.to_q, s.to_arc_centre);
    const std::size_t u = static_cast<std::size_t>(std::lround(s.u_deg * 100.0));
    const auto [it, inserted] = move_index.emplace(std::array<std::size_t, 3>{from, to, u}, move_index.size());
    if (inserted) {
      moves.push_back(from);
      moves.push_back(to);
      moves.push_back(u);
      move_shrink.push_back(static_cast<long>(std::ceil((plan.robot_radius - s.region_radius(plan.robot_radius)) / unit * 100.0)));
      any_arc = any_arc || s.from_arc_centre || s.to_arc_centre;
    }
    step_moves.push_back(it->second);
    // Steps whose region is new (the first with their segments), as gaps from the last.
    if (progression.first_occurrence(k)) {
      new_steps.push_back(k - last_new);
      last_new = k;
    }
  }
  data["segments"] = std::move(segments);
  data["moves"] = std::move(moves);
  if (any_arc) {
    data["move_shrink"] = std::move(move_shrink);
    data["segment_arcs"] = std::move(segment_arcs);
  }
  data["step_moves"] = std::move(step_moves);
  data["new_steps"] = std::move(new_steps);
  // Plan length after each step in centimetres, as differences of the rounded totals (no
  // drift).
  json lengths = json::array();
  long previous = 0;
  for (std::size_t k = 1; k < progression.plan_lengths().size(); ++k) {
    const long total = std::lround(progression.plan_lengths()[k] * 100.0);
    lengths.push_back(total - previous);
    previous = total;
  }
  data["length_cm"] = std::move(lengths);

  ViewerData out;
  out.curve.emplace_back(0.0, 0.0);
  json blocks = json::array();
  for (const std::size_t k : render::block_boundaries(plan.steps.size(), options.max_blocks)) {
    const render::CoverageSnapshot& s = progression.advance_to(k);
    json rings = json::array();
    for (const Ring& r : display_rings(s.added, tolerance)) rings.push_back(q.ring(r, &out.ring_points));
    json block;
    block["step"] = k;
    block["area"] = s.area;
    block["rings"] = std::move(rings);
    blocks.push_back(std::move(block));
    out.curve.emplace_back(s.plan_length, s.area / plan.free_area);
    out.block_steps.push_back(k);
    out.block_areas.push_back(s.area);
  }
  data["blocks"] = std::move(blocks);
  out.json = data.dump();
  return out;
}

}  // namespace surecover::reports
