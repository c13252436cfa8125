// Purpose: located one-line errors for the YAML readers (yaml-cpp marks -> FILE:LINE:COL),
// and reading the one document of a YAML file.
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>

namespace surecover::io {

// yaml-cpp marks are 0-based (-1: unknown); messages are 1-based (0: left out).
inline int line_of(const YAML::Mark& mark) { return mark.line >= 0 ? mark.line + 1 : 0; }
inline int column_of(const YAML::Mark& mark) { return mark.column >= 0 ? mark.column + 1 : 0; }

// Throws InputError "ORIGIN:LINE:COL: FIELD: MESSAGE" at `node`'s position.
[[noreturn]] void fail_at(const std::string& origin, const YAML::Node& node, const std::string& field,
                          const std::string& message);

// The only document of `text`; nullopt when there is none (empty text, only comments).
// Throws YAML::Exception for malformed YAML and InputError "ORIGIN:LINE:COL: expected one
// YAML document ..." at the start of a second one. Use it instead of YAML::LoadAll, which in
// yaml-cpp 0.7 never returns on some malformed text (e.g. a line starting with ','): it keeps
// adding empty documents until memory runs out (jbeder/yaml-cpp#1319, fixed in 0.8.1).
std::optional<YAML::Node> load_one_document(const std::string& text, const std::string& origin);

}  // namespace surecover::io
