#include "glint/compiler/shader_tools.hpp"

#include <cstring>
#include <functional>
#include <mutex>

#include <fmt/format.h>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <spirv-tools/libspirv.hpp>
#include <spirv-tools/optimizer.hpp>

#include "glint_build_info.hpp"

namespace glint {

const char* stage_name(Stage s) {
  switch (s) {
    case Stage::vertex: return "vert";
    case Stage::fragment: return "frag";
    case Stage::compute: return "comp";
  }
  return "?";
}
const char* opt_level_name(OptLevel o) {
  return o == OptLevel::none ? "O0" : o == OptLevel::size ? "Os" : "O";
}

namespace {

constexpr spv_target_env kTargetEnv = SPV_ENV_VULKAN_1_0;

void init_glslang() {
  // InitializeProcess sets up process-wide tables; it must run once before
  // any thread parses. Finalize is left to process exit on purpose: other
  // threads may still be compiling when a caller returns.
  static std::once_flag once;
  std::call_once(once, [] { glslang::InitializeProcess(); });
}

EShLanguage to_glslang(Stage s) {
  switch (s) {
    case Stage::vertex: return EShLangVertex;
    case Stage::fragment: return EShLangFragment;
    case Stage::compute: return EShLangCompute;
  }
  return EShLangVertex;
}

SpirvResult to_spirv(std::string_view source, Stage stage, glslang::EShSource language) {
  init_glslang();
  SpirvResult r;
  const EShLanguage lang = to_glslang(stage);
  glslang::TShader shader(lang);
  std::string text(source);
  const char* strings[] = {text.c_str()};
  shader.setStrings(strings, 1);
  shader.setEnvInput(language, lang, glslang::EShClientVulkan, 100);
  shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_0);
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
  int flags = EShMsgSpvRules | EShMsgVulkanRules;
  if (language == glslang::EShSourceHlsl) flags |= EShMsgReadHlsl;
  auto messages = static_cast<EShMessages>(flags);
  if (language == glslang::EShSourceHlsl) shader.setEntryPoint("main");
  if (!shader.parse(GetDefaultResources(), language == glslang::EShSourceHlsl ? 100 : 450, false, messages)) {
    r.log = fmt::format("{}{}", shader.getInfoLog(), shader.getInfoDebugLog());
    return r;
  }
  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(messages)) {
    r.log = fmt::format("{}{}", program.getInfoLog(), program.getInfoDebugLog());
    return r;
  }
  glslang::SpvOptions options;
  options.disableOptimizer = true;  // spirv-opt runs as its own stage
  options.validate = false;         // spirv-val runs as its own stage
  spv::SpvBuildLogger logger;
  glslang::GlslangToSpv(*program.getIntermediate(lang), r.words, &logger, &options);
  r.log = logger.getAllMessages();
  r.ok = !r.words.empty();
  return r;
}

std::string message_log(spv_message_level_t, const char*, const spv_position_t& pos, const char* msg) {
  return fmt::format("word {}: {}\n", pos.index, msg);
}

}  // namespace

SpirvResult compile_glsl_to_spirv(std::string_view source, Stage stage) {
  return to_spirv(source, stage, glslang::EShSourceGlsl);
}

SpirvResult compile_hlsl_to_spirv(std::string_view source, Stage stage) {
  return to_spirv(source, stage, glslang::EShSourceHlsl);
}

ToolResult check_gl_program(std::string_view vertex, std::string_view fragment, bool es) {
  init_glslang();
  ToolResult r;
  const int version = es ? 300 : 330;
  const EProfile profile = es ? EEsProfile : ECoreProfile;
  glslang::TShader vs(EShLangVertex), fs(EShLangFragment);
  std::string vtext(vertex), ftext(fragment);
  const char* vstr[] = {vtext.c_str()};
  const char* fstr[] = {ftext.c_str()};
  vs.setStrings(vstr, 1);
  fs.setStrings(fstr, 1);
  const std::string want = es ? "#version 300 es" : "#version 330";
  for (std::string_view text : {vertex, fragment})
    if (text.substr(0, want.size()) != want || (text.size() > want.size() && text[want.size()] != '\n')) {
      r.log = fmt::format("expected the source to start with '{}'", want);
      return r;
    }
  for (auto* s : {&vs, &fs}) {
    if (!s->parse(GetDefaultResources(), version, profile, false, true, EShMsgDefault)) {
      r.log = fmt::format("{}{}", s->getInfoLog(), s->getInfoDebugLog());
      return r;
    }
  }
  glslang::TProgram program;
  program.addShader(&vs);
  program.addShader(&fs);
  if (!program.link(EShMsgDefault)) {
    r.log = program.getInfoLog();
    return r;
  }
  r.ok = true;
  return r;
}

namespace {

// Compiles a linked vertex+fragment pair to SPIR-V with the given set-up.
ProgramSpirv program_to_spirv(std::string_view vertex, std::string_view fragment, glslang::EShSource language,
                              int version, const std::function<void(glslang::TShader&, Stage)>& configure) {
  init_glslang();
  ProgramSpirv r;
  glslang::TShader vs(EShLangVertex), fs(EShLangFragment);
  std::string texts[2] = {std::string(vertex), std::string(fragment)};
  glslang::TShader* shaders[2] = {&vs, &fs};
  int flags = EShMsgSpvRules | EShMsgVulkanRules;
  if (language == glslang::EShSourceHlsl) flags |= EShMsgReadHlsl;
  const auto messages = static_cast<EShMessages>(flags);
  for (int i = 0; i < 2; ++i) {
    const char* str[] = {texts[i].c_str()};
    glslang::TShader& s = *shaders[i];
    s.setStrings(str, 1);
    s.setEnvInput(language, i == 0 ? EShLangVertex : EShLangFragment, glslang::EShClientVulkan, 100);
    s.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_0);
    s.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
    configure(s, i == 0 ? Stage::vertex : Stage::fragment);
    if (!s.parse(GetDefaultResources(), version, false, messages)) {
      r.log = fmt::format("{}{}", s.getInfoLog(), s.getInfoDebugLog());
      return r;
    }
  }
  glslang::TProgram program;
  program.addShader(&vs);
  program.addShader(&fs);
  if (!program.link(messages) || !program.mapIO()) {
    r.log = fmt::format("{}{}", program.getInfoLog(), program.getInfoDebugLog());
    return r;
  }
  glslang::SpvOptions options;
  options.disableOptimizer = true;
  glslang::GlslangToSpv(*program.getIntermediate(EShLangVertex), r.vertex, &options);
  glslang::GlslangToSpv(*program.getIntermediate(EShLangFragment), r.fragment, &options);
  r.ok = !r.vertex.empty() && !r.fragment.empty();
  return r;
}

}  // namespace

ProgramSpirv hlsl_program_to_spirv(std::string_view vertex, std::string_view fragment) {
  return program_to_spirv(vertex, fragment, glslang::EShSourceHlsl, 100, [](glslang::TShader& s, Stage) {
    s.setEntryPoint("main");
    s.setTextureSamplerTransformMode(EShTexSampTransUpgradeTextureRemoveSampler);
    s.setShiftBinding(glslang::EResTexture, 16);
    s.setShiftBinding(glslang::EResSampler, 16);
  });
}

ProgramSpirv glsl330_program_to_spirv(std::string_view vertex, std::string_view fragment) {
  return program_to_spirv(vertex, fragment, glslang::EShSourceGlsl, 330, [](glslang::TShader& s, Stage stage) {
    s.setAutoMapLocations(true);
    s.setAutoMapBindings(true);
    // Auto-mapping numbers each stage from 0, so the vertex Transform block
    // and the fragment Material block would share binding 0: give the
    // fragment stage its own range.
    if (stage == Stage::fragment) {
      s.setShiftBinding(glslang::EResUbo, 8);
      s.setShiftBinding(glslang::EResTexture, 16);
      s.setShiftBinding(glslang::EResSampler, 16);
    }
  });
}

ToolResult validate_spirv(const SpirvWords& words) {
  ToolResult r;
  spvtools::SpirvTools tools(kTargetEnv);
  tools.SetMessageConsumer([&](spv_message_level_t level, const char* src, const spv_position_t& pos,
                               const char* msg) { r.log += message_log(level, src, pos, msg); });
  r.ok = tools.Validate(words);
  return r;
}

SpirvResult optimize_spirv(const SpirvWords& words, OptLevel level) {
  SpirvResult r;
  if (level == OptLevel::none) {
    r.words = words;
    r.ok = true;
    return r;
  }
  spvtools::Optimizer opt(kTargetEnv);
  opt.SetMessageConsumer([&](spv_message_level_t lvl, const char* src, const spv_position_t& pos,
                             const char* msg) { r.log += message_log(lvl, src, pos, msg); });
  if (level == OptLevel::performance) {
    opt.RegisterPerformancePasses();
  } else {
    // spirv-opt -Os, in its own order, without eliminate-dead-members: that
    // pass deletes unused uniform-block members and so changes the block
    // layout between opt levels (and GLSL 330 cannot express the holes).
    // The binding interface is a contract that must not depend on -O.
    static const std::vector<std::string> kSizePasses = {
        "--wrap-opkill", "--eliminate-dead-branches", "--merge-return", "--inline-entry-points-exhaustive",
        "--eliminate-dead-functions", "--private-to-local", "--scalar-replacement=0", "--ssa-rewrite", "--ccp",
        "--loop-unroll", "--eliminate-dead-branches", "--simplify-instructions", "--scalar-replacement=0",
        "--eliminate-local-single-store", "--if-conversion", "--simplify-instructions",
        "--eliminate-dead-code-aggressive", "--eliminate-dead-branches", "--merge-blocks",
        "--convert-local-access-chains", "--eliminate-local-single-block", "--eliminate-dead-code-aggressive",
        "--copy-propagate-arrays", "--vector-dce", "--eliminate-dead-inserts", "--eliminate-local-single-store",
        "--merge-blocks", "--ssa-rewrite", "--redundancy-elimination", "--simplify-instructions",
        "--eliminate-dead-code-aggressive", "--cfg-cleanup"};
    if (!opt.RegisterPassesFromFlags(kSizePasses)) {
      r.log += "spirv-opt rejected the size pass list";
      return r;
    }
  }
  r.ok = opt.Run(words.data(), words.size(), &r.words);
  return r;
}

std::string disassemble_spirv(const SpirvWords& words) {
  spvtools::SpirvTools tools(kTargetEnv);
  std::string text;
  tools.Disassemble(words, &text, SPV_BINARY_TO_TEXT_OPTION_NO_HEADER | SPV_BINARY_TO_TEXT_OPTION_FRIENDLY_NAMES);
  return text;
}

std::string tool_versions() {
  auto v = glslang::GetVersion();
  return fmt::format("glslang {}.{}.{}; {}; {}", v.major, v.minor, v.patch, spvSoftwareVersionDetailsString(),
                     "SPIRV-Cross " GLINT_SPIRV_CROSS_VERSION);
}

}  // namespace glint
