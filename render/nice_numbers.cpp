// Purpose: round numbers.
#include "render/nice_numbers.h"

#include <cmath>
#include <cstdio>

namespace surecover::render {

double nice_step(double raw) {
  const double base = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * base >= raw * (1.0 - 1e-12)) return m * base;
  return 10.0 * base;
}

double nice_length(double limit) {
  const double base = std::pow(10.0, std::floor(std::log10(limit)));
  for (const double m : {5.0, 2.0, 1.0})
    if (m * base <= limit * (1.0 + 1e-12)) return m * base;
  return base;
}

std::string tick_label(double value, double step) {
  int decimals = 0;
  while (decimals < 6 && std::fabs(step * std::pow(10.0, decimals) - std::round(step * std::pow(10.0, decimals))) > 1e-9)
    ++decimals;
  if (std::fabs(value) < step * 1e-9) value = 0.0;
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

}  // namespace surecover::render
