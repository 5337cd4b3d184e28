// The resolved material model: what a material means after imports,
// inheritance, type checking and range checking. Every later stage (planner,
// emitter, runtime) works from this, never from the syntax tree.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "glint/base/diagnostics.hpp"
#include "glint/base/features.hpp"

namespace glint {

// How a blurred reflection picks its mip level: from gloss alone (right for a
// surface at the capture point), or corrected by the hit distance
// (contact hardening, docs/shading.md).
enum class BlurMode { gloss, distance };
const char* blur_mode_name(BlurMode b);

enum class ParamType { scalar, color };

// A run-time uniform the user can set, with its declared range.
struct Param {
  std::string name;
  ParamType type = ParamType::scalar;
  glm::dvec3 default_value{0.0};  // scalars use .x
  double min = 0.0;
  double max = 0.0;
  // `from gltf("NAME")`: a draw bound to a glTF material takes this value
  // from it (glint/base/gltf_values.hpp); "" for none.
  std::string gltf;
  SourceLocation loc;
};

// A scalar input: a constant or a named parameter.
struct ScalarInput {
  std::optional<std::string> param;  // set: run-time parameter
  double constant = 0.0;             // when not a parameter
  SourceLocation loc;
  bool is_constant(double v) const { return !param && constant == v; }
};

// A colour input: (texture × factor) or just the factor; the factor is a
// constant or a colour parameter.
struct ColorInput {
  std::optional<std::string> texture;  // texture("name"), or "gltf:SLOT" for texture(gltf("SLOT"))
  std::optional<std::string> param;    // factor is a colour parameter
  glm::dvec3 constant{1.0};            // factor when not a parameter
  SourceLocation loc;
  bool is_constant_zero() const { return !param && constant == glm::dvec3(0.0); }
};

struct LightTerm {  // ambient, diffuse and specular share this shape
  bool present = false;
  ColorInput color;
  ScalarInput intensity;
};

// The material keeps only the kind of correction; C and the proxy belong to
// the scene's probe and arrive at draw time (the Probe block).
struct Correction {
  CorrectionKind kind = CorrectionKind::none;
  int depth_steps = 0;         // depth: regula falsi steps, [0, kMaxDepthSteps]
  SourceLocation loc;
};

struct Reflection {
  bool present = false;
  ScalarInput reflectance;
  ScalarInput gloss;
  Correction correction;  // the kind only: the scene assigns the probe
  BlurMode blur = BlurMode::gloss;
  SourceLocation blur_loc;
};

struct Material {
  std::string name;
  SourceLocation loc;
  std::string file;            // canonical path of the defining file
  bool is_abstract = false;
  std::optional<std::string> base;
  std::vector<Param> params;   // own and inherited, sorted by name

  LightTerm ambient;
  LightTerm diffuse;
  LightTerm specular;
  ScalarInput power;           // specular exponent n
  SpecularModel model = SpecularModel::phong;
  bool emissive_present = false;
  ColorInput emissive;
  Reflection reflection;

  const Param* find_param(std::string_view n) const;
  // The value an input has when nothing overrides it: its parameter's
  // default, else its constant.
  double value(const ScalarInput& s) const;
  glm::dvec3 value(const ColorInput& c) const;
  const LightTerm& term(Term t) const;
  // The texture term `t`'s colour samples, if any (emissive included).
  const std::optional<std::string>& term_texture(Term t) const;
};

// The documented value ranges (docs/language.md). Violations of constants are
// user errors; parameters must declare ranges inside these.
struct PropertyRange {
  double min;
  double max;
};
inline constexpr PropertyRange kIntensityRange{0.0, 1e6};
inline constexpr PropertyRange kPowerRange{0.0, 1e6};
inline constexpr PropertyRange kUnitRange{0.0, 1.0};
inline constexpr PropertyRange kColorRange{0.0, 1e6};
// Default specular exponent: the original's listings use 16.
inline constexpr double kDefaultSpecularPower = 16.0;

}  // namespace glint
