#include "glint/compiler/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <functional>
#include <thread>

#include <csignal>
#include <cstdlib>

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>

namespace fs = std::filesystem;

namespace glint {

fs::path temporary_sibling(const fs::path& path) {
  static std::atomic<uint64_t> counter{0};
  auto tid = std::hash<std::thread::id>{}(std::this_thread::get_id());
  return path.parent_path() /
         fmt::format(".{}.glint-tmp-{}-{:x}-{}", path.filename().string(), getpid(), tid & 0xffffff, counter++);
}

void remove_stale_temporaries(const fs::path& dir, const std::string& name_prefix) {
  std::error_code ec;
  const std::string marker = ".glint-tmp-";
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    const size_t at = name.find(marker);
    if (name.empty() || name[0] != '.' || at == std::string::npos) continue;
    if (!name_prefix.empty() && name.rfind("." + name_prefix + marker, 0) != 0) continue;
    const long pid = std::strtol(name.c_str() + at + marker.size(), nullptr, 10);
    if (pid <= 0 || ::kill(pid_t(pid), 0) == 0 || errno == EPERM) continue;  // owner still running
    std::error_code ignore;
    fs::remove_all(entry.path(), ignore);
  }
}

bool write_file_atomic(const fs::path& path, std::string_view bytes, std::string& error) {
  fs::path tmp = temporary_sibling(path);
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    error = fmt::format("cannot create {}: {}", tmp.string(), std::strerror(errno));
    return false;
  }
  size_t done = 0;
  while (done < bytes.size()) {
    ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      error = fmt::format("cannot write {}: {}", tmp.string(), std::strerror(errno));
      ::close(fd);
      ::unlink(tmp.c_str());
      return false;
    }
    done += size_t(n);
  }
  if (::close(fd) != 0 || std::rename(tmp.c_str(), path.c_str()) != 0) {
    error = fmt::format("cannot write {}: {}", path.string(), std::strerror(errno));
    ::unlink(tmp.c_str());
    return false;
  }
  return true;
}

}  // namespace glint
