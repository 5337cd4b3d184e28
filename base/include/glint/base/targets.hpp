// The shader targets: one table holding, per target, its id, module
// extension, API, clip-space and depth conventions, version, entry point and
// the SPIRV-Cross backend that writes it (in the manner of sokol-shdc's
// types/slang.h). The compiler's cross-compiler, the CLI's help and the
// package manifest's `conventions` are all generated from it, so a new
// target is one row here and one backend case.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace glint {

enum class Target { spirv, glsl330, essl300, hlsl50, hlsl60, msl21 };

// Which SPIRV-Cross backend writes a target (none: the SPIR-V itself).
enum class Backend { none, glsl, hlsl, msl };

struct TargetInfo {
  Target target;
  const char* id;          // "spv", "glsl330", ...: command lines, manifests, module names
  const char* extension;   // module file extension: "spv", "glsl", "essl", "hlsl", "metal"
  Backend backend;
  int backend_version;     // glsl: #version (330, 300); hlsl: shader model (50, 60); msl: 2.1 as 20100
  bool es;                 // OpenGL ES / WebGL
  const char* api;         // the API whose rasteriser takes gl_Position as written
  bool clip_y_up;          // clip space y up (false: Vulkan's y down)
  int depth_min;           // clip-space depth range [depth_min, 1]
  const char* version;     // readable language version
  const char* version_line;  // the source's first line, or nullptr where there is none
  const char* entry_point;
  const char* matrices;
  const char* vertex_inputs;
  const char* precision;   // nullptr unless the language has default precisions
};

// Every target, in the order packages list them.
std::span<const TargetInfo> targets();
// Their enum values, in the same order.
std::vector<Target> all_targets();
const TargetInfo& target_info(Target t);
const char* target_id(Target t);
const char* target_extension(Target t);
bool parse_target(std::string_view id, Target& out);
// "spv,glsl330,essl300,hlsl50,hlsl60,msl21" with `separator` between ids,
// and the last one after `last` when given ("spv, ..., hlsl60 or msl21").
std::string target_ids(std::string_view separator, std::string_view last = {});

// The conventions of a target's modules as the package manifest spells them
// out for an engine: clip space and depth range, matrix order, the version
// line, entry points and binding points (bindings.hpp). docs/binding-model.md,
// "Conventions".
nlohmann::ordered_json target_conventions(Target t);

}  // namespace glint
