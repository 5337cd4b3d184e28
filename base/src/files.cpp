#include "glint/base/files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace glint {

namespace {

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "is a directory";
  if (S_ISFIFO(mode)) return "is a FIFO";
  if (S_ISCHR(mode)) return "is a character device";
  if (S_ISBLK(mode)) return "is a block device";
  if (S_ISSOCK(mode)) return "is a socket";
  return S_ISREG(mode) ? "" : "is not a regular file";
}

}  // namespace

FileBytes read_regular_file(const std::filesystem::path& path, uintmax_t max_bytes) {
  FileBytes out;
  // One open, one fstat and one read of the whole file into a string of its
  // size: a warm compile reads every cache entry and package file this way,
  // and an ifstream copied through a stringbuf cost more than the work.
  // O_NONBLOCK: a FIFO or device named as input must not block the open.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) {
    const int e = errno;
    out.problem = e == ENOENT ? "does not exist" : std::string("cannot be read: ") + std::strerror(e);
    return out;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    out.problem = std::string("cannot be read: ") + std::strerror(errno);
    return ::close(fd), out;
  }
  if (!S_ISREG(st.st_mode)) return out.problem = kind_of(st.st_mode), ::close(fd), out;
  if (uintmax_t(st.st_size) > max_bytes) {
    out.problem = "is " + std::to_string(st.st_size) + " bytes, more than the limit of " + std::to_string(max_bytes);
    return ::close(fd), out;
  }
  // One byte of room past the size, so the read that finds the end needs no
  // reallocation; a file that grew since fstat is read to its new end, and
  // no further than the limit.
  std::string bytes(size_t(st.st_size) + 1, '\0');
  size_t done = 0;
  for (;;) {
    if (done == bytes.size()) {
      if (done > max_bytes) {
        out.problem = "grew past the limit of " + std::to_string(max_bytes) + " bytes while it was read";
        return ::close(fd), out;
      }
      bytes.resize(done + 4096 + done / 2);
    }
    const ssize_t n = ::read(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      out.problem = std::string("cannot be read: ") + std::strerror(errno);
      return ::close(fd), out;
    }
    if (n == 0) break;
    done += size_t(n);
  }
  ::close(fd);
  bytes.resize(done);
  out.bytes = std::move(bytes);
  return out;
}

std::optional<std::string> read_file_bytes(const std::filesystem::path& path) {
  return read_regular_file(path).bytes;
}

std::string file_kind_problem(const std::filesystem::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return {};
  return kind_of(st.st_mode);
}

}  // namespace glint
