// Purpose: start snapping and the choice of start candidates.
#include "planner/plan/start_choice.h"

#include <algorithm>
#include <limits>

namespace surecover {

BoundaryPoint locate_on_boundary(const ConfigurationSpace& cs, const Vec2& x) {
  BoundaryPoint best;
  best.distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < cs.faces().size(); ++i) {
    const Face& f = cs.faces()[i];
    const double t = std::clamp((x - f.a).dot(f.b - f.a) / (f.b - f.a).squaredNorm(), 0.0, 1.0);
    const Vec2 y = f.a + t * (f.b - f.a);
    const double d = (x - y).norm();
    if (d < best.distance) best = {{y, y, f.inward_normal(), static_cast<int>(i)}, d};
  }
  for (const Arc& a : cs.arcs()) {
    const double angle = angle_of(x - a.centre);
    Vec2 y;
    if (a.contains_angle(angle, 0.0)) y = a.point_at(angle);
    else y = (x - a.first()).norm() < (x - a.last()).norm() ? a.first() : a.last();
    const double d = (x - y).norm();
    if (d < best.distance) best = {{y, y, (y - a.centre).normalized(), -1}, d};
  }
  return best;
}

StartChoice choose_start(const ConditionedMap& map, const SegmentGraph& graph,
                         const GraphComponents& components, const std::optional<Vec2>& given,
                         double theta_max, int candidates) {
  const ConfigurationSpace& cs = map.cspace();
  const auto larger = [&](int a, int b) { return components.larger(a, b); };
  StartChoice choice;
  if (given) {
    const BoundaryPoint at = locate_on_boundary(cs, *given);
    if (at.distance > kStartOffBoundary) {
      throw GeometryError("start (" + std::to_string(given->x()) + ", " + std::to_string(given->y()) +
                          ") is not on the boundary of C: it is " + std::to_string(at.distance) +
                          " m from it (the robot centre must touch a wall, rho = " +
                          std::to_string(map.robot_radius()) + " m)");
    }
    choice.state = at.state;
    std::vector<int> containing = nodes_holding(graph.nodes(), cs, at.state);
    choice.containing = containing;
    if (!containing.empty()) {
      std::sort(containing.begin(), containing.end(), larger);
      choice.nodes = {containing.front()};
      choice.rule = "given start; node containing it in the largest strongly connected component";
    } else {
      const std::vector<Edge> out = graph.edges_from(map.rays(), at.state, -1, theta_max);
      if (!out.empty()) {
        const auto best = std::min_element(out.begin(), out.end(),
                                           [&](const Edge& a, const Edge& b) { return larger(a.target, b.target); });
        choice.first_step = *best;
        choice.nodes = {best->target};
        choice.rule = "given start on no node; first step into the largest reachable strongly connected component";
      } else {
        choice.rule = "given start on no node and no safe action leaves it: stuck";
      }
    }
    return choice;
  }
  std::vector<int> order;
  for (int c = 0; c < components.count(); ++c)
    if (components.size(c) >= 2) order.push_back(components.first_node(c));
  std::sort(order.begin(), order.end(), larger);
  for (const int v : order) {
    if (static_cast<int>(choice.nodes.size()) >= std::max(1, candidates)) break;
    if (4 * components.size_of_node(v) < components.size_of_node(order.front())) break;
    choice.nodes.push_back(v);
  }
  choice.rule = choice.nodes.empty()
                    ? "no cycle in the graph: empty plan"
                    : "node of the strongly connected component with the largest certainly covered region, among the " +
                          std::to_string(choice.nodes.size()) + " largest";
  return choice;
}

}  // namespace surecover
