// Purpose: formatting of located error messages.
#include "io/input_error.h"

#include <sstream>

namespace surecover::io {

std::string located_message(const std::string& file, int line, int column,
                            const std::string& field, const std::string& message) {
  std::ostringstream out;
  out << file;
  if (line > 0) {
    out << ':' << line;
    if (column > 0) out << ':' << column;
  }
  out << ": ";
  if (!field.empty()) out << field << ": ";
  out << message;
  return out.str();
}

}  // namespace surecover::io
