// Purpose: the tour router's reverse delete (planner/plan/reverse_delete.h) on small
// coverage instances whose best drops are known: it ranks by the counts left after the
// drops before, keeps its budget exactly, charges each drop, breaks ties by index.
#include "planner/plan/reverse_delete.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <vector>

namespace surecover {
namespace {

// Edges covering sets of samples: counts of the kept edges per sample.
struct Instance {
  std::vector<std::vector<int>> covers;  // per edge: its samples
  std::vector<double> metres;
  std::vector<int> counts;

  Instance(std::vector<std::vector<int>> c, std::vector<double> m, int samples)
      : covers(std::move(c)), metres(std::move(m)), counts(static_cast<std::size_t>(samples), 0) {
    for (const auto& edge : covers)
      for (const int s : edge) ++counts[static_cast<std::size_t>(s)];
  }
  DropCandidates candidates() {
    DropCandidates d;
    d.count = covers.size();
    d.unique = [this](std::size_t i) {
      std::size_t n = 0;
      for (const int s : covers[i]) n += counts[static_cast<std::size_t>(s)] == 1;
      return n;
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

TEST(ReverseDelete, NothingToDrop) {
  Instance in({}, {}, 0);
  double budget = 3.0;
  EXPECT_TRUE(reverse_delete(in.candidates(), budget, 1.0).empty());
  EXPECT_DOUBLE_EQ(budget, 3.0);
}

}  // namespace
}  // namespace surecover
