// Syntax tree of one .glint file, exactly as written (no inheritance or
// type information yet; see sema.hpp for the resolved model).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "glint/base/diagnostics.hpp"

namespace glint::ast {

enum class ExprKind { number, string, hex_color, identifier, call, product };

// A value expression. Calls are generic (`rgb(...)`, `texture("x")`,
// `box(vec3(...), vec3(...))`); sema gives them meaning, so the parser stays
// small and new constructors need no grammar change.
struct Expr {
  ExprKind kind = ExprKind::number;
  SourceLocation loc;
  double number = 0.0;    // number; hex_color stores components in args as numbers
  std::string text;       // string contents, identifier / callee name, hex digits
  std::vector<Expr> args; // call arguments, or {lhs, rhs} of a product
};

struct Property {
  std::string name;
  SourceLocation loc;
  Expr value;
};

// `diffuse { color: ...; intensity: ...; }`
struct Block {
  std::string name;
  SourceLocation loc;
  std::vector<Property> properties;
};

// `param wear: float = 0.2 in [0, 1];`
struct Param {
  std::string name;
  SourceLocation loc;
  std::string type;
  SourceLocation type_loc;
  Expr default_value;
  std::optional<Expr> range_min;
  std::optional<Expr> range_max;
  std::optional<Expr> source;  // `from gltf("NAME")`: the value a glTF material gives it
};

struct Material {
  std::string name;
  SourceLocation loc;
  bool is_abstract = false;
  std::optional<std::string> base;
  SourceLocation base_loc;
  std::vector<Param> params;
  std::vector<Block> blocks;
};

struct Import {
  std::string path;  // as written, relative to the importing file
  SourceLocation loc;
};

struct File {
  std::string name;
  std::vector<Import> imports;
  std::vector<Material> materials;
};

}  // namespace glint::ast
