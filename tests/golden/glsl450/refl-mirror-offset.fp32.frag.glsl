#version 450
// glint variant refl-mirror-offset.fp32 (4c2d9b2f5bee8919)

layout(location = 0) in vec3 v_position;
layout(location = 1) in vec3 v_normal;
layout(location = 0) out vec4 out_color;

layout(set = 0, binding = 1, std140) uniform Lighting {
    vec4 eye;  // xyz: world eye position E
} lighting;

layout(set = 1, binding = 0, std140) uniform Material {
    float reflectance;
} material;

layout(set = 0, binding = 2, std140) uniform Probe {
    vec4 center;  // xyz: capture point C
    float offset_distance;  // d of offset(d)
} probe;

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

// The original's eq. 10 read literally: R' = (P - C) + d R.
vec3 correct_reflection(vec3 P, vec3 R) {
    return lookup_direction((P - probe.center.xyz) + probe.offset_distance * R, R);
}

void main() {
    vec3 P = v_position;
    vec3 view_raw = lighting.eye.xyz - P;
    bool normal_ok = dot(v_normal, v_normal) > 1e-30;
    vec3 V = safe_normalize(view_raw, normal_ok ? normalize(v_normal) : vec3(0.0, 1.0, 0.0));
    vec3 N = safe_normalize(v_normal, V);
    vec3 I = -V;  // normalize(P - E)
    vec3 R = I - 2.0 * dot(N, I) * N;
    R = correct_reflection(P, R);
    float level = 0.0;  // mirror: gloss 1 samples level 0
    vec3 c_env = textureLod(environment, R, level).rgb;
    vec3 c = c_env * clamp(material.reflectance, 0.0, 1.0);
    out_color = vec4(c, 1.0);
}
