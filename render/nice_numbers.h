// Purpose: round numbers for axes and scale bars, and their labels.
#pragma once

#include <string>

namespace surecover::render {

// Smallest of 1, 2, 2.5, 5 x 10^k that is >= raw (raw > 0): a tick step.
double nice_step(double raw);
// Largest of 1, 2, 5 x 10^k that is <= limit (limit > 0): a scale-bar length.
double nice_length(double limit);
// `value` with as many decimals as `step` needs ("0.5", "2", "0.25"), no "-0".
std::string tick_label(double value, double step);

}  // namespace surecover::render
