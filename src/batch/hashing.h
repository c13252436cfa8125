// Purpose: content hashes for manifests and resume checks (SHA-256 from OpenSSL).
#pragma once

#include <string>
#include <string_view>

namespace surecover::batch {

// Lower-case hexadecimal SHA-256 of `data`.
std::string sha256_hex(std::string_view data);

}  // namespace surecover::batch
