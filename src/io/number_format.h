// Purpose: shortest decimal text that reads back to the same double (std::to_chars).
#pragma once

#include <string>

namespace surecover::io {

std::string format_double(double value);

}  // namespace surecover::io
