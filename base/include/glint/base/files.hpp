// Reading input files: one function for every file glint reads whole (scene
// files, material sources, cache entries, package files), so none of them
// blocks on a FIFO or reads a device or directory as if it were a file.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace glint {

// A whole regular file (binary-safe), or nothing: missing, unreadable, or
// not a regular file (a directory, FIFO or device is refused without
// blocking).
std::optional<std::string> read_file_bytes(const std::filesystem::path& path);

}  // namespace glint
