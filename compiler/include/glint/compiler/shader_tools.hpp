// In-process wrappers over glslang and SPIRV-Tools: GLSL/HLSL → SPIR-V,
// spirv-val, spirv-opt and the GL-profile checks. No CLI is ever spawned.
//
// glslang needs one process-wide initialisation (done here, once, thread
// safe); after that each call uses its own TShader/TProgram, so calls may run
// concurrently on the thread pool.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace glint {

enum class Stage { vertex, fragment, compute };
const char* stage_name(Stage s);  // "vert" / "frag" / "comp"

enum class OptLevel { none, size, performance };
const char* opt_level_name(OptLevel o);  // "O0" / "Os" / "O"

using SpirvWords = std::vector<uint32_t>;

struct ToolResult {
  bool ok = false;
  std::string log;  // tool messages, for internal-error reports
};

struct SpirvResult : ToolResult {
  SpirvWords words;
};

// GLSL 450 with Vulkan semantics → SPIR-V 1.0 (Vulkan 1.0 environment).
SpirvResult compile_glsl_to_spirv(std::string_view source, Stage stage);
// HLSL (entry point "main") → SPIR-V through glslang's HLSL front end.
SpirvResult compile_hlsl_to_spirv(std::string_view source, Stage stage);
// GLSL 330 core / ES 300 pair: parses each stage for its profile and links
// the two, so interface mismatches are caught too.
ToolResult check_gl_program(std::string_view vertex, std::string_view fragment, bool es);

// Round trips for pixel verification: a cross-compiled vertex/fragment pair
// back to Vulkan SPIR-V, so the renderer can draw it.
//  - HLSL: glslang's HLSL front end; texture/sampler pairs become combined
//    samplers (bindings shifted by 16 so they cannot collide with cbuffers).
//  - GLSL 330: glslang with auto-mapped locations and bindings, both stages
//    linked in one program; fragment bindings start at 8 (blocks) and 16
//    (samplers) so they never collide with the vertex stage's.
struct ProgramSpirv : ToolResult {
  SpirvWords vertex, fragment;
};
ProgramSpirv hlsl_program_to_spirv(std::string_view vertex, std::string_view fragment);
ProgramSpirv glsl330_program_to_spirv(std::string_view vertex, std::string_view fragment);

ToolResult validate_spirv(const SpirvWords& words);
SpirvResult optimize_spirv(const SpirvWords& words, OptLevel level);
std::string disassemble_spirv(const SpirvWords& words);

// Exact versions of the linked tools, for cache keys and the manifest.
std::string tool_versions();

}  // namespace glint
