#include "glint/compiler/cross_compile.hpp"

#include <spirv_cross/spirv_glsl.hpp>
#include <spirv_cross/spirv_hlsl.hpp>
#include <spirv_cross/spirv_msl.hpp>

#include "glint/compiler/emit_glsl.hpp"

namespace glint {

const char* target_id(Target t) {
  switch (t) {
    case Target::spirv: return "spv";
    case Target::glsl330: return "glsl330";
    case Target::essl300: return "essl300";
    case Target::hlsl50: return "hlsl50";
    case Target::hlsl60: return "hlsl60";
    case Target::msl21: return "msl21";
  }
  return "?";
}

const char* target_extension(Target t) {
  switch (t) {
    case Target::spirv: return "spv";
    case Target::glsl330: return "glsl";
    case Target::essl300: return "essl";
    case Target::hlsl50:
    case Target::hlsl60: return "hlsl";
    case Target::msl21: return "metal";
  }
  return "?";
}

bool parse_target(std::string_view id, Target& out) {
  for (Target t : kAllTargets)
    if (id == target_id(t)) {
      out = t;
      return true;
    }
  return false;
}

namespace {

spv::ExecutionModel model_of(Stage s) {
  return s == Stage::vertex ? spv::ExecutionModelVertex : spv::ExecutionModelFragment;
}

// HLSL registers: b0 Transform, b1 Lighting, b2 Material, b3 Probe; texture
// and sampler i for material binding i (1..6: the term textures, environment,
// probe_distance). All in space 0 for SM 5.0 and 6.0 alike.
void apply_hlsl_bindings(spirv_cross::CompilerHLSL& c, Stage stage) {
  auto add = [&](uint32_t set, uint32_t binding, uint32_t reg) {
    spirv_cross::HLSLResourceBinding b;
    b.stage = model_of(stage);
    b.desc_set = set;
    b.binding = binding;
    b.cbv.register_binding = reg;
    b.srv.register_binding = reg;
    b.sampler.register_binding = reg;
    c.add_hlsl_resource_binding(b);
  };
  add(binding::kFrameSet, binding::kTransformBinding, 0);
  add(binding::kFrameSet, binding::kLightingBinding, 1);
  add(binding::kMaterialSet, binding::kMaterialBinding, 2);
  add(binding::kFrameSet, binding::kProbeBinding, 3);
  for (uint32_t b = binding::kTextureBindingBase; b <= uint32_t(binding::kProbeDistanceBinding); ++b)
    add(binding::kMaterialSet, b, b);
}

// MSL: Transform, Lighting, Material, Probe at buffer(16), (17), (18), (19),
// clear of the low buffer indices that vertex fetch uses; texture(i)/
// sampler(i) for material binding i (1..6).
void apply_msl_bindings(spirv_cross::CompilerMSL& c, Stage stage) {
  auto add = [&](uint32_t set, uint32_t binding, uint32_t buffer, uint32_t tex) {
    spirv_cross::MSLResourceBinding b;
    b.stage = model_of(stage);
    b.desc_set = set;
    b.binding = binding;
    b.count = 1;
    b.msl_buffer = buffer;
    b.msl_texture = tex;
    b.msl_sampler = tex;
    c.add_msl_resource_binding(b);
  };
  add(binding::kFrameSet, binding::kTransformBinding, 16, 0);
  add(binding::kFrameSet, binding::kLightingBinding, 17, 0);
  add(binding::kMaterialSet, binding::kMaterialBinding, 18, 0);
  add(binding::kFrameSet, binding::kProbeBinding, 19, 0);
  for (uint32_t b = binding::kTextureBindingBase; b <= uint32_t(binding::kProbeDistanceBinding); ++b)
    add(binding::kMaterialSet, b, 0, b);
}

}  // namespace

CrossResult cross_compile(const SpirvWords& words, Stage stage, Target target) {
  CrossResult r;
  try {
    switch (target) {
      case Target::glsl330:
      case Target::essl300: {
        spirv_cross::CompilerGLSL c(words);
        auto o = c.get_common_options();
        o.es = target == Target::essl300;
        o.version = o.es ? 300 : 330;
        o.vulkan_semantics = false;
        o.enable_420pack_extension = false;  // bindings are set by name in GL
        // Highp by default, so only RelaxedPrecision values become mediump.
        o.fragment.default_float_precision = spirv_cross::CompilerGLSL::Options::Highp;
        c.set_common_options(o);
        r.source = c.compile();
        break;
      }
      case Target::hlsl50:
      case Target::hlsl60: {
        spirv_cross::CompilerHLSL c(words);
        auto ho = c.get_hlsl_options();
        ho.shader_model = target == Target::hlsl50 ? 50 : 60;
        c.set_hlsl_options(ho);
        apply_hlsl_bindings(c, stage);
        r.source = c.compile();
        break;
      }
      case Target::msl21: {
        spirv_cross::CompilerMSL c(words);
        auto mo = c.get_msl_options();
        mo.set_msl_version(2, 1);
        mo.platform = spirv_cross::CompilerMSL::Options::macOS;
        c.set_msl_options(mo);
        apply_msl_bindings(c, stage);
        r.source = c.compile();
        break;
      }
      case Target::spirv:
        r.log = "cross_compile called for the SPIR-V target";
        return r;
    }
    r.ok = true;
  } catch (const std::exception& e) {
    r.log = e.what();
  }
  return r;
}

}  // namespace glint
