// Purpose: round-trip formatting of doubles.
#include "io/number_format.h"

#include <charconv>

namespace surecover::io {

std::string format_double(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

}  // namespace surecover::io
