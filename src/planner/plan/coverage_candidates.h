// Purpose: which edges the tour router chooses from for coverage: one edge stands for the
// edges that cover what it covers but slivers (nearly equal headings from one source to one
// face; the same heading from a source holding a shorter one).
#pragma once

#include "planner/graph/segment_graph.h"
#include "planner/plan/route_graph.h"

#include <vector>

namespace surecover {

// Headings within this many radians of an edge's sweep the same band but for slivers at
// most `sliver` metres wide where it lands: `width`, or less for an edge longer than
// `sliver` / `width` (`length`: the edge's, metres).
double sweep_width(double width, double sliver, double length);

// The edges worth choosing from for coverage. Two kinds cover nothing another one misses
// but slivers at most `sliver` metres wide:
//  - edges from one source to one face whose headings lie within sweep_width(width,
//    sliver, length) radians of each other sweep the same band: the one landing in the
//    shortest node stands for all;
//  - an edge whose source holds a shorter node's segment that has an edge to the same face
//    with a heading that close: fewer possible starts only enlarge what is certainly
//    covered (Theorem 1), so the shorter source's edge covers at least as much.
// Only edges with allowed[e] are kept or stand for others, and only for edges of the same
// component (component[source]).
// The others stay in the graph for travelling.
std::vector<char> coverage_candidates(const SegmentGraph& g, const EdgeMeasures& measures, double width,
                                      double sliver, const std::vector<char>& allowed,
                                      const std::vector<int>& component);

}  // namespace surecover
