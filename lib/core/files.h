// Atomic result files: every file of a run is written to a temporary file in
// the same directory, flushed, and renamed over its final name, so a reader
// (or a crash) never sees a half-written file.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace tadell {

// Writes `content` to `path` atomically (temporary file, fsync, rename).
// Throws std::runtime_error naming the path on failure.
void WriteFileAtomic(const std::filesystem::path& path, std::string_view content);

// Reads a whole file; throws InputError naming the path when it cannot.
std::string ReadFile(const std::filesystem::path& path);

}  // namespace tadell
