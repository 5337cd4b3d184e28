#version 450
// glint variant amb.dif-tex.spec-blinn.refl-blur-box.l2.relaxed (ca02eb1563d748bf)

layout(location = 0) in vec3 v_position;
layout(location = 1) in vec3 v_normal;
layout(location = 2) in vec2 v_uv;
layout(location = 0) out vec4 out_color;

struct PointLight {
    vec4 position;  // xyz: world position
    vec4 diffuse;   // rgb: diffuse intensity I_d
    vec4 specular;  // rgb: specular intensity I_s
};

layout(set = 0, binding = 1, std140) uniform Lighting {
    vec4 eye;  // xyz: world eye position E
    PointLight lights[2];
} lighting;

layout(set = 1, binding = 0, std140) uniform Material {
    mediump vec3 ambient_color;
    mediump float ambient_intensity;
    mediump vec3 diffuse_color;  // factor on the texture
    mediump float diffuse_intensity;
    mediump vec3 specular_color;
    mediump float specular_intensity;
    float specular_power;
    float reflectance;
    float gloss;
    vec4 environment_lod;  // gloss -> level of the environment: (mirror slope, g1, slope, last level)
} material;

layout(set = 0, binding = 2, std140) uniform Probe {
    vec4 center;  // xyz: capture point C
    vec4 box_min;  // xyz: proxy box minimum
    vec4 box_max;  // xyz: proxy box maximum
} probe;

layout(set = 1, binding = 2) uniform mediump sampler2D diffuse_texture;
layout(set = 1, binding = 5) uniform samplerCube environment;

// Direction of v, or `fallback` when v has (near) zero length.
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

// Relaxed precision: keep every colour inside fp16's finite range.
mediump vec3 clamp_half(vec3 c) { return clamp(c, vec3(0.0), vec3(65504.0)); }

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

// R' = (P + tR) - C with t from the slab test against the probe's box. P is
// clamped into the box first: on a face and just outside behave alike.
vec3 correct_reflection(vec3 P, vec3 R) {
    vec3 Pc = clamp(P, probe.box_min.xyz, probe.box_max.xyz);
    float t = box_exit(Pc, R);
    vec3 XC = Pc + t * R - probe.center.xyz;
    return lookup_direction(XC, R);
}

void main() {
    vec3 P = v_position;
    vec3 view_raw = lighting.eye.xyz - P;
    bool normal_ok = dot(v_normal, v_normal) > 1e-30;
    vec3 V = safe_normalize(view_raw, normal_ok ? normalize(v_normal) : vec3(0.0, 1.0, 0.0));
    vec3 N = safe_normalize(v_normal, V);
    vec3 c_sum = vec3(0.0);
    c_sum = clamp_half(c_sum + clamp_half(material.ambient_color * material.ambient_intensity));
    mediump vec3 c_diffuse = clamp_half(texture(diffuse_texture, v_uv).rgb * material.diffuse_color * material.diffuse_intensity);
    mediump vec3 c_specular = clamp_half(material.specular_color * material.specular_intensity);
    for (int i = 0; i < 2; ++i) {
        vec3 L = safe_normalize(lighting.lights[i].position.xyz - P, N);
        c_sum = clamp_half(c_sum + clamp_half(c_diffuse * lighting.lights[i].diffuse.rgb * max(dot(N, L), 0.0)));
        vec3 H = safe_normalize(L + V, L);
        float lobe = dot(N, L) > 0.0 ? safe_pow(max(dot(N, H), 0.0), material.specular_power) : 0.0;
        c_sum = clamp_half(c_sum + clamp_half(c_specular * lighting.lights[i].specular.rgb * lobe));
    }
    mediump vec3 c_local = c_sum;
    vec3 I = -V;  // normalize(P - E)
    vec3 R = I - 2.0 * dot(N, I) * N;
    R = correct_reflection(P, R);
    float g = clamp(material.gloss, 0.0, 1.0);
    vec4 lod = material.environment_lod;
    float level = clamp(1.0 + (lod.y - g) * (g > lod.y ? lod.x : lod.z), 0.0, lod.w);
    mediump vec3 c_env = clamp_half(textureLod(environment, R, level).rgb);
    mediump vec3 c = mix(c_local, c_env, clamp(material.reflectance, 0.0, 1.0));
    out_color = vec4(clamp_half(c), 1.0);
}
