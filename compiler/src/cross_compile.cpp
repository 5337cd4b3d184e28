#include "glint/compiler/cross_compile.hpp"

#include <spirv_cross/spirv_glsl.hpp>
#include <spirv_cross/spirv_hlsl.hpp>
#include <spirv_cross/spirv_msl.hpp>

#include "glint/base/bindings.hpp"

namespace glint {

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
  const TargetInfo& t = target_info(target);
  try {
    switch (t.backend) {
      case Backend::glsl: {
        spirv_cross::CompilerGLSL c(words);
        auto o = c.get_common_options();
        o.es = t.es;
        o.version = uint32_t(t.backend_version);
        o.vulkan_semantics = false;
        o.enable_420pack_extension = false;  // bindings are set by name in GL
        // Highp by default, so only RelaxedPrecision values become mediump.
        o.fragment.default_float_precision = spirv_cross::CompilerGLSL::Options::Highp;
        c.set_common_options(o);
        r.source = c.compile();
        break;
      }
      case Backend::hlsl: {
        spirv_cross::CompilerHLSL c(words);
        auto ho = c.get_hlsl_options();
        ho.shader_model = uint32_t(t.backend_version);
        c.set_hlsl_options(ho);
        apply_hlsl_bindings(c, stage);
        r.source = c.compile();
        break;
      }
      case Backend::msl: {
        spirv_cross::CompilerMSL c(words);
        auto mo = c.get_msl_options();
        mo.msl_version = uint32_t(t.backend_version);
        mo.platform = spirv_cross::CompilerMSL::Options::macOS;
        c.set_msl_options(mo);
        apply_msl_bindings(c, stage);
        r.source = c.compile();
        break;
      }
      case Backend::none:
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
