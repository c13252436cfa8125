// Purpose: the tour router's reverse delete (planner/plan/reverse_delete.h) on small
// coverage instances whose best drops are known: it ranks by the counts left after the
// drops before, keeps its budget exactly, charges each drop, breaks ties by index.
#include "planner/plan/reverse_delete.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <queue>
#include <random>
#include <vector>

namespace surecover {
namespace {

// Edges covering sets of samples: counts of the kept edges per sample.
struct Instance {
  std::vector<std::vector<int>> covers;  // per edge: its samples
  std::vector<double> metres;
  std::vector<int> counts;
  std::size_t asked = 0;      // unique counts asked for
  std::size_t overshoot = 0;  // how far above the limit an edge that passes it reports

  Instance(std::vector<std::vector<int>> c, std::vector<double> m, int samples)
      : covers(std::move(c)), metres(std::move(m)), counts(static_cast<std::size_t>(samples), 0) {
    for (const auto& edge : covers)
      for (const int s : edge) ++counts[static_cast<std::size_t>(s)];
  }
  DropCandidates candidates() {
    DropCandidates d;
    d.count = covers.size();
    d.unique = [this](std::size_t i, std::size_t limit) {
      std::size_t n = 0;
      for (const int s : covers[i]) n += counts[static_cast<std::size_t>(s)] == 1;
      ++asked;
      return n > limit ? limit + 1 + overshoot : n;  // any value above the limit will do
    };
    d.remove = [this](std::size_t i) {
      for (const int s : covers[i]) --counts[static_cast<std::size_t>(s)];
    };
    d.metres = [this](std::size_t i) { return metres[i]; };
    return d;
  }
};

std::vector<int> range(int from, int to) {
  std::vector<int> out;
  for (int s = from; s < to; ++s) out.push_back(s);
  return out;
}

TEST(ReverseDelete, RanksByTheCountsLeftAfterTheDropsBefore) {
  // A and B, 1 m each, both cover samples 0-9 and nothing else; C, 100 m, alone covers
  // 10-14. Ranked once, A and B (no unique sample each) come first: A goes free, then B
  // for all 10 samples of the budget, and C, worth 100 m, stays. Ranked again after A's
  // drop, B costs 10 samples per metre and C 0.05: C goes, and B no longer fits.
  Instance in({range(0, 10), range(0, 10), range(10, 15)}, {1.0, 1.0, 100.0}, 15);
  double budget = 10.0;
  const std::vector<char> dropped = reverse_delete(in.candidates(), budget, 0.0);
  EXPECT_EQ(dropped, (std::vector<char>{1, 0, 1}));
  EXPECT_DOUBLE_EQ(budget, 5.0);
  for (int s = 0; s < 10; ++s) EXPECT_EQ(in.counts[static_cast<std::size_t>(s)], 1) << s;  // B still covers them
}

TEST(ReverseDelete, KeepsTheBudgetExactlyAndChargesEachDrop) {
  // Five copies of one edge: each drop but the last costs no sample of its own.
  std::vector<std::vector<int>> covers(5, range(0, 4));
  for (const double charge : {0.0, 1.0, 2.0}) {
    for (const double start : {0.0, 1.0, 2.5, 3.0, 8.0}) {
      Instance in(covers, std::vector<double>(5, 2.0), 4);
      double budget = start;
      const std::vector<char> dropped = reverse_delete(in.candidates(), budget, charge);
      std::size_t drops = 0;
      for (const char d : dropped) drops += d != 0;
      // Charges: `charge` for each of the first four drops, 4 + charge for the last.
      std::size_t expected = 0;
      double spent = 0.0;
      while (expected < 4 && spent + charge <= start) spent += charge, ++expected;
      if (expected == 4 && spent + 4.0 + charge <= start) spent += 4.0 + charge, ++expected;
      EXPECT_EQ(drops, expected) << "charge " << charge << ", budget " << start;
      EXPECT_DOUBLE_EQ(budget, start - spent) << "charge " << charge << ", budget " << start;
      EXPECT_GE(budget, 0.0);
      // Whatever is dropped, every sample stays covered unless the budget paid for it.
      int lost = 0;
      for (const int c : in.counts) lost += c == 0;
      EXPECT_LE(static_cast<double>(lost) + charge * static_cast<double>(drops), start);
    }
  }
}

TEST(ReverseDelete, TiesGoToTheLowerIndex) {
  Instance in({range(0, 3), range(0, 3), range(0, 3)}, {5.0, 5.0, 5.0}, 3);
  double budget = 0.0;
  EXPECT_EQ(reverse_delete(in.candidates(), budget, 0.0), (std::vector<char>{1, 1, 0}));
}

TEST(ReverseDelete, LongerEdgesGoFirstForTheSameCharge) {
  // Each edge alone covers its two samples; the budget pays for two of the three.
  Instance in({range(0, 2), range(2, 4), range(4, 6)}, {1.0, 9.0, 4.0}, 6);
  double budget = 4.0;
  EXPECT_EQ(reverse_delete(in.candidates(), budget, 0.0), (std::vector<char>{0, 1, 1}));
  EXPECT_DOUBLE_EQ(budget, 0.0);
}

// The rule the header states, counting every edge exactly each time it is looked at: the
// oracle for the capped counts below.
std::vector<char> drops_counting_everything(Instance& in, double& budget, double charge) {
  struct Entry {
    double ratio;
    std::size_t unique, index;
    bool operator>(const Entry& o) const { return ratio != o.ratio ? ratio > o.ratio : index > o.index; }
  };
  const auto unique = [&](std::size_t i) {
    std::size_t n = 0;
    for (const int s : in.covers[i]) n += in.counts[static_cast<std::size_t>(s)] == 1;
    return n;
  };
  const auto entry = [&](std::size_t i, std::size_t u) {
    return Entry{(static_cast<double>(u) + charge) / in.metres[i], u, i};
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  for (std::size_t i = 0; i < in.covers.size(); ++i) queue.push(entry(i, unique(i)));
  std::vector<char> dropped(in.covers.size(), 0);
  while (!queue.empty()) {
    const Entry top = queue.top();
    queue.pop();
    const std::size_t u = unique(top.index);
    if (u != top.unique) {
      queue.push(entry(top.index, u));
      continue;
    }
    if (static_cast<double>(u) + charge > budget) continue;
    budget -= static_cast<double>(u) + charge;
    for (const int s : in.covers[top.index]) --in.counts[static_cast<std::size_t>(s)];
    dropped[top.index] = 1;
  }
  return dropped;
}

TEST(ReverseDelete, CountsNoFurtherThanTheBudgetAndDropsWhatExactCountsWould) {
  // Random instances: edges over 60 samples, budgets from none to most of them. The
  // capped counts (whatever an edge past the limit reports) drop exactly the edges that
  // exact counts drop, and leave the same budget; edges that can no longer fit are not
  // counted again.
  std::mt19937 rng(20261224);
  std::size_t asked_capped = 0, asked_exact_calls = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int samples = 60;
    const int edges = 1 + static_cast<int>(rng() % 14);
    std::vector<std::vector<int>> covers;
    std::vector<double> metres;
    for (int e = 0; e < edges; ++e) {
      const int from = static_cast<int>(rng() % samples);
      const int length = 1 + static_cast<int>(rng() % 20);
      covers.push_back(range(from, std::min(samples, from + length)));
      metres.push_back(0.5 + static_cast<double>(rng() % 40) / 4.0);
    }
    const double start = static_cast<double>(rng() % 30) + (rng() % 2 ? 0.5 : 0.0);
    const double charge = static_cast<double>(rng() % 3);
    Instance exact(covers, metres, samples);
    double exact_budget = start;
    const std::vector<char> expected = drops_counting_everything(exact, exact_budget, charge);
    for (const std::size_t overshoot : {std::size_t{0}, std::size_t{1000}}) {
      Instance capped(covers, metres, samples);
      capped.overshoot = overshoot;
      double budget = start;
      EXPECT_EQ(reverse_delete(capped.candidates(), budget, charge), expected) << "trial " << trial;
      EXPECT_DOUBLE_EQ(budget, exact_budget) << "trial " << trial;
      EXPECT_EQ(capped.counts, exact.counts) << "trial " << trial;
      if (overshoot == 0) asked_capped += capped.asked;
    }
    asked_exact_calls += 2 * covers.size();  // at least: once ranked, once checked
  }
  EXPECT_LT(asked_capped, asked_exact_calls);
}

TEST(ReverseDelete, NothingToDrop) {
  Instance in({}, {}, 0);
  double budget = 3.0;
  EXPECT_TRUE(reverse_delete(in.candidates(), budget, 1.0).empty());
  EXPECT_DOUBLE_EQ(budget, 3.0);
}

}  // namespace
}  // namespace surecover
