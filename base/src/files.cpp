#include "glint/base/files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>

namespace glint {

std::optional<std::string> read_file_bytes(const std::filesystem::path& path) {
  // One open, one fstat and one read of the whole file into a string of its
  // size: a warm compile reads every cache entry and package file this way,
  // and an ifstream copied through a stringbuf cost more than the work.
  // O_NONBLOCK: a FIFO or device named as input must not block the open.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) return std::nullopt;
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) return ::close(fd), std::nullopt;
  // One byte of room past the size, so the read that finds the end needs no
  // reallocation; a file that grew since fstat is read to its new end.
  std::string bytes(size_t(st.st_size) + 1, '\0');
  size_t done = 0;
  for (;;) {
    if (done == bytes.size()) bytes.resize(done + 4096 + done / 2);
    const ssize_t n = ::read(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return ::close(fd), std::nullopt;
    if (n == 0) break;
    done += size_t(n);
  }
  ::close(fd);
  bytes.resize(done);
  return bytes;
}

}  // namespace glint
