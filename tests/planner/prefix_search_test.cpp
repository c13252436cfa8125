// Purpose: the tour router's budget search (planner/plan/prefix_search.h) against brute
// force: the same prefix as bisection wherever lengths grow with the prefix, a valid
// boundary where they do not, few evaluations where lengths are near linear, never one
// outside [1, count).
#include "planner/plan/prefix_search.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <random>
#include <set>
#include <vector>

namespace surecover {
namespace {

// Lengths of the prefixes 0 .. count (length[0] is what "no edge" would cost), asked
// through longest_fitting_prefix, which may ask each k in [1, count) only.
struct Lengths {
  std::vector<double> of;
  std::size_t asked = 0;
  std::set<std::size_t> keys;
  std::size_t last_fit = 0;  // the last k asked whose length fitted

  std::size_t search(double budget) {
    asked = 0;
    keys.clear();
    last_fit = 0;
    const std::size_t count = of.size() - 1;
    const std::size_t k = longest_fitting_prefix(count, of.back(), budget, [&](std::size_t i) {
      EXPECT_GE(i, 1u);
      EXPECT_LT(i, count);
      ++asked;
      keys.insert(i);
      if (of[i] <= budget) last_fit = i;
      return of[i];
    });
    // What the router keeps: the walk of the last fitting prefix asked is the answer's.
    EXPECT_EQ(last_fit, k);
    return k;
  }
  // The largest k < count with of[k] <= budget (0 when none).
  std::size_t brute_force(double budget) const {
    std::size_t best = 0;
    for (std::size_t k = 1; k + 1 < of.size(); ++k)
      if (of[k] <= budget) best = k;
    return best;
  }
};

// Two guesses that do not halve the bracket, then a bisection that does.
std::size_t worst_case_bound(std::size_t count) {
  return 3 * static_cast<std::size_t>(std::ceil(std::log2(static_cast<double>(count) + 1.0))) + 2;
}

TEST(PrefixSearch, NoPrefixToAskForGivesNone) {
  for (const std::size_t count : {0u, 1u}) {
    std::size_t asked = 0;
    EXPECT_EQ(longest_fitting_prefix(count, 10.0, 5.0, [&](std::size_t) { return ++asked, 0.0; }), 0u);
    EXPECT_EQ(asked, 0u);
  }
}

TEST(PrefixSearch, NearLinearLengthsTakeAHandfulOfWalks) {
  // Walks about 10 m per edge with a few metres of noise and a fixed part (the transitions):
  // the maze at 1 degree's prefixes look like this.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> noise(-3.0, 3.0), offset(0.0, 50.0);
  for (int trial = 0; trial < 200; ++trial) {
    Lengths l;
    const std::size_t count = 100 + static_cast<std::size_t>(trial) * 37;
    const double base = offset(random);
    l.of.push_back(0.0);
    for (std::size_t k = 1; k <= count; ++k) l.of.push_back(base + 10.0 * static_cast<double>(k) + noise(random));
    for (const double share : {0.05, 0.3, 0.7, 0.97}) {
      const double budget = share * l.of.back();
      ASSERT_EQ(l.search(budget), l.brute_force(budget)) << trial << " " << share;
      EXPECT_LE(l.asked, 8u) << trial << " " << share;
    }
  }
}

TEST(PrefixSearch, GrowingLengthsGiveBisectionsPrefix) {
  // Cumulative sums of increments from 0.01 to 1000 m: steps and plateaus the secant
  // misjudges, so the bisection safeguard is what bounds the evaluations.
  std::mt19937 random(11);
  std::lognormal_distribution<double> increment(0.0, 2.5);
  for (int trial = 0; trial < 300; ++trial) {
    Lengths l;
    const std::size_t count = 2 + static_cast<std::size_t>(random() % 3000);
    l.of.push_back(0.0);
    for (std::size_t k = 1; k <= count; ++k) l.of.push_back(l.of.back() + increment(random));
    std::uniform_real_distribution<double> budget_of(0.0, l.of.back());
    for (int b = 0; b < 5; ++b) {
      const double budget = b == 0 ? l.of[count - 1] : budget_of(random);  // the first: all but the last fit
      ASSERT_EQ(l.search(budget), l.brute_force(budget)) << trial << " " << budget;
      EXPECT_LE(l.asked, worst_case_bound(count)) << trial << " " << count;
    }
  }
}

TEST(PrefixSearch, WhereLengthsFallTooItEndsOnABoundary) {
  // A prefix's walk may be shorter than a shorter prefix's (other deadheads): the answer
  // fits and the next prefix does not (or is the whole list, known not to fit).
  std::mt19937 random(13);
  std::uniform_real_distribution<double> step(-8.0, 12.0);
  for (int trial = 0; trial < 300; ++trial) {
    Lengths l;
    const std::size_t count = 2 + static_cast<std::size_t>(random() % 2000);
    l.of.push_back(0.0);
    for (std::size_t k = 1; k <= count; ++k) l.of.push_back(std::max(0.0, l.of.back() + step(random)));
    const double budget = 0.5 * l.of.back();
    if (!(l.of.back() > budget)) continue;
    const std::size_t k = l.search(budget);
    if (k > 0) {
      EXPECT_LE(l.of[k], budget) << trial;
    }
    if (k + 1 < count) {
      EXPECT_GT(l.of[k + 1], budget) << trial;
    }
    EXPECT_LE(l.asked, worst_case_bound(count)) << trial;
  }
}

}  // namespace
}  // namespace surecover
