#include "glint/base/diagnostics.hpp"

#include <cstdio>

namespace glint {

std::string diag_code_string(DiagCode code) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "E%03u", static_cast<unsigned>(code));
  return buf;
}

void DiagnosticSink::report(Diagnostic d) {
  if (d.severity == Severity::error) ++error_count_;
  if (consumer_) consumer_(d);
  diagnostics_.push_back(std::move(d));
}

void DiagnosticSink::error(DiagCode code, SourceLocation loc, std::string message) {
  report({Severity::error, code, std::move(loc), std::move(message)});
}

void DiagnosticSink::warning(DiagCode code, SourceLocation loc, std::string message) {
  report({Severity::warning, code, std::move(loc), std::move(message)});
}

void SourceFiles::add(std::string name, std::string text) {
  files_.insert_or_assign(std::move(name), std::make_shared<const std::string>(std::move(text)));
}

const std::string* SourceFiles::find(std::string_view name) const {
  auto it = files_.find(name);
  return it == files_.end() ? nullptr : it->second.get();
}

static std::string_view line_of(const std::string& text, uint32_t line) {
  size_t start = 0;
  for (uint32_t l = 1; l < line; ++l) {
    size_t nl = text.find('\n', start);
    if (nl == std::string::npos) return {};
    start = nl + 1;
  }
  size_t end = text.find('\n', start);
  if (end == std::string::npos) end = text.size();
  return std::string_view(text).substr(start, end - start);
}

std::string format_diagnostic(const Diagnostic& d, const SourceFiles* sources) {
  const char* sev = d.severity == Severity::error     ? "error"
                    : d.severity == Severity::warning ? "warning"
                                                      : "note";
  std::string out;
  const auto& loc = d.location;
  const std::string tail = std::string(sev) + ": " + d.message + " [" + diag_code_string(d.code) + "]\n";
  if (loc.file.empty())
    out = "glint: " + tail;
  else if (loc.line == 0)
    out = loc.file + ": " + tail;
  else
    out = loc.file + ":" + std::to_string(loc.line) + ":" + std::to_string(loc.column) + ": " + tail;
  if (sources && loc.line > 0) {
    if (const std::string* text = sources->find(loc.file)) {
      std::string_view src = line_of(*text, loc.line);
      std::string shown;
      std::string caret;
      uint32_t chars = 0;
      // Tabs keep their width in the caret line; unprintable bytes become '?'.
      for (size_t i = 0; i < src.size() && i < 200; ++i) {
        unsigned char c = static_cast<unsigned char>(src[i]);
        bool printable = c == '\t' || (c >= 0x20 && c < 0x7f) || c >= 0x80;
        shown.push_back(printable ? static_cast<char>(c) : '?');
        // Columns count characters: UTF-8 continuation bytes take no cell.
        if ((c & 0xc0) == 0x80) continue;
        if (++chars < loc.column) caret.push_back(c == '\t' ? '\t' : ' ');
      }
      out += "  " + shown + "\n  " + caret + "^\n";
    }
  }
  return out;
}

}  // namespace glint
