#include "console.hpp"

#include <cstdio>
#include <unistd.h>

#include <fmt/format.h>

namespace glint::cli {

void print_diagnostics(const DiagnosticSink& sink, const SourceFiles* sources) {
  for (const auto& d : sink.all()) std::fputs(format_diagnostic(d, sources).c_str(), stderr);
}

Progress::Progress(std::string what, bool quiet)
    : what_(std::move(what)), quiet_(quiet), tty_(isatty(STDERR_FILENO) != 0) {}

void Progress::update(size_t done, size_t total, const std::string& item) {
  if (quiet_ || total == 0) return;
  if (tty_) {
    fmt::print(stderr, "\r\033[K{} [{:>4}/{}] {}", what_, done, total, item);
    drawn_ = true;
  } else {
    size_t decile = done * 4 / total;  // every quarter in logs
    if (decile > last_decile_ || done == total) {
      last_decile_ = decile;
      fmt::print(stderr, "{} [{:>4}/{}]\n", what_, done, total);
    }
  }
  std::fflush(stderr);
}

void Progress::finish() {
  if (drawn_) fmt::print(stderr, "\r\033[K");
  drawn_ = false;
}

}  // namespace glint::cli
