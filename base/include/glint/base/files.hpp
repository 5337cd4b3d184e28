// Reading input files: one function for every file glint reads whole (scene
// files, material sources, cache entries, package files), so none of them
// blocks on a FIFO or reads a device or directory as if it were a file.
#pragma once

#include <filesystem>
#include <cstdint>
#include <optional>
#include <string>

namespace glint {

// A whole regular file (binary-safe), or nothing: missing, unreadable, or
// not a regular file (a directory, FIFO or device is refused without
// blocking).
std::optional<std::string> read_file_bytes(const std::filesystem::path& path);

// The same with the reason when there are no bytes, for the message: "does
// not exist", "is a directory", "is a FIFO", "is a character device", "is
// a block device", "is a socket", "is N bytes, more than the limit of M",
// or "cannot be read: <errno text>". The file is opened without blocking
// and checked with fstat before a byte is read, so a FIFO or a device named
// as an input can neither hang nor stream forever.
struct FileBytes {
  std::optional<std::string> bytes;
  std::string problem;
};
FileBytes read_regular_file(const std::filesystem::path& path, uintmax_t max_bytes = UINTMAX_MAX);

// What a path is, for a message that names a non-file input ("a directory",
// "a FIFO", ...); "" for a regular file or a path that does not exist.
std::string file_kind_problem(const std::filesystem::path& path);

}  // namespace glint
