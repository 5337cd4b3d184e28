#include "glint/base/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <functional>
#include <thread>

#include <csignal>
#include <cstdlib>

#include <fcntl.h>
#include <stdio.h>
#include <unistd.h>


namespace fs = std::filesystem;

namespace glint {

fs::path temporary_sibling(const fs::path& path) {
  static std::atomic<uint64_t> counter{0};
  auto tid = std::hash<std::thread::id>{}(std::this_thread::get_id());
  char tail[64];
  std::snprintf(tail, sizeof tail, "%ld-%zx-%llu", long(getpid()), size_t(tid & 0xffffff),
                static_cast<unsigned long long>(counter++));
  return path.parent_path() / ("." + path.filename().string() + ".glint-tmp-" + tail);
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

bool swap_directory_into_place(const fs::path& staging, const fs::path& target, std::string& error,
                               const fs::path& shown_as) {
  const std::string shown = (shown_as.empty() ? target : shown_as).string();
  auto fail = [&](const std::string& msg) {
    error = msg;
    std::error_code ignore;
    fs::remove_all(staging, ignore);
    return false;
  };
  std::error_code ec;
  if (fs::exists(target, ec)) {
    if (::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0) {
      fs::remove_all(staging, ec);  // now holds the previous directory
    } else if (errno == EINVAL || errno == ENOSYS) {
      fs::path aside = temporary_sibling(target);
      if (std::rename(target.c_str(), aside.c_str()) != 0)
        return fail("cannot replace " + shown + ": " + std::strerror(errno));
      if (std::rename(staging.c_str(), target.c_str()) != 0) {
        const int e = errno;
        std::rename(aside.c_str(), target.c_str());
        return fail("cannot replace " + shown + ": " + std::strerror(e));
      }
      fs::remove_all(aside, ec);
    } else {
      return fail("cannot replace " + shown + ": " + std::strerror(errno));
    }
  } else if (std::rename(staging.c_str(), target.c_str()) != 0) {
    return fail("cannot create " + shown + ": " + std::strerror(errno));
  }
  return true;
}

namespace {

// Writes `bytes` to a fresh temporary beside `path`, checked through close.
// On failure removes it and names `shown` in `error`.
bool write_temporary(const fs::path& path, std::string_view bytes, const fs::path& shown, fs::path& tmp,
                     std::string& error) {
  tmp = temporary_sibling(path);
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    const int e = errno;
    // ENOENT on the temporary means the target's directory is missing.
    error = e == ENOENT ? "cannot write " + shown.string() + ": the directory " + shown.parent_path().string() +
                              " does not exist"
                        : "cannot write " + shown.string() + ": " + std::strerror(e);
    return false;
  }
  size_t done = 0;
  int e = 0;
  while (done < bytes.size()) {
    ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      e = errno;
      break;
    }
    done += size_t(n);
  }
  // close reports deferred write errors (NFS, quotas): part of the check.
  if (::close(fd) != 0 && e == 0) e = errno;
  if (e != 0) {
    error = "cannot write " + shown.string() + ": " + std::strerror(e);
    ::unlink(tmp.c_str());
    return false;
  }
  return true;
}

void sweep_beside(const fs::path& path) {
  remove_stale_temporaries(path.parent_path().empty() ? fs::path(".") : path.parent_path(),
                           path.filename().string());
}

}  // namespace

OutputSet::~OutputSet() {
  for (const Pending& p : pending_) ::unlink(p.temporary.c_str());
}

bool OutputSet::add(const fs::path& path, std::string_view bytes, std::string& error, const WriteOptions& options) {
  if (options.sweep) sweep_beside(path);
  Pending p{path, {}, options.shown_as.empty() ? path : options.shown_as};
  if (!write_temporary(path, bytes, p.shown, p.temporary, error)) return false;
  pending_.push_back(std::move(p));
  return true;
}

bool OutputSet::commit(std::string& error) {
  std::vector<Pending> pending = std::move(pending_);
  pending_.clear();
  for (size_t i = 0; i < pending.size(); ++i) {
    if (std::rename(pending[i].temporary.c_str(), pending[i].path.c_str()) != 0) {
      error = "cannot write " + pending[i].shown.string() + ": " + std::strerror(errno);
      for (size_t j = i; j < pending.size(); ++j) ::unlink(pending[j].temporary.c_str());
      return false;
    }
  }
  return true;
}

bool write_file_atomic(const fs::path& path, std::string_view bytes, std::string& error, const WriteOptions& options) {
  OutputSet set;
  return set.add(path, bytes, error, options) && set.commit(error);
}

}  // namespace glint
