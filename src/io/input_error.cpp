// Purpose: formatting of located, one-line error messages.
#include "io/input_error.h"

#include <sstream>

namespace surecover::io {

std::string one_line(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  bool pending_space = false;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      pending_space = !out.empty();
      continue;
    }
    if (pending_space && c != ' ') out += ' ';
    pending_space = false;
    out += c;
  }
  return out;
}

InputError::InputError(const std::string& message) : std::runtime_error(one_line(message)) {}
InputError::InputError(const char* message) : InputError(std::string(message)) {}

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
