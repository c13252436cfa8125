// Purpose: the tool's version as `git describe` saw it when it was built.
#pragma once

#include <string>

namespace surecover::batch {

std::string tool_version();

}  // namespace surecover::batch
