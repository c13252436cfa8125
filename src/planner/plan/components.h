// Purpose: the strongly connected components of the segment graph with their sizes, and
// the order in which start candidates are tried (larger components first).
#pragma once

#include "planner/graph/segment_graph.h"

#include <vector>

namespace surecover {

class GraphComponents {
 public:
  explicit GraphComponents(const SegmentGraph& graph);

  int count() const { return count_; }
  int of(int node) const { return of_[static_cast<std::size_t>(node)]; }
  std::size_t size(int component) const { return size_[static_cast<std::size_t>(component)]; }
  std::size_t size_of_node(int node) const { return size(of(node)); }
  // Lowest node index of a component.
  int first_node(int component) const { return first_[static_cast<std::size_t>(component)]; }
  // Strict order of nodes by the size of their component (larger first), then by index.
  bool larger(int a, int b) const;

 private:
  int count_ = 0;
  std::vector<int> of_;
  std::vector<std::size_t> size_;
  std::vector<int> first_;
};

}  // namespace surecover
