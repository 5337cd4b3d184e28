// Parser: tokens → ast::File, with error recovery at ';' and '}' so one run
// reports several syntax errors.
#pragma once

#include <string_view>

#include "glint/compiler/ast.hpp"
#include "glint/compiler/lexer.hpp"

namespace glint {

// Lexes and parses one file. Errors go to `sink`; the returned tree holds
// whatever could be recovered.
ast::File parse_file(std::string_view file, std::string_view source, DiagnosticSink& sink);

}  // namespace glint
