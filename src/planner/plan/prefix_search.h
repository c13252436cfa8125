// Purpose: the longest prefix of a list whose length fits a budget, found in few
// evaluations when each costs much (the tour router's --max-length: one evaluation is a
// rural postman walk of the prefix, a min-cost flow or more).
#pragma once

#include <cstddef>
#include <functional>

namespace surecover {

// The largest k in [0, count) with length(k) <= budget, where length(0) is taken to fit
// (it is never asked) and length(count) = full > budget is known. length(k), for k in
// [1, count), is the caller's (metres, or any unit of the budget). Each k asked lies
// between the largest k found to fit so far and the smallest found not to, so the last
// fitting k asked is the answer (when it is not 0): the caller may keep what it computed
// for it.
//
// Guesses come from the secant through the last two lengths (length(0) counted as 0),
// kept inside the bracket between the largest k known to fit and the smallest known not
// to; two guesses in a row that do not halve the bracket are followed by a bisection. The
// answer is bisection's wherever length grows with k (then k is the one prefix that fits
// while k + 1 does not); otherwise it is some k that fits with k + 1 not fitting. At worst
// three times bisection's evaluations (plus two), a handful where length is near linear
// in k (maze at 1 degree, 1,816 chosen edges, budgets of 2 to 15 km: 4 to 7 walks, against
// 12 for bisection and the walk of its answer).
std::size_t longest_fitting_prefix(std::size_t count, double full, double budget,
                                   const std::function<double(std::size_t)>& length);

}  // namespace surecover
