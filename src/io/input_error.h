// Purpose: the one error type of the readers: one line naming the file, the line and
// column where known, and the field.
#pragma once

#include <stdexcept>
#include <string>

namespace surecover::io {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "FILE:LINE:COLUMN: FIELD: MESSAGE", leaving out what is unknown (line <= 0, empty field).
std::string located_message(const std::string& file, int line, int column,
                            const std::string& field, const std::string& message);

}  // namespace surecover::io
