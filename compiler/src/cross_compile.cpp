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

std::span<const BindingPoint> binding_points() {
  using namespace binding;
  // Texture binding = kTextureBindingBase + Term index; registers and MSL
  // indices of samplers equal their binding.
  static constexpr BindingPoint kPoints[] = {
      {"Transform", true, kFrameSet, kTransformBinding, 0, 16},
      {"Lighting", true, kFrameSet, kLightingBinding, 1, 17},
      {"Material", true, kMaterialSet, kMaterialBinding, 2, 18},
      {"Probe", true, kFrameSet, kProbeBinding, 3, 19},
      {"ambient_texture", false, kMaterialSet, kTextureBindingBase + 0, kTextureBindingBase + 0, kTextureBindingBase + 0},
      {"diffuse_texture", false, kMaterialSet, kTextureBindingBase + 1, kTextureBindingBase + 1, kTextureBindingBase + 1},
      {"specular_texture", false, kMaterialSet, kTextureBindingBase + 2, kTextureBindingBase + 2, kTextureBindingBase + 2},
      {"emissive_texture", false, kMaterialSet, kTextureBindingBase + 3, kTextureBindingBase + 3, kTextureBindingBase + 3},
      {"environment", false, kMaterialSet, kEnvironmentBinding, kEnvironmentBinding, kEnvironmentBinding},
      {"probe_distance", false, kMaterialSet, kProbeDistanceBinding, kProbeDistanceBinding, kProbeDistanceBinding},
  };
  return kPoints;
}

namespace {

spv::ExecutionModel model_of(Stage s) {
  return s == Stage::vertex ? spv::ExecutionModelVertex : spv::ExecutionModelFragment;
}

// HLSL: one register per resource (b for blocks, t and s for samplers), all
// in space 0 for SM 5.0 and 6.0 alike.
void apply_hlsl_bindings(spirv_cross::CompilerHLSL& c, Stage stage) {
  for (const BindingPoint& p : binding_points()) {
    spirv_cross::HLSLResourceBinding b;
    b.stage = model_of(stage);
    b.desc_set = uint32_t(p.set);
    b.binding = uint32_t(p.binding);
    b.cbv.register_binding = uint32_t(p.hlsl_register);
    b.srv.register_binding = uint32_t(p.hlsl_register);
    b.sampler.register_binding = uint32_t(p.hlsl_register);
    c.add_hlsl_resource_binding(b);
  }
}

// MSL: blocks at buffer(16..19), clear of the low buffer indices that vertex
// fetch uses; texture(i)/sampler(i) for material binding i (1..6).
void apply_msl_bindings(spirv_cross::CompilerMSL& c, Stage stage) {
  for (const BindingPoint& p : binding_points()) {
    spirv_cross::MSLResourceBinding b;
    b.stage = model_of(stage);
    b.desc_set = uint32_t(p.set);
    b.binding = uint32_t(p.binding);
    b.count = 1;
    b.msl_buffer = p.block ? uint32_t(p.msl_index) : 0;
    b.msl_texture = p.block ? 0 : uint32_t(p.msl_index);
    b.msl_sampler = p.block ? 0 : uint32_t(p.msl_index);
    c.add_msl_resource_binding(b);
  }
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
