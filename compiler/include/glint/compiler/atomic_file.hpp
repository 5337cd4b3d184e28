// Crash-safe file output: write a temporary beside the target, then rename.
// A reader never sees a half-written file, and a kill leaves at most a
// temporary that the next run ignores.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace glint {

// Writes `bytes` to `path` atomically. On failure returns false and sets
// `error`; the destination is untouched.
bool write_file_atomic(const std::filesystem::path& path, std::string_view bytes, std::string& error);

// A unique temporary name beside `path` (pid, thread and a counter).
std::filesystem::path temporary_sibling(const std::filesystem::path& path);

}  // namespace glint
