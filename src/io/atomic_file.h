// Purpose: atomic file writes: readers see the old file or the whole new one, never a
// partial write.
#pragma once

#include <filesystem>
#include <string_view>

namespace surecover::io {

// Writes `content` to a temporary file beside `path`, flushes it, then renames it over
// `path`. Throws InputError naming the file when anything fails (the temporary is removed).
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

// Reads a whole file; throws InputError naming the file when it cannot be read.
std::string read_file(const std::filesystem::path& path);

}  // namespace surecover::io
