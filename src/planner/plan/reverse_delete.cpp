// Purpose: the tour router's reverse delete (a lazy priority queue over charges per metre).
#include "planner/plan/reverse_delete.h"

#include <queue>

namespace surecover {

std::vector<char> reverse_delete(const DropCandidates& c, double& budget, double charge_per_drop) {
  struct Entry {
    double ratio;        // charge per metre when ranked
    std::size_t unique;  // unique samples when ranked
    std::size_t index;
    bool operator>(const Entry& o) const { return ratio != o.ratio ? ratio > o.ratio : index > o.index; }
  };
  const auto entry = [&](std::size_t i, std::size_t unique) {
    return Entry{(static_cast<double>(unique) + charge_per_drop) / c.metres(i), unique, i};
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  for (std::size_t i = 0; i < c.count; ++i) queue.push(entry(i, c.unique(i)));
  std::vector<char> dropped(c.count, 0);
  while (!queue.empty()) {
    const Entry top = queue.top();
    queue.pop();
    const std::size_t unique = c.unique(top.index);
    if (unique != top.unique) {  // raised by a drop since it was ranked
      queue.push(entry(top.index, unique));
      continue;
    }
    const double charge = static_cast<double>(unique) + charge_per_drop;
    if (charge > budget) continue;
    budget -= charge;
    c.remove(top.index);
    dropped[top.index] = 1;
  }
  return dropped;
}

}  // namespace surecover
