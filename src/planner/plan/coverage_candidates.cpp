// Purpose: the tour router's candidate edges (coverage_candidates.h).
#include "planner/plan/coverage_candidates.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace surecover {

double sweep_width(double width, double sliver, double length) {
  return length > 0.0 ? std::min(width, sliver / length) : width;
}

std::vector<char> coverage_candidates(const SegmentGraph& g, const EdgeMeasures& measures, double width,
                                      double sliver, const std::vector<char>& allowed,
                                      const std::vector<int>& component) {
  std::vector<char> keep(g.edges().size(), 0);
  const auto face_of = [&](std::size_t e) { return g.nodes()[static_cast<std::size_t>(g.edges()[e].target)].face; };
  std::vector<double> node_length(g.nodes().size());
  for (std::size_t v = 0; v < g.nodes().size(); ++v) node_length[v] = g.nodes()[v].length;
  // Each source's out-edges by target face, then heading, then index (kept contiguous: the
  // sort is over every edge of the graph).
  struct Out {
    int face;
    double u;
    std::size_t edge;
    double target_length;
  };
  std::vector<Out> order;
  for (std::size_t v = 0; v < g.nodes().size(); ++v) {
    const auto span = g.out_edges(static_cast<int>(v));
    const std::size_t first = g.first_out_edge(static_cast<int>(v));
    order.clear();
    for (std::size_t k = 0; k < span.size(); ++k)
      order.push_back({g.nodes()[static_cast<std::size_t>(span[k].target)].face, span[k].u, first + k,
                       node_length[static_cast<std::size_t>(span[k].target)]});
    std::sort(order.begin(), order.end(), [](const Out& a, const Out& b) {
      return std::tie(a.face, a.u, a.edge) < std::tie(b.face, b.u, b.edge);
    });
    for (std::size_t i = 0; i < order.size();) {
      std::size_t best = i;
      std::size_t j = i + 1;
      const double w = sweep_width(width, sliver, measures.length[order[i].edge]);
      for (; j < order.size() && order[j].face == order[i].face && order[j].u - order[i].u <= w; ++j)
        if (order[j].target_length < order[best].target_length) best = j;
      keep[order[best].edge] = allowed[order[best].edge];
      i = j;
    }
  }
  // Dominance across nested sources: group the kept edges by (source face, target face,
  // heading in steps of `width`), and drop an edge when an edge of the same or a
  // neighbouring step comes from a strictly shorter source inside its source.
  // Each kept edge with what the test needs of it and its source, side by side (read in
  // edge order here, so the scan below makes no random reads into the graph).
  struct Key {
    int from_face, to_face;
    long step;
    std::size_t edge;
    double u;
    double w;  // sweep_width of the edge
    int source_component;
    double source_start, source_length;
  };
  std::vector<Key> keys;
  for (std::size_t e = 0; e < g.edges().size(); ++e)
    if (keep[e]) {
      const auto v = static_cast<std::size_t>(g.edges()[e].source);
      keys.push_back({g.nodes()[v].face, face_of(e), static_cast<long>(std::floor(g.edges()[e].u / width)), e,
                      g.edges()[e].u, sweep_width(width, sliver, measures.length[e]), component[v],
                      g.nodes()[v].start, node_length[v]});
    }
  // Within a step, by where the source starts: a source inside a's starts within a's span.
  std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) {
    return std::tie(a.from_face, a.to_face, a.step, a.source_start, a.edge) <
           std::tie(b.from_face, b.to_face, b.step, b.source_start, b.edge);
  });
  const double tol = 1e-9;
  const auto inside = [&](const Key& small, const Key& big) {  // source of `small` strictly inside that of `big`
    return small.source_start >= big.source_start - tol &&
           small.source_start + small.source_length <= big.source_start + big.source_length + tol &&
           small.source_length < big.source_length - tol;
  };
  const auto same_pair = [](const Key& a, const Key& b) { return a.from_face == b.from_face && a.to_face == b.to_face; };
  // Runs of one (source face, target face, step), in key order: [begin, end).
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  for (std::size_t i = 0; i < keys.size();) {
    std::size_t j = i + 1;
    while (j < keys.size() && same_pair(keys[j], keys[i]) && keys[j].step == keys[i].step) ++j;
    runs.push_back({i, j});
    i = j;
  }
  std::vector<char> dominated(g.edges().size(), 0);
  for (std::size_t r = 0; r < runs.size(); ++r) {
    // The runs of the steps next to this one's, with the same faces (at most one each side).
    const Key& first = keys[runs[r].first];
    std::pair<std::size_t, std::size_t> near[3] = {{0, 0}, runs[r], {0, 0}};
    if (r > 0 && same_pair(keys[runs[r - 1].first], first) && keys[runs[r - 1].first].step == first.step - 1)
      near[0] = runs[r - 1];
    if (r + 1 < runs.size() && same_pair(keys[runs[r + 1].first], first) && keys[runs[r + 1].first].step == first.step + 1)
      near[2] = runs[r + 1];
    // In each of them, the first key starting at or after a's start less tol: a's start only
    // grows along the run, so each cursor only moves forward.
    std::size_t cursor[3] = {near[0].first, near[1].first, near[2].first};
    for (std::size_t i = runs[r].first; i < runs[r].second; ++i) {
      const Key& a = keys[i];
      const double a_end = a.source_start + a.source_length + tol;
      bool found = false;
      for (int s = 0; s < 3 && !found; ++s) {
        std::size_t& b = cursor[s];
        while (b < near[s].second && keys[b].source_start < a.source_start - tol) ++b;
        for (std::size_t k = b; k < near[s].second && keys[k].source_start <= a_end; ++k)
          if (inside(keys[k], a) && keys[k].source_component == a.source_component &&
              std::abs(wrap_angle(keys[k].u - a.u)) <= a.w) {
            found = true;
            break;
          }
      }
      if (found) dominated[a.edge] = 1;
    }
  }
  for (std::size_t e = 0; e < g.edges().size(); ++e)
    if (dominated[e]) keep[e] = 0;
  return keep;
}

}  // namespace surecover
