// Purpose: the secant search of prefix_search.h.
#include "planner/plan/prefix_search.h"

#include <cmath>

namespace surecover {

std::size_t longest_fitting_prefix(std::size_t count, double full, double budget,
                                   const std::function<double(std::size_t)>& length) {
  std::size_t fit = 0, over = count;  // length(fit) <= budget < length(over)
  // The last two prefixes asked and their lengths, for the secant.
  double k1 = 0.0, l1 = 0.0, k2 = static_cast<double>(count), l2 = full;
  int slow = 0;  // guesses in a row that did not halve the bracket
  while (over - fit > 1) {
    const std::size_t bracket = over - fit;
    std::size_t k = fit + bracket / 2;
    if (slow < 2 && l2 != l1) {
      const double guess = std::floor(k2 + (budget - l2) * (k2 - k1) / (l2 - l1));
      if (!(guess > static_cast<double>(fit))) k = fit + 1;  // NaN too
      else if (!(guess < static_cast<double>(over))) k = over - 1;
      else k = static_cast<std::size_t>(guess);
    }
    const double l = length(k);
    if (l <= budget) fit = k;
    else over = k;
    k1 = k2, l1 = l2, k2 = static_cast<double>(k), l2 = l;
    slow = over - fit > (bracket + 1) / 2 ? slow + 1 : 0;
  }
  return fit;
}

}  // namespace surecover
