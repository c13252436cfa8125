// Purpose: the tour router's reverse delete (a lazy priority queue over charges per metre).
#include "planner/plan/reverse_delete.h"

#include <cmath>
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
  // Unique counts only rise and the budget only falls: an edge whose count does not fit
  // now never will, and counting past what fits tells nothing.
  const auto fits = [&](std::size_t unique) { return static_cast<double>(unique) + charge_per_drop <= budget; };
  const auto limit = [&] {
    const double room = std::floor(budget - charge_per_drop);
    return room < 0.0 ? std::size_t{0} : static_cast<std::size_t>(room);
  };
  std::vector<char> dropped(c.count, 0);
  if (budget < charge_per_drop) return dropped;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  for (std::size_t i = 0; i < c.count; ++i)
    if (const std::size_t unique = c.unique(i, limit()); fits(unique)) queue.push(entry(i, unique));
  while (!queue.empty()) {
    const Entry top = queue.top();
    queue.pop();
    if (!fits(top.unique)) continue;
    const std::size_t unique = c.unique(top.index, limit());
    if (unique != top.unique) {  // raised by a drop since it was ranked
      if (fits(unique)) queue.push(entry(top.index, unique));
      continue;
    }
    budget -= static_cast<double>(unique) + charge_per_drop;
    c.remove(top.index);
    dropped[top.index] = 1;
  }
  return dropped;
}

}  // namespace surecover
