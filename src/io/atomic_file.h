// Purpose: atomic file writes: readers see the old file or the whole new one, never a
// partial write.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace surecover::io {

// Writes `content` to a temporary file beside `path`, flushes it, then renames it over
// `path`. Throws InputError naming the file when anything fails (the temporary is removed).
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

// Several files as one step: writes and flushes every temporary first, then renames them
// all into place. When a write fails (disk full, unwritable folder) no file is replaced and
// the temporaries are removed; only a crash between the renames can leave a mix of old and
// new files. Throws InputError naming the file that failed.
void write_files_atomically(const std::vector<std::pair<std::filesystem::path, std::string>>& files);

// Reads a whole file; throws InputError naming the file when it cannot be read.
std::string read_file(const std::filesystem::path& path);

}  // namespace surecover::io
