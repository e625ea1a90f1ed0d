// Atomic result files: every file of a run is written to a temporary file in
// the same directory, flushed, and renamed over its final name, so a reader
// (or a crash) never sees a half-written file.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace tadell {

// Writes `content` to `path` atomically (temporary file, fsync, rename).
// Throws std::runtime_error naming the path and the cause on failure, and
// leaves no temporary file behind.
void WriteFileAtomic(const std::filesystem::path& path, std::string_view content);

// Writes a small status file (meta.json) so that it is recorded whenever the
// disk allows: atomically if it can, else, when the temporary file cannot be
// written (a full disk) and the file exists, in place (truncate and write: a
// file of a few KB fits in the space its old content frees). An in-place
// write that fails part way can leave the file incomplete, so it is the
// fallback, not the rule. Throws std::runtime_error naming both failures
// when neither works.
void WriteStatusFile(const std::filesystem::path& path, std::string_view content);

// Reads a whole file; throws InputError naming the path and the cause (no
// such file, a directory, unreadable) when it cannot.
std::string ReadFile(const std::filesystem::path& path);

}  // namespace tadell
