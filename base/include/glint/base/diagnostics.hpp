// Diagnostics: how every compiler stage reports problems.
//
// Libraries never print. A stage appends Diagnostic values to a DiagnosticSink;
// the CLI (or a test) decides how to show them. Locations always point into the
// user's .glint source; problems inside generated code are internal errors that
// name the variant instead.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace glint {

enum class Severity { note, warning, error };

// Stable codes: tests and users can rely on them across releases.
enum class DiagCode : uint16_t {
  // lexer
  stray_character = 101,
  unterminated_string = 102,
  unterminated_comment = 103,
  bad_number = 104,
  bad_hex_color = 105,
  binary_input = 106,
  bad_string = 107,
  // parser
  syntax = 201,
  empty_file = 202,
  too_many_errors = 203,
  // semantic analysis
  unknown_property = 301,
  unknown_material = 302,
  unknown_block = 303,
  unknown_name = 304,
  wrong_type = 305,
  out_of_range = 306,
  duplicate_material = 307,
  duplicate_property = 308,
  duplicate_param = 309,
  cyclic_inheritance = 310,
  cyclic_import = 311,
  bad_enum = 312,
  bad_range = 313,
  draws_nothing = 314,  // warning: every term folds away
  inheritance_too_deep = 315,
  // files
  file_not_found = 401,
  import_escapes_root = 402,
  file_read = 403,
  output = 404,
  import_too_deep = 405,
  source_too_large = 406,
  // generated code failed a tool: always a glint bug
  internal = 901,
};

// "E301" style code string.
std::string diag_code_string(DiagCode code);

struct SourceLocation {
  std::string file;  // as the user named it (or as resolved from an import)
  uint32_t line = 0; // 1-based; 0 means "no position" (whole-file or internal)
  uint32_t column = 0;
};

struct Diagnostic {
  Severity severity = Severity::error;
  DiagCode code = DiagCode::internal;
  SourceLocation location;
  std::string message;
};

// Callback-style sink in the manner of SPIRV-Tools' MessageConsumer, with the
// values also kept so a stage can be asked whether it failed.
class DiagnosticSink {
 public:
  using Consumer = std::function<void(const Diagnostic&)>;
  DiagnosticSink() = default;
  explicit DiagnosticSink(Consumer consumer) : consumer_(std::move(consumer)) {}

  void report(Diagnostic d);
  void error(DiagCode code, SourceLocation loc, std::string message);
  void warning(DiagCode code, SourceLocation loc, std::string message);

  bool has_errors() const { return error_count_ > 0; }
  size_t error_count() const { return error_count_; }
  const std::vector<Diagnostic>& all() const { return diagnostics_; }

 private:
  Consumer consumer_;
  std::vector<Diagnostic> diagnostics_;
  size_t error_count_ = 0;
};

// Source texts by file name, so a formatter can quote the offending line.
class SourceFiles {
 public:
  void add(std::string name, std::string text);
  const std::string* find(std::string_view name) const;

 private:
  // By name: a scan per add made loading N files O(N^2).
  std::map<std::string, std::shared_ptr<const std::string>, std::less<>> files_;
};

// `file:line:col: error: message [E301]`, then the source line and a caret.
// Pure formatting: returns the text, prints nothing.
std::string format_diagnostic(const Diagnostic& d, const SourceFiles* sources);

}  // namespace glint
