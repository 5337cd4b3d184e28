#include "glint/compiler/emit_glsl.hpp"

#include <algorithm>
#include <cstring>

#include <fmt/format.h>

#include "glint/base/block_members.hpp"
#include "glint/base/gloss.hpp"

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

// The corrections (docs/method.md §3, docs/shading.md). Each returns the lookup
// direction through lookup_direction, so huge proxies cannot overflow and a
// zero vector falls back to R. With distance blur they also return
// ratio = |X - P| / |X - C| of the hit X.
std::string correction_functions(const Features& f) {
  const bool blur = f.distance_blur;
  const std::string sig = blur ? "vec3 correct_reflection(vec3 P, vec3 R, out float ratio) {\n"
                               : "vec3 correct_reflection(vec3 P, vec3 R) {\n";
  std::string out;
  if (blur)
    out += R"(
// |X - P| / |X - C| for the distance-aware blur, from t = |X - P| and
// XC = X - C; 1 where X is (nearly) C.
float hit_ratio(float t, vec3 XC) {
    float m = max(max(abs(XC.x), abs(XC.y)), abs(XC.z));
    float len = m > 0.0 ? m * length(XC / m) : 0.0;
    return len < 1e-6 ? 1.0 : t / len;
}
)";
  if (f.correction == CorrectionKind::box || f.correction == CorrectionKind::depth)
    out += R"(
// Exit distance from Pc (inside the box) along the unit R: the nearest slab
// the ray leaves through. Zero components are skipped (no 0 * inf).
float box_exit(vec3 Pc, vec3 R) {
    vec3 bmin = probe.box_min.xyz;
    vec3 bmax = probe.box_max.xyz;
    float t = 3.0e38;
    for (int i = 0; i < 3; ++i) {
        if (R[i] > 0.0) t = min(t, (bmax[i] - Pc[i]) / R[i]);
        else if (R[i] < 0.0) t = min(t, (bmin[i] - Pc[i]) / R[i]);
    }
    return max(t, 0.0);
}
)";
  switch (f.correction) {
    case CorrectionKind::none: break;
    case CorrectionKind::offset:
      out += "\n// The original's eq. 10 read literally: R' = (P - C) + d R.\n" + sig +
             "    return lookup_direction((P - probe.center.xyz) + probe.offset_distance * R, R);\n}\n";
      break;
    case CorrectionKind::sphere:
      out += "\n// R' = (P + tR) - C on the proxy sphere of radius r around C, solved in units\n"
             "// of r. P is clamped into the ball first, so R' is continuous as P leaves it.\n" +
             sig + R"(    float r = max(probe.radius, 1e-30);
    vec3 D = (P - probe.center.xyz) / r;
    float m = max(max(abs(D.x), abs(D.y)), abs(D.z));
    if (m > 1.0) D /= m;                  // far points: no overflow in dot(D, D)
    float d2 = dot(D, D);
    if (d2 > 1.0) D *= inversesqrt(d2);   // nearest point on the sphere
    float b = dot(D, R);
    float t = max(-b + sqrt(max(b * b - (dot(D, D) - 1.0), 0.0)), 0.0);  // far root, |R| = 1
    vec3 hit = D + t * R;                 // (X - C) / r
)";
      if (blur)
        out += "    float len = length(hit);\n"
               "    ratio = r * len < 1e-6 ? 1.0 : t / len;\n";
      out += "    return lookup_direction(hit, R);\n}\n";
      break;
    case CorrectionKind::box:
      out += "\n// R' = (P + tR) - C with t from the slab test against the probe's box. P is\n"
             "// clamped into the box first: on a face and just outside behave alike.\n" +
             sig + R"(    vec3 Pc = clamp(P, probe.box_min.xyz, probe.box_max.xyz);
    float t = box_exit(Pc, R);
    vec3 XC = Pc + t * R - probe.center.xyz;
)";
      if (blur) out += "    ratio = hit_ratio(t, XC);\n";
      out += "    return lookup_direction(XC, R);\n}\n";
      break;
    case CorrectionKind::depth:
      out += R"(
// f(t) = |X - C| w(X - C) - 1 at X = Pc + tR: negative in front of the
// captured surface, positive behind it; w = 1/|X - C| from the distance cube
// (0: nothing hit, infinitely far).
float depth_f(vec3 Pc, vec3 R, float t) {
    vec3 XC = Pc + t * R - probe.center.xyz;
    float m = max(max(abs(XC.x), abs(XC.y)), abs(XC.z));
    float len = m > 0.0 ? m * length(XC / m) : 0.0;
    float w = textureLod(probe_distance, lookup_direction(XC, R), 0.0).r;
    return len * w - 1.0;
}
)";
      out += fmt::format(
          "\n// depth({0}): {0} evenly spaced points from P to the box exit find the first\n"
          "// one behind the captured surface (P itself counts as in front: the camera\n"
          "// sees it, and f's sign there is a rounding decision); up to {0} regula falsi\n"
          "// steps then refine that bracket, and the hit is the latest iterate. With no\n"
          "// point behind (the surface lies beyond the box) the box exit stands, so 0\n"
          "// steps is exactly the box correction. Where the cube says nothing was hit\n"
          "// (w = 0) the sky is at infinity: R.\n",
          f.depth_steps);
      out += sig + R"(    vec3 C = probe.center.xyz;
    vec3 Pc = clamp(P, probe.box_min.xyz, probe.box_max.xyz);
    float tb = box_exit(Pc, R);
    float t = tb;  // the hit: the box exit unless the search brackets a nearer one
)";
      if (f.depth_steps > 0)
        out += fmt::format(R"(    float t0 = 0.0;
    float f0 = -1.0;
    float t1 = tb;
    float f1 = 0.0;
    bool bracket = false;
    for (int i = 1; i <= {0}; ++i) {{
        float ti = tb * float(i) / {0}.0;
        float fi = depth_f(Pc, R, ti);
        if (fi >= 0.0) {{ t1 = ti; f1 = fi; bracket = true; break; }}
        t0 = ti;
        f0 = fi;
    }}
    if (bracket) {{
        t = t1;
        float ft = f1;
        for (int i = 0; i < {0}; ++i) {{
            if (abs(f1 - f0) < 1e-6) break;
            t = clamp(t0 - f0 * (t1 - t0) / (f1 - f0), t0, t1);
            ft = depth_f(Pc, R, t);
            if (ft < 0.0) {{ t0 = t; f0 = ft; }} else {{ t1 = t; f1 = ft; }}
        }}
        // A bracket whose ends do not meet is an occlusion edge seen from C
        // (the captured distance jumps there), not a surface: keep the box.
        if (abs(ft) > {1}) t = tb;
    }}
)",
                           f.depth_steps, kDepthSurfaceTolerance);
      out += R"(    vec3 XC = Pc + t * R - C;
    vec3 dir = lookup_direction(XC, R);
    if (textureLod(probe_distance, dir, 0.0).r <= 0.0) {
)";
      if (blur) out += "        ratio = 1.0;\n";
      out += "        return R;\n    }\n";
      if (blur) out += "    ratio = hit_ratio(t, XC);\n";
      out += "    return dir;\n}\n";
      break;
  }
  return out;
}

struct Writer {
  std::string out;
  template <class... A>
  void line(fmt::format_string<A...> f, A&&... args) {
    out += fmt::format(f, std::forward<A>(args)...);
    out += '\n';
  }
};

const char* kTermNames[] = {"ambient", "diffuse", "specular", "emissive"};

// A uniform block of the member table (block_members.hpp), its live members
// only, at its binding point (bindings.hpp). `cp` prefixes colour math
// ("mediump " in relaxed variants).
void write_block(Writer& w, Block b, const Features& f, const std::string& cp) {
  int set = 0, binding_index = 0;
  for (const BindingPoint& p : binding_points())
    if (p.block && std::string_view(p.name) == block_name(b)) set = p.set, binding_index = p.binding;
  w.line("layout(set = {}, binding = {}, std140) uniform {} {{", set, binding_index, block_name(b));
  for (const BlockMember* m : live_members(b, f)) {
    std::string comment = m->comment;
    if (m->term >= 0 && f.is_textured(Term(m->term)) && std::string_view(m->glsl_type) == "vec3")
      comment = "factor on the texture";
    std::string declarator = m->name;
    if (m->shape == MemberShape::light_array) declarator += fmt::format("[{}]", f.lights);
    w.line("    {}{} {};{}", m->colour_math ? cp : "", m->glsl_type, declarator,
           comment.empty() ? "" : "  // " + comment);
  }
  w.line("}} {};", block_instance(b));
}

// struct PointLight, the element of Lighting.lights: its live fields, with
// the comments aligned.
void write_point_light(Writer& w, const Features& f) {
  const std::vector<const BlockMember*> fields = live_light_fields(f);
  size_t width = 0;
  for (const BlockMember* m : fields) width = std::max(width, std::strlen(m->glsl_type) + std::strlen(m->name) + 2);
  w.line("struct PointLight {{");
  for (const BlockMember* m : fields) {
    const std::string decl = fmt::format("{} {};", m->glsl_type, m->name);
    w.line("    {}{}// {}", decl, std::string(width + 2 - decl.size(), ' '), m->comment);
  }
  w.line("}};");
}


std::string vertex_shader(const Features& f) {
  Writer w;
  w.line("#version 450");
  w.line("// glint variant {} ({})", f.name(), key_hex(f.key()));
  w.line("layout(location = 0) in vec3 in_position;");
  if (f.needs_normal()) w.line("layout(location = 1) in vec3 in_normal;");
  if (f.any_texture()) w.line("layout(location = 2) in vec2 in_uv;");
  w.line("");
  write_block(w, Block::transform, f, "");
  w.line("");
  if (f.needs_position()) w.line("layout(location = 0) out vec3 v_position;");
  if (f.needs_normal()) w.line("layout(location = 1) out vec3 v_normal;");
  if (f.any_texture()) w.line("layout(location = 2) out vec2 v_uv;");
  w.line("");
  w.line("void main() {{");
  w.line("    vec4 world = transform.model * vec4(in_position, 1.0);");
  if (f.needs_position()) w.line("    v_position = world.xyz;");
  if (f.needs_normal()) w.line("    v_normal = mat3(transform.normal_matrix) * in_normal;");
  if (f.any_texture()) w.line("    v_uv = in_uv;");
  w.line("    gl_Position = transform.view_proj * world;");
  w.line("}}");
  return w.out;
}

// How a fragment shader writes colour math: mediump (RelaxedPrecision) in
// relaxed variants, with every colour kept inside fp16's finite range;
// positions, normals and directions stay highp.
struct ColourMath {
  const Features& f;
  bool relaxed = f.precision == Precision::relaxed;
  std::string cp = relaxed ? "mediump " : "";
  // A term's colour: texture(...) * factor, or the factor.
  std::string color_of(Term t) const {
    const char* n = kTermNames[size_t(t)];
    return f.is_textured(t) ? fmt::format("texture({}_texture, v_uv).rgb * material.{}_color", n, n)
                            : fmt::format("material.{}_color", n);
  }
  std::string limit(const std::string& e) const { return relaxed ? fmt::format("clamp_half({})", e) : e; }
  // c_sum += term, kept inside fp16's range after every addition in relaxed
  // variants (the sum of in-range terms can still overflow).
  void accumulate(Writer& w, const std::string& indent, const std::string& term) const {
    w.out += relaxed ? fmt::format("{}c_sum = clamp_half(c_sum + {});\n", indent, term)
                     : fmt::format("{}c_sum += {};\n", indent, term);
  }
};

// Inputs, blocks, samplers and helper functions of a fragment shader.
void fragment_declarations(Writer& w, const Features& f, const ColourMath& cm) {
  const std::string& cp = cm.cp;
  w.line("#version 450");
  w.line("// glint variant {} ({})", f.name(), key_hex(f.key()));
  w.line("");
  if (f.needs_position()) w.line("layout(location = 0) in vec3 v_position;");
  if (f.needs_normal()) w.line("layout(location = 1) in vec3 v_normal;");
  if (f.any_texture()) w.line("layout(location = 2) in vec2 v_uv;");
  w.line("layout(location = 0) out vec4 out_color;");
  w.line("");
  // Blocks and their members come from the one table (block_members.hpp).
  if (!live_members(Block::lighting, f).empty()) {
    if (f.lit()) {
      write_point_light(w, f);
      w.line("");
    }
    write_block(w, Block::lighting, f, cp);
    w.line("");
  }
  write_block(w, Block::material, f, cp);
  if (!live_members(Block::probe, f).empty()) {
    w.line("");
    write_block(w, Block::probe, f, cp);
  }
  w.line("");
  for (Term t : kAllTerms)
    if (f.is_textured(t))
      w.line("layout(set = {}, binding = {}) uniform {}sampler2D {}_texture;", binding::kMaterialSet,
             binding::kTextureBindingBase + int(t), cp, kTermNames[size_t(t)]);
  if (f.reflection != ReflectionMode::off)
    w.line("layout(set = {}, binding = {}) uniform samplerCube environment;", binding::kMaterialSet,
           binding::kEnvironmentBinding);
  if (f.correction == CorrectionKind::depth)
    w.line("layout(set = {}, binding = {}) uniform samplerCube probe_distance;  // r: 1/|X - C|, 0 = nothing hit",
           binding::kMaterialSet, binding::kProbeDistanceBinding);
  w.line("");
  w.out += kSafeMath;
  if (cm.relaxed) {
    w.line("");
    w.line("// Relaxed precision: keep every colour inside fp16's finite range.");
    w.line("mediump vec3 clamp_half(vec3 c) {{ return clamp(c, vec3(0.0), vec3(65504.0)); }}");
  }
  w.out += correction_functions(f);
  w.line("");
}

// main's local colour (method §1): the four terms and their combination.
void local_terms(Writer& w, const Features& f, const ColourMath& cm) {
  const std::string& cp = cm.cp;
  // The running sum stays highp: SPIRV-Cross 2021 emits broken ES code
  // for a mediump loop-carried value (undeclared hp_copy_* temporaries).
  w.line("    vec3 c_sum = vec3(0.0);");
  if (f.has(Term::ambient))
    cm.accumulate(w, "    ", cm.limit(fmt::format("{} * material.ambient_intensity", cm.color_of(Term::ambient))));
  if (f.lit()) {
    if (f.has(Term::diffuse))
      w.line("    {}vec3 c_diffuse = {};", cp,
             cm.limit(fmt::format("{} * material.diffuse_intensity", cm.color_of(Term::diffuse))));
    if (f.has(Term::specular)) {
      w.line("    {}vec3 c_specular = {};", cp,
             cm.limit(fmt::format("{} * material.specular_intensity", cm.color_of(Term::specular))));
      if (f.model == SpecularModel::phong) w.line("    vec3 R_view = reflect(-V, N);  // R = -V + 2(N.V)N");
    }
    w.line("    for (int i = 0; i < {}; ++i) {{", f.lights);
    w.line("        vec3 L = safe_normalize(lighting.lights[i].position.xyz - P, N);");
    if (f.has(Term::diffuse))
      cm.accumulate(w, "        ", cm.limit("c_diffuse * lighting.lights[i].diffuse.rgb * max(dot(N, L), 0.0)"));
    if (f.has(Term::specular)) {
      // docs/method.md §1: max(R.L, 0)^n, and 0 for a light behind the surface.
      if (f.model == SpecularModel::phong) {
        w.line("        float lobe = dot(N, L) > 0.0 ? safe_pow(max(dot(R_view, L), 0.0), material.specular_power) : 0.0;");
      } else {
        w.line("        vec3 H = safe_normalize(L + V, L);");
        w.line("        float lobe = dot(N, L) > 0.0 ? safe_pow(max(dot(N, H), 0.0), material.specular_power) : 0.0;");
      }
      cm.accumulate(w, "        ", cm.limit("c_specular * lighting.lights[i].specular.rgb * lobe"));
    }
    w.line("    }}");
  }
  if (f.has(Term::emissive))
    w.line("    {}vec3 c_local = max({}, c_sum);", cp, cm.limit(cm.color_of(Term::emissive)));
  else
    w.line("    {}vec3 c_local = c_sum;", cp);
}

// main's environment colour (method §2–§5): the mirror direction, its
// correction, the level gloss selects, and the mix with the local colour.
// Reflection always reads k (the table's `reflectance` row): without local
// terms the result is k * env (k = 1 for a folded mirror), with them
// mix(local, env, k).
void reflection_term(Writer& w, const Features& f, const ColourMath& cm) {
  const std::string& cp = cm.cp;
  w.line("    vec3 I = -V;  // normalize(P - E)");
  w.line("    vec3 R = I - 2.0 * dot(N, I) * N;");
  if (f.distance_blur) {
    w.line("    float ratio;  // |X - P| / |X - C|");
    w.line("    R = correct_reflection(P, R, ratio);");
  } else if (f.correction != CorrectionKind::none) {
    w.line("    R = correct_reflection(P, R);");
  }
  if (f.reflection == ReflectionMode::blurred) {
    // docs/method.md §7: the inverse of the environment's level table,
    // level = 1 + (g1 - g)·(g > g1 ? mirror slope : slope), clamped to the
    // chain (environment_lod = (mirror slope, g1, slope, last level)).
    if (f.distance_blur) {
      // Contact hardening: n = 2^(10g + 1) and a lobe width ~ n^-1/2 give
      // g' = g - 0.2 log2(r) for a hit r times as far from P as from C.
      w.line("    float g = clamp(material.gloss, 0.0, 1.0) - {} * log2(max(ratio, 1e-30));", kDistanceBlurGlossPerOctave);
    } else {
      w.line("    float g = clamp(material.gloss, 0.0, 1.0);");
    }
    w.line("    vec4 lod = material.environment_lod;");
    w.line("    float level = clamp(1.0 + (lod.y - g) * (g > lod.y ? lod.x : lod.z), 0.0, lod.w);");
  } else {
    w.line("    float level = 0.0;  // mirror: gloss 1 samples level 0");
  }
  w.line("    {}vec3 c_env = {};", cp, cm.limit("textureLod(environment, R, level).rgb"));
  if (f.has_local())
    w.line("    {}vec3 c = mix(c_local, c_env, clamp(material.reflectance, 0.0, 1.0));", cp);
  else
    w.line("    {}vec3 c = c_env * clamp(material.reflectance, 0.0, 1.0);", cp);
}

std::string fragment_shader(const Features& f) {
  const ColourMath cm{f};
  Writer w;
  fragment_declarations(w, f, cm);
  w.line("void main() {{");
  if (f.needs_position()) w.line("    vec3 P = v_position;");
  if (f.needs_normal()) {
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
  if (f.has_local()) local_terms(w, f, cm);
  if (f.reflection != ReflectionMode::off)
    reflection_term(w, f, cm);
  else
    w.line("    {}vec3 c = c_local;", cm.cp);
  w.line("    out_color = vec4({}, 1.0);", cm.limit("c"));
  w.line("}}");
  return w.out;
}

}  // namespace

GlslSource emit_glsl(const Features& features) {
  return {vertex_shader(features), fragment_shader(features)};
}

}  // namespace glint
