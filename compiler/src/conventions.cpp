#include "glint/compiler/conventions.hpp"

#include <string>

namespace glint {
namespace {

using json = nlohmann::ordered_json;

// The clip space an API's rasteriser expects. The vertex shader writes
// gl_Position = Transform.view_proj * Transform.model * position with no
// fix-up (SPIRV-Cross's flip/fixup options are off), so the application
// builds view_proj for its API: glint's own renderers do exactly that
// (Vulkan: perspectiveRH_ZO with y negated; GL: perspectiveRH_NO).
json clip_space(Target t) {
  json j;
  switch (t) {
    case Target::spirv:
      j["api"] = "Vulkan";
      j["y"] = "down";
      j["depth_range"] = json::array({0, 1});
      break;
    case Target::glsl330:
    case Target::essl300:
      j["api"] = t == Target::glsl330 ? "OpenGL 3.3" : "OpenGL ES 3.0 / WebGL 2";
      j["y"] = "up";
      j["depth_range"] = json::array({-1, 1});
      break;
    case Target::hlsl50:
    case Target::hlsl60:
      j["api"] = "Direct3D";
      j["y"] = "up";
      j["depth_range"] = json::array({0, 1});
      break;
    case Target::msl21:
      j["api"] = "Metal";
      j["y"] = "up";
      j["depth_range"] = json::array({0, 1});
      break;
  }
  j["shader_fixup"] = false;
  j["note"] = "gl_Position = view_proj * model * position, unchanged: build view_proj for this clip space";
  return j;
}

json bindings(Target t) {
  json j = json::object();
  for (const BindingPoint& p : binding_points()) {
    switch (t) {
      case Target::spirv:
        j[p.name] = json{{"set", p.set}, {"binding", p.binding}};
        break;
      case Target::glsl330:
      case Target::essl300:
        // No binding qualifiers: the application assigns binding points and units by name.
        j[p.name] = p.block ? json{{"bind_by_name", p.name}, {"how", "glGetUniformBlockIndex + glUniformBlockBinding"}}
                            : json{{"bind_by_name", p.name}, {"how", "glGetUniformLocation + glUniform1i(texture unit)"}};
        break;
      case Target::hlsl50:
      case Target::hlsl60:
        j[p.name] = p.block ? json{{"register", "b" + std::to_string(p.hlsl_register)}, {"space", 0}}
                            : json{{"texture", "t" + std::to_string(p.hlsl_register)},
                                   {"sampler", "s" + std::to_string(p.hlsl_register)},
                                   {"space", 0}};
        break;
      case Target::msl21:
        j[p.name] = p.block ? json{{"buffer", p.msl_index}}
                            : json{{"texture", p.msl_index}, {"sampler", p.msl_index}};
        break;
    }
  }
  return j;
}

}  // namespace

json target_conventions(Target t) {
  json j;
  j["clip_space"] = clip_space(t);
  j["culling"] = "none: glint draws both sides (a mirror seen from behind, cube-face captures)";
  // std140 everywhere; matrices are column-major in memory for every target.
  j["matrix_order"] = "column-major";
  j["block_layout"] = "std140";
  switch (t) {
    case Target::spirv:
      j["version"] = "SPIR-V 1.0, Vulkan 1.0 environment";
      j["version_line"] = nullptr;
      j["entry_point"] = "main";
      j["matrices"] = "mat4 columns 16 bytes apart (matrix_stride in the reflection)";
      j["vertex_inputs"] = "location 0 in_position, 1 in_normal, 2 in_uv";
      break;
    case Target::glsl330:
    case Target::essl300:
      j["version"] = t == Target::glsl330 ? "GLSL 330 core" : "GLSL ES 300";
      j["version_line"] = t == Target::glsl330 ? "#version 330" : "#version 300 es";
      j["entry_point"] = "main";
      j["matrices"] = "column-major mat4, uploaded as the same std140 bytes";
      j["vertex_inputs"] = "layout(location = 0..2): in_position, in_normal, in_uv; varyings link by name";
      if (t == Target::essl300) j["precision"] = "precision highp float; RelaxedPrecision values are mediump";
      break;
    case Target::hlsl50:
    case Target::hlsl60:
      j["version"] = t == Target::hlsl50 ? "HLSL shader model 5.0 (vs_5_0, ps_5_0)" : "HLSL shader model 6.0 (vs_6_0, ps_6_0)";
      j["version_line"] = nullptr;
      j["entry_point"] = "main";
      j["matrices"] = "declared row_major float4x4 and applied as mul(v, M): upload the same column-major "
                      "std140 bytes as every other target, no transpose";
      j["vertex_inputs"] = "semantics TEXCOORD<location>: TEXCOORD0 in_position, TEXCOORD1 in_normal, TEXCOORD2 in_uv";
      break;
    case Target::msl21:
      j["version"] = "MSL 2.1, macOS";
      j["version_line"] = nullptr;
      j["entry_point"] = "main0";
      j["matrices"] = "float4x4 (column-major), the same std140 bytes";
      j["vertex_inputs"] = "[[stage_in]] with [[attribute(location)]] 0 in_position, 1 in_normal, 2 in_uv";
      break;
  }
  j["bindings"] = bindings(t);
  return j;
}

}  // namespace glint
