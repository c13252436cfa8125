// Purpose: the tour router's reverse delete: which chosen edges to drop again, cheapest
// coverage per metre first, within a budget of coverage samples.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

namespace surecover {

// What the reverse delete asks of the coverage of the chosen set.
struct DropCandidates {
  std::size_t count = 0;                          // chosen edges, 0 .. count - 1
  // Samples only i covers among those kept, exact up to the second argument (any value
  // above it: more than it).
  std::function<std::size_t(std::size_t, std::size_t)> unique;
  std::function<void(std::size_t)> remove;         // i is dropped: its samples no longer count
  std::function<double(std::size_t)> metres;       // what keeping i costs, > 0
};

// Drops chosen edges one at a time, always the one whose charge (its unique samples plus
// `charge_per_drop`) per metre is least *now*, while the charges stay within `budget`
// samples; returns which were dropped and leaves what is left in `budget`. A drop only
// raises the others' unique counts, so an edge is ranked again (lazily) when its count has
// changed since it was ranked, and one that does not fit the budget never will (so it is
// not counted again, nor further than the budget allows). Ties go to the lower index.
// Deterministic.
std::vector<char> reverse_delete(const DropCandidates& candidates, double& budget, double charge_per_drop);

}  // namespace surecover
