// Console helpers for the CLI: diagnostics printing and a progress counter on
// stderr (the libraries never print).
#pragma once

#include <chrono>
#include <string>

#include "glint/base/diagnostics.hpp"

namespace glint::cli {

// Prints every diagnostic of `sink` to stderr with source quotes.
void print_diagnostics(const DiagnosticSink& sink, const SourceFiles* sources);

// "[ 12/64] name": rewritten in place on a terminal, a few lines otherwise.
class Progress {
 public:
  Progress(std::string what, bool quiet);
  void update(size_t done, size_t total, const std::string& item);
  void finish();

 private:
  std::string what_;
  bool quiet_;
  bool tty_;
  size_t last_decile_ = 0;
  bool drawn_ = false;
};

}  // namespace glint::cli
