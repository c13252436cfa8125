// Purpose: the tool's version: as `git describe` saw it when it was built, and the
// package's release number (CMake's project version).
#pragma once

#include <string>

namespace surecover::batch {

// `git describe --always --dirty --tags` of the source tree at build time (what manifests
// record), or package_version() when the tree is not a git checkout.
std::string tool_version();

// The release number of the package ("MAJOR.MINOR.PATCH", CMakeLists.txt's project()).
std::string package_version();

}  // namespace surecover::batch
