// Purpose: the ranked Euler path (euler_path.h).
#include "planner/plan/euler_path.h"

#include <algorithm>
#include <cstddef>
#include <queue>
#include <tuple>

namespace surecover {

std::vector<int> ranked_euler_path(int nodes, const std::vector<RankedArc>& arcs, int start, int end) {
  const auto n = static_cast<std::size_t>(nodes);
  if (start < 0 || end < 0 || start >= nodes || end >= nodes) return {};
  std::vector<long long> balance(n, 0);
  std::vector<std::vector<int>> out(n), in(n);
  for (std::size_t a = 0; a < arcs.size(); ++a) {
    const RankedArc& arc = arcs[a];
    if (arc.tail < 0 || arc.head < 0 || arc.tail >= nodes || arc.head >= nodes) return {};
    ++balance[static_cast<std::size_t>(arc.tail)];
    --balance[static_cast<std::size_t>(arc.head)];
    out[static_cast<std::size_t>(arc.tail)].push_back(static_cast<int>(a));
    in[static_cast<std::size_t>(arc.head)].push_back(static_cast<int>(a));
  }
  for (std::size_t v = 0; v < n; ++v) {
    const long long wanted = start == end ? 0 : (static_cast<int>(v) == start) - (static_cast<int>(v) == end);
    if (balance[v] != wanted) return {};
  }
  // The last exits: a tree into `end`, grown backwards from it, each node joined by the
  // arc of highest rank (latest index on ties) into what the tree already holds.
  constexpr int kNone = -1;
  std::vector<int> last(n, kNone);
  std::vector<char> in_tree(n, 0);
  const auto later = [&](int a, int b) {  // whether arc a should come after arc b
    return std::tie(arcs[static_cast<std::size_t>(a)].rank, a) > std::tie(arcs[static_cast<std::size_t>(b)].rank, b);
  };
  const auto less_late = [&](int a, int b) { return later(b, a); };  // max-heap of lateness
  std::priority_queue<int, std::vector<int>, decltype(less_late)> frontier(less_late);
  in_tree[static_cast<std::size_t>(end)] = 1;
  for (const int a : in[static_cast<std::size_t>(end)]) frontier.push(a);
  while (!frontier.empty()) {
    const int a = frontier.top();
    frontier.pop();
    const auto v = static_cast<std::size_t>(arcs[static_cast<std::size_t>(a)].tail);
    if (in_tree[v]) continue;
    in_tree[v] = 1;
    last[v] = a;
    for (const int b : in[v]) frontier.push(b);
  }
  for (std::size_t v = 0; v < n; ++v)
    if (!out[v].empty() && !in_tree[v]) return {};  // arcs that never lead to `end`
  // Each node's other exits, lowest rank first.
  for (std::size_t v = 0; v < n; ++v) {
    auto& exits = out[v];
    exits.erase(std::remove(exits.begin(), exits.end(), last[v]), exits.end());
    std::sort(exits.begin(), exits.end(), [&](int a, int b) { return later(b, a); });
  }
  std::vector<std::size_t> next(n, 0);
  std::vector<char> last_taken(n, 0);
  std::vector<int> path;
  path.reserve(arcs.size());
  for (auto v = static_cast<std::size_t>(start);;) {
    int a = kNone;
    if (next[v] < out[v].size()) a = out[v][next[v]++];
    else if (last[v] != kNone && !last_taken[v]) a = last[v], last_taken[v] = 1;
    if (a == kNone) break;
    path.push_back(a);
    v = static_cast<std::size_t>(arcs[static_cast<std::size_t>(a)].head);
  }
  if (path.size() != arcs.size()) return {};  // cannot happen for balanced arcs all leading to `end`
  return path;
}

}  // namespace surecover
