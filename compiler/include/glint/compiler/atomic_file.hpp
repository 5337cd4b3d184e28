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

// A unique temporary name beside `path`: `.<name>.glint-tmp-<pid>-...`.
std::filesystem::path temporary_sibling(const std::filesystem::path& path);

// Removes temporaries in `dir` left by processes that no longer run (a kill
// mid-write); `name_prefix` limits it to one target's temporaries.
void remove_stale_temporaries(const std::filesystem::path& dir, const std::string& name_prefix = "");

}  // namespace glint
