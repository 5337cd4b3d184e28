#include "glint/base/targets.hpp"

#include <string>

#include "glint/base/bindings.hpp"

namespace glint {
namespace {

using json = nlohmann::ordered_json;

constexpr const char* kGlslMatrices = "column-major mat4, uploaded as the same std140 bytes";
constexpr const char* kGlslInputs = "layout(location = 0..2): in_position, in_normal, in_uv; varyings link by name";
constexpr const char* kHlslMatrices =
    "declared row_major float4x4 and applied as mul(v, M): upload the same column-major std140 bytes as every "
    "other target, no transpose";
constexpr const char* kHlslInputs =
    "semantics TEXCOORD<location>: TEXCOORD0 in_position, TEXCOORD1 in_normal, TEXCOORD2 in_uv";

constexpr TargetInfo kTargets[] = {
    {Target::spirv, "spv", "spv", Backend::none, 0, false, "Vulkan", false, 0, "SPIR-V 1.0, Vulkan 1.0 environment",
     nullptr, "main", "mat4 columns 16 bytes apart (matrix_stride in the reflection)",
     "location 0 in_position, 1 in_normal, 2 in_uv", nullptr},
    {Target::glsl330, "glsl330", "glsl", Backend::glsl, 330, false, "OpenGL 3.3", true, -1, "GLSL 330 core",
     "#version 330", "main", kGlslMatrices, kGlslInputs, nullptr},
    {Target::essl300, "essl300", "essl", Backend::glsl, 300, true, "OpenGL ES 3.0 / WebGL 2", true, -1, "GLSL ES 300",
     "#version 300 es", "main", kGlslMatrices, kGlslInputs,
     "precision highp float; RelaxedPrecision values are mediump"},
    {Target::hlsl50, "hlsl50", "hlsl", Backend::hlsl, 50, false, "Direct3D", true, 0,
     "HLSL shader model 5.0 (vs_5_0, ps_5_0)", nullptr, "main", kHlslMatrices, kHlslInputs, nullptr},
    {Target::hlsl60, "hlsl60", "hlsl", Backend::hlsl, 60, false, "Direct3D", true, 0,
     "HLSL shader model 6.0 (vs_6_0, ps_6_0)", nullptr, "main", kHlslMatrices, kHlslInputs, nullptr},
    {Target::msl21, "msl21", "metal", Backend::msl, 20100, false, "Metal", true, 0, "MSL 2.1, macOS", nullptr,
     "main0", "float4x4 (column-major), the same std140 bytes",
     "[[stage_in]] with [[attribute(location)]] 0 in_position, 1 in_normal, 2 in_uv", nullptr},
};

// The clip space an API's rasteriser expects. The vertex shader writes
// gl_Position = Transform.view_proj * Transform.model * position with no
// fix-up (SPIRV-Cross's flip/fixup options are off), so the application
// builds view_proj for its API: glint's own renderers do exactly that
// (Vulkan: perspectiveRH_ZO with y negated; GL: perspectiveRH_NO).
json clip_space(const TargetInfo& t) {
  json j;
  j["api"] = t.api;
  j["y"] = t.clip_y_up ? "up" : "down";
  j["depth_range"] = json::array({t.depth_min, 1});
  j["shader_fixup"] = false;
  j["note"] = "gl_Position = view_proj * model * position, unchanged: build view_proj for this clip space";
  return j;
}

json bindings(const TargetInfo& t) {
  json j = json::object();
  for (const BindingPoint& p : binding_points()) {
    switch (t.backend) {
      case Backend::none:
        j[p.name] = json{{"set", p.set}, {"binding", p.binding}};
        break;
      case Backend::glsl:
        // No binding qualifiers: the application assigns binding points and units by name.
        j[p.name] = p.block ? json{{"bind_by_name", p.name}, {"how", "glGetUniformBlockIndex + glUniformBlockBinding"}}
                            : json{{"bind_by_name", p.name}, {"how", "glGetUniformLocation + glUniform1i(texture unit)"}};
        break;
      case Backend::hlsl:
        j[p.name] = p.block ? json{{"register", "b" + std::to_string(p.hlsl_register)}, {"space", 0}}
                            : json{{"texture", "t" + std::to_string(p.hlsl_register)},
                                   {"sampler", "s" + std::to_string(p.hlsl_register)},
                                   {"space", 0}};
        break;
      case Backend::msl:
        j[p.name] = p.block ? json{{"buffer", p.msl_index}} : json{{"texture", p.msl_index}, {"sampler", p.msl_index}};
        break;
    }
  }
  return j;
}

}  // namespace

std::span<const TargetInfo> targets() { return kTargets; }

std::vector<Target> all_targets() {
  std::vector<Target> out;
  for (const TargetInfo& i : kTargets) out.push_back(i.target);
  return out;
}

const TargetInfo& target_info(Target t) {
  for (const TargetInfo& i : kTargets)
    if (i.target == t) return i;
  return kTargets[0];  // unreachable: every target has a row
}

const char* target_id(Target t) { return target_info(t).id; }
const char* target_extension(Target t) { return target_info(t).extension; }

bool parse_target(std::string_view id, Target& out) {
  for (const TargetInfo& i : kTargets)
    if (id == i.id) {
      out = i.target;
      return true;
    }
  return false;
}

std::string target_ids(std::string_view separator, std::string_view last) {
  std::string s;
  const size_t n = std::size(kTargets);
  for (size_t i = 0; i < n; ++i) {
    if (i > 0) s += (i + 1 == n && !last.empty()) ? last : separator;
    s += kTargets[i].id;
  }
  return s;
}

json target_conventions(Target target) {
  const TargetInfo& t = target_info(target);
  json j;
  j["clip_space"] = clip_space(t);
  j["culling"] = "none: glint draws both sides (a mirror seen from behind, cube-face captures)";
  // std140 everywhere; matrices are column-major in memory for every target.
  j["matrix_order"] = "column-major";
  j["block_layout"] = "std140";
  j["version"] = t.version;
  j["version_line"] = t.version_line ? json(t.version_line) : json(nullptr);
  j["entry_point"] = t.entry_point;
  j["matrices"] = t.matrices;
  j["vertex_inputs"] = t.vertex_inputs;
  if (t.precision) j["precision"] = t.precision;
  j["bindings"] = bindings(t);
  return j;
}

}  // namespace glint
