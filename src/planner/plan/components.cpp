// Purpose: component sizes and the start order over LEMON's strongly connected components.
#include "planner/plan/components.h"

#include "planner/plan/lemon_graphs.h"

namespace surecover {

GraphComponents::GraphComponents(const SegmentGraph& graph) {
  std::vector<lemon_graphs::Arc> arcs;
  arcs.reserve(graph.edges().size());
  for (const Edge& e : graph.edges()) arcs.push_back({e.source, e.target, 0});
  of_ = lemon_graphs::strong_components(static_cast<int>(graph.nodes().size()), arcs, &count_);
  size_.assign(static_cast<std::size_t>(count_), 0);
  first_.assign(static_cast<std::size_t>(count_), -1);
  for (std::size_t v = 0; v < of_.size(); ++v) {
    const auto c = static_cast<std::size_t>(of_[v]);
    if (size_[c]++ == 0) first_[c] = static_cast<int>(v);
  }
}

bool GraphComponents::larger(int a, int b) const {
  const std::size_t sa = size_of_node(a);
  const std::size_t sb = size_of_node(b);
  if (sa != sb) return sa > sb;
  return a < b;
}

}  // namespace surecover
