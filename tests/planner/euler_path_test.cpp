// Purpose: the ranked Euler path (planner/plan/euler_path.h): on random balanced
// multigraphs it is a path from start to end using every arc once; it leaves each node by
// its lowest-ranked arc when it can; unbalanced or stranded arcs give no path.
#include "planner/plan/euler_path.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <random>
#include <string>
#include <vector>

namespace surecover {
namespace {

// Empty when `path` walks every arc once from `start` to `end`; else what is wrong.
std::string check_path(const std::vector<RankedArc>& arcs, const std::vector<int>& path, int start, int end) {
  if (path.size() != arcs.size()) return "uses " + std::to_string(path.size()) + " of " + std::to_string(arcs.size()) + " arcs";
  std::vector<char> used(arcs.size(), 0);
  int at = start;
  for (const int a : path) {
    if (a < 0 || static_cast<std::size_t>(a) >= arcs.size() || used[static_cast<std::size_t>(a)]) return "arc " + std::to_string(a) + " twice or unknown";
    used[static_cast<std::size_t>(a)] = 1;
    if (arcs[static_cast<std::size_t>(a)].tail != at) return "arc " + std::to_string(a) + " does not leave from " + std::to_string(at);
    at = arcs[static_cast<std::size_t>(a)].head;
  }
  return at == end ? "" : "ends at " + std::to_string(at);
}

TEST(RankedEulerPath, TakesTheLowestRankFirstWhereItMay) {
  // Two loops at node 0 (0 -> 1 -> 0 and 0 -> 2 -> 0), the second ranked first.
  const std::vector<RankedArc> arcs{{0, 1, 5}, {1, 0, 5}, {0, 2, 1}, {2, 0, 1}};
  EXPECT_EQ(ranked_euler_path(3, arcs, 0, 0), (std::vector<int>{2, 3, 0, 1}));
  // From 0 to 3: 0 -> 3 is ranked first but is the last way into 3, so the loop comes first.
  const std::vector<RankedArc> path{{0, 3, 0}, {0, 1, 7}, {1, 0, 7}};
  EXPECT_EQ(ranked_euler_path(4, path, 0, 3), (std::vector<int>{1, 2, 0}));
}

TEST(RankedEulerPath, RandomBalancedMultigraphsAreWalkedWhole) {
  std::mt19937 random(1224);
  for (int trial = 0; trial < 500; ++trial) {
    const int n = std::uniform_int_distribution<int>(1, 9)(random);
    std::uniform_int_distribution<int> node(0, n - 1);
    std::uniform_int_distribution<long long> rank(0, 20);
    // A random closed walk is balanced and connected; then cut it open at a random point
    // (drop one arc) for a path from that arc's head to its tail.
    std::vector<RankedArc> arcs;
    const int length = std::uniform_int_distribution<int>(1, 40)(random);
    int at = node(random);
    const int first = at;
    for (int k = 0; k + 1 < length; ++k) {
      const int next = node(random);
      arcs.push_back({at, next, rank(random)});
      at = next;
    }
    arcs.push_back({at, first, rank(random)});
    int start = first, end = first;
    if (trial % 2 == 1) {
      const auto cut = std::uniform_int_distribution<std::size_t>(0, arcs.size() - 1)(random);
      start = arcs[cut].head;
      end = arcs[cut].tail;
      arcs.erase(arcs.begin() + static_cast<std::ptrdiff_t>(cut));
    }
    std::shuffle(arcs.begin(), arcs.end(), random);
    const std::vector<int> path = ranked_euler_path(n, arcs, start, end);
    ASSERT_EQ(check_path(arcs, path, start, end), "") << "trial " << trial;
  }
}

TEST(RankedEulerPath, NoPathForUnbalancedOrStrandedArcs) {
  EXPECT_TRUE(ranked_euler_path(3, {{0, 1, 0}, {1, 2, 0}}, 0, 1).empty());          // 2 has an extra arc in
  EXPECT_TRUE(ranked_euler_path(4, {{0, 1, 0}, {2, 3, 0}, {3, 2, 0}}, 0, 1).empty()); // a loop apart
  EXPECT_TRUE(ranked_euler_path(2, {{0, 1, 0}}, 0, 5).empty());                      // no such node
  EXPECT_EQ(ranked_euler_path(2, {}, 1, 1), std::vector<int>{});                   // nothing to walk
  EXPECT_EQ(ranked_euler_path(2, {{0, 1, 3}}, 0, 1), std::vector<int>{0});
}

}  // namespace
}  // namespace surecover
