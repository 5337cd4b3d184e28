#version 450
// glint variant dif.emi.l1.fp32 (73ba222489df6ca6)

layout(location = 0) in vec3 v_position;
layout(location = 1) in vec3 v_normal;
layout(location = 0) out vec4 out_color;

struct PointLight {
    vec4 position;  // xyz: world position
    vec4 diffuse;   // rgb: diffuse intensity I_d
};

layout(set = 0, binding = 1, std140) uniform Lighting {
    PointLight lights[1];
} lighting;

layout(set = 1, binding = 0, std140) uniform Material {
    vec3 diffuse_color;
    float diffuse_intensity;
    vec3 emissive_color;
} material;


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

void main() {
    vec3 P = v_position;
    vec3 N = safe_normalize(v_normal, vec3(0.0, 1.0, 0.0));
    vec3 c_sum = vec3(0.0);
    vec3 c_diffuse = material.diffuse_color * material.diffuse_intensity;
    for (int i = 0; i < 1; ++i) {
        vec3 L = safe_normalize(lighting.lights[i].position.xyz - P, N);
        c_sum += c_diffuse * lighting.lights[i].diffuse.rgb * max(dot(N, L), 0.0);
    }
    vec3 c_local = max(material.emissive_color, c_sum);
    vec3 c = c_local;
    out_color = vec4(c, 1.0);
}
