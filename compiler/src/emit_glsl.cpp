#include "glint/compiler/emit_glsl.hpp"

#include <fmt/format.h>

namespace glint {
namespace {

// Shared helpers. Each one defines an edge case instead of letting it become
// NaN (docs/shading.md lists the rules).
constexpr const char* kSafeMath = R"(// Direction of v, or `fallback` when v has (near) zero length.
vec3 safe_normalize(vec3 v, vec3 fallback) {
    float len2 = dot(v, v);
    return len2 > 1e-30 ? v * inversesqrt(len2) : fallback;
}

// x^n for x in [0, 1], with pow(0, 0) = 1 and no NaN for any n >= 0.
float safe_pow(float x, float n) {
    if (n <= 0.0) return 1.0;
    // min(x, 1): a float dot of unit vectors can exceed 1 by an ulp, which a
    // huge n would amplify.
    return x > 0.0 ? exp2(n * log2(min(x, 1.0))) : 0.0;
}

// Rescale a lookup direction by its largest component, so huge proxies
// cannot overflow; the cube lookup only needs the direction.
vec3 lookup_direction(vec3 v, vec3 fallback) {
    float m = max(max(abs(v.x), abs(v.y)), abs(v.z));
    return m > 1e-30 ? v / m : fallback;
}
)";

constexpr const char* kSphereCorrection = R"(
// method.md §3: R' = (P + tR) - C on a proxy sphere of radius r around C.
// Solved in units of r so huge radii cannot overflow. P outside: R.
vec3 correct_reflection(vec3 P, vec3 R) {
    float r = material.sphere_radius;
    vec3 D = (P - material.probe_center.xyz) / r;
    float c = dot(D, D) - 1.0;
    if (c > 0.0) return R;
    float b = dot(D, R);
    float t = -b + sqrt(max(b * b - c, 0.0));
    return lookup_direction(D + t * R, R);
}
)";

constexpr const char* kBoxCorrection = R"(
// method.md §3: R' = (P + tR) - C with t from the slab test against the room
// box. Zero ray components are skipped (no 0 * inf). P outside: R.
vec3 correct_reflection(vec3 P, vec3 R) {
    vec3 bmin = material.box_min.xyz;
    vec3 bmax = material.box_max.xyz;
    if (any(lessThan(P, bmin)) || any(greaterThan(P, bmax))) return R;
    float t = 3.0e38;
    for (int i = 0; i < 3; ++i) {
        if (R[i] > 0.0) t = min(t, (bmax[i] - P[i]) / R[i]);
        else if (R[i] < 0.0) t = min(t, (bmin[i] - P[i]) / R[i]);
    }
    t = max(t, 0.0);
    return lookup_direction(P + t * R - material.probe_center.xyz, R);
}
)";

struct Writer {
  std::string out;
  template <class... A>
  void line(fmt::format_string<A...> f, A&&... args) {
    out += fmt::format(f, std::forward<A>(args)...);
    out += '\n';
  }
};

const char* kTermNames[] = {"ambient", "diffuse", "specular", "emissive"};

bool needs_position(const Features& f) { return f.lit() || f.needs_eye(); }
bool needs_normal(const Features& f) { return f.lit() || f.reflection != ReflectionMode::off; }

std::string vertex_shader(const Features& f) {
  Writer w;
  w.line("#version 450");
  w.line("// glint variant {} ({})", f.name(), key_hex(f.key()));
  w.line("layout(location = 0) in vec3 in_position;");
  if (needs_normal(f)) w.line("layout(location = 1) in vec3 in_normal;");
  if (f.any_texture()) w.line("layout(location = 2) in vec2 in_uv;");
  w.line("");
  w.line("layout(set = {}, binding = {}, std140) uniform Transform {{", binding::kFrameSet,
         binding::kTransformBinding);
  w.line("    mat4 model;");
  w.line("    mat4 view_proj;");
  if (needs_normal(f)) w.line("    mat4 normal_matrix;  // inverse transpose of model");
  w.line("}} transform;");
  w.line("");
  if (needs_position(f)) w.line("layout(location = 0) out vec3 v_position;");
  if (needs_normal(f)) w.line("layout(location = 1) out vec3 v_normal;");
  if (f.any_texture()) w.line("layout(location = 2) out vec2 v_uv;");
  w.line("");
  w.line("void main() {{");
  w.line("    vec4 world = transform.model * vec4(in_position, 1.0);");
  if (needs_position(f)) w.line("    v_position = world.xyz;");
  if (needs_normal(f)) w.line("    v_normal = mat3(transform.normal_matrix) * in_normal;");
  if (f.any_texture()) w.line("    v_uv = in_uv;");
  w.line("    gl_Position = transform.view_proj * world;");
  w.line("}}");
  return w.out;
}

std::string fragment_shader(const Features& f) {
  const bool relaxed = f.precision == Precision::relaxed;
  // Colour math is mediump (RelaxedPrecision) in relaxed variants; positions,
  // normals and directions stay highp.
  const std::string cp = relaxed ? "mediump " : "";
  const bool local = f.has(Term::ambient) || f.lit() || f.has(Term::emissive);
  const bool reflection = f.reflection != ReflectionMode::off;
  // Reflection always reads k: without local terms the result is k * env
  // (k = 1 for a folded mirror), with them mix(local, env, k).
  const bool needs_reflectance = reflection;

  Writer w;
  w.line("#version 450");
  w.line("// glint variant {} ({})", f.name(), key_hex(f.key()));
  w.line("");
  if (needs_position(f)) w.line("layout(location = 0) in vec3 v_position;");
  if (needs_normal(f)) w.line("layout(location = 1) in vec3 v_normal;");
  if (f.any_texture()) w.line("layout(location = 2) in vec2 v_uv;");
  w.line("layout(location = 0) out vec4 out_color;");
  w.line("");
  if (f.lit() || f.needs_eye()) {
    if (f.lit()) {
      w.line("struct PointLight {{");
      w.line("    vec4 position;  // xyz: world position");
      if (f.has(Term::diffuse)) w.line("    vec4 diffuse;   // rgb: diffuse intensity I_d");
      if (f.has(Term::specular)) w.line("    vec4 specular;  // rgb: specular intensity I_s");
      w.line("}};");
      w.line("");
    }
    w.line("layout(set = {}, binding = {}, std140) uniform Lighting {{", binding::kFrameSet,
           binding::kLightingBinding);
    if (f.needs_eye()) w.line("    vec4 eye;  // xyz: world eye position E");
    if (f.lit()) w.line("    PointLight lights[{}];", f.lights);
    w.line("}} lighting;");
    w.line("");
  }

  w.line("layout(set = {}, binding = {}, std140) uniform Material {{", binding::kMaterialSet,
         binding::kMaterialBinding);
  for (Term t : kAllTerms) {
    if (!f.has(t)) continue;
    const char* n = kTermNames[size_t(t)];
    w.line("    {}vec3 {}_color;{}", cp, n, f.is_textured(t) ? "  // factor on the texture" : "");
    if (t != Term::emissive) w.line("    {}float {}_intensity;", cp, n);
    if (t == Term::specular) w.line("    float specular_power;");
  }
  if (needs_reflectance) w.line("    float reflectance;");
  if (f.reflection == ReflectionMode::blurred) {
    w.line("    float gloss;");
    w.line("    float environment_levels;  // mip levels L of the environment");
  }
  if (f.correction != CorrectionKind::none) w.line("    vec4 probe_center;  // xyz: capture point C");
  if (f.correction == CorrectionKind::sphere) w.line("    float sphere_radius;");
  if (f.correction == CorrectionKind::box) {
    w.line("    vec4 box_min;");
    w.line("    vec4 box_max;");
  }
  w.line("}} material;");
  w.line("");
  for (Term t : kAllTerms)
    if (f.is_textured(t))
      w.line("layout(set = {}, binding = {}) uniform {}sampler2D {}_texture;", binding::kMaterialSet,
             binding::kTextureBindingBase + int(t), cp, kTermNames[size_t(t)]);
  if (reflection)
    w.line("layout(set = {}, binding = {}) uniform samplerCube environment;", binding::kMaterialSet,
           binding::kEnvironmentBinding);
  w.line("");
  w.out += kSafeMath;
  if (relaxed) {
    w.line("");
    w.line("// Relaxed precision: keep every colour inside fp16's finite range.");
    w.line("mediump vec3 clamp_half(vec3 c) {{ return clamp(c, vec3(0.0), vec3(65504.0)); }}");
  }
  if (f.correction == CorrectionKind::sphere) w.out += kSphereCorrection;
  if (f.correction == CorrectionKind::box) w.out += kBoxCorrection;
  w.line("");
  // term colour: texture(...) * factor, or the factor.
  auto color_of = [&](Term t) {
    const char* n = kTermNames[size_t(t)];
    return f.is_textured(t) ? fmt::format("texture({}_texture, v_uv).rgb * material.{}_color", n, n)
                            : fmt::format("material.{}_color", n);
  };
  auto limit = [&](const std::string& e) { return relaxed ? fmt::format("clamp_half({})", e) : e; };
  // c_sum += term, kept inside fp16's range after every addition in relaxed
  // variants (the sum of in-range terms can still overflow).
  auto accumulate = [&](const std::string& indent, const std::string& term) {
    w.out += relaxed ? fmt::format("{}c_sum = clamp_half(c_sum + {});\n", indent, term)
                     : fmt::format("{}c_sum += {};\n", indent, term);
  };

  w.line("void main() {{");
  if (needs_position(f)) w.line("    vec3 P = v_position;");
  if (needs_normal(f)) {
    if (f.needs_eye()) {
      // Degenerate inputs: a zero normal faces the eye; the eye on the
      // surface looks along the normal; both degenerate: +Y.
      w.line("    vec3 view_raw = lighting.eye.xyz - P;");
      w.line("    bool normal_ok = dot(v_normal, v_normal) > 1e-30;");
      w.line("    vec3 V = safe_normalize(view_raw, normal_ok ? normalize(v_normal) : vec3(0.0, 1.0, 0.0));");
      w.line("    vec3 N = safe_normalize(v_normal, V);");
    } else {
      w.line("    vec3 N = safe_normalize(v_normal, vec3(0.0, 1.0, 0.0));");
    }
  }
  if (local) {
    // The running sum stays highp: SPIRV-Cross 2021 emits broken ES code
    // for a mediump loop-carried value (undeclared hp_copy_* temporaries).
    w.line("    vec3 c_sum = vec3(0.0);");
    if (f.has(Term::ambient))
      accumulate("    ", limit(fmt::format("{} * material.ambient_intensity", color_of(Term::ambient))));
    if (f.lit()) {
      if (f.has(Term::diffuse))
        w.line("    {}vec3 c_diffuse = {};", cp, limit(fmt::format("{} * material.diffuse_intensity", color_of(Term::diffuse))));
      if (f.has(Term::specular)) {
        w.line("    {}vec3 c_specular = {};", cp, limit(fmt::format("{} * material.specular_intensity", color_of(Term::specular))));
        if (f.model == SpecularModel::phong) w.line("    vec3 R_view = reflect(-V, N);  // R = -V + 2(N.V)N");
      }
      w.line("    for (int i = 0; i < {}; ++i) {{", f.lights);
      w.line("        vec3 L = safe_normalize(lighting.lights[i].position.xyz - P, N);");
      if (f.has(Term::diffuse))
        accumulate("        ", limit("c_diffuse * lighting.lights[i].diffuse.rgb * max(dot(N, L), 0.0)"));
      if (f.has(Term::specular)) {
        // method.md §1 exactly: max(R.L, 0)^n, with no N.L gate.
        if (f.model == SpecularModel::phong) {
          w.line("        float lobe = safe_pow(max(dot(R_view, L), 0.0), material.specular_power);");
        } else {
          w.line("        vec3 H = safe_normalize(L + V, L);");
          w.line("        float lobe = safe_pow(max(dot(N, H), 0.0), material.specular_power);");
        }
        accumulate("        ", limit("c_specular * lighting.lights[i].specular.rgb * lobe"));
      }
      w.line("    }}");
    }
    if (f.has(Term::emissive))
      w.line("    {}vec3 c_local = max({}, c_sum);", cp, limit(color_of(Term::emissive)));
    else
      w.line("    {}vec3 c_local = c_sum;", cp);
  }
  if (reflection) {
    w.line("    vec3 I = -V;  // normalize(P - E)");
    w.line("    vec3 R = I - 2.0 * dot(N, I) * N;");
    if (f.correction != CorrectionKind::none) w.line("    R = correct_reflection(P, R);");
    if (f.reflection == ReflectionMode::blurred)
      w.line("    float level = (1.0 - clamp(material.gloss, 0.0, 1.0)) * max(material.environment_levels - 1.0, 0.0);");
    else
      w.line("    float level = 0.0;  // mirror: gloss 1 samples level 0");
    w.line("    {}vec3 c_env = {};", cp, limit("textureLod(environment, R, level).rgb"));
    if (local)
      w.line("    {}vec3 c = mix(c_local, c_env, clamp(material.reflectance, 0.0, 1.0));", cp);
    else
      w.line("    {}vec3 c = c_env * clamp(material.reflectance, 0.0, 1.0);", cp);
  } else {
    w.line("    {}vec3 c = c_local;", cp);
  }
  w.line("    out_color = vec4({}, 1.0);", limit("c"));
  w.line("}}");
  return w.out;
}

}  // namespace

GlslSource emit_glsl(const Features& features) {
  return {vertex_shader(features), fragment_shader(features)};
}

}  // namespace glint
