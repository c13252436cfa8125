// Purpose: the one error type of the readers: one line naming the file, the line and
// column where known, and the field.
#pragma once

#include <stdexcept>
#include <string>

namespace surecover::io {

// what() is always one line: line breaks and other control characters in the message
// (e.g. a quoted YAML scalar or a WKT fragment echoed back) are replaced by spaces.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message);
  explicit InputError(const char* message);
};

// `text` with every control character (line breaks, tabs, NUL, DEL) replaced by a space and
// runs of them collapsed, trailing ones dropped: safe to print as one line.
std::string one_line(const std::string& text);

// "FILE:LINE:COLUMN: FIELD: MESSAGE", leaving out what is unknown (line <= 0, empty field).
std::string located_message(const std::string& file, int line, int column,
                            const std::string& field, const std::string& message);

}  // namespace surecover::io
