#version 450
// glint variant amb.dif.spec-phong.refl-blur-depth4-dist.l1.fp32 (67c08bef2a5b7553)

layout(location = 0) in vec3 v_position;
layout(location = 1) in vec3 v_normal;
layout(location = 0) out vec4 out_color;

struct PointLight {
    vec4 position;  // xyz: world position
    vec4 diffuse;   // rgb: diffuse intensity I_d
    vec4 specular;  // rgb: specular intensity I_s
};

layout(set = 0, binding = 1, std140) uniform Lighting {
    vec4 eye;  // xyz: world eye position E
    PointLight lights[1];
} lighting;

layout(set = 1, binding = 0, std140) uniform Material {
    vec3 ambient_color;
    float ambient_intensity;
    vec3 diffuse_color;
    float diffuse_intensity;
    vec3 specular_color;
    float specular_intensity;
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

layout(set = 1, binding = 5) uniform samplerCube environment;
layout(set = 1, binding = 6) uniform samplerCube probe_distance;  // r: 1/|X - C|, 0 = nothing hit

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

// |X - P| / |X - C| for the distance-aware blur, from t = |X - P| and
// XC = X - C; 1 where X is (nearly) C.
float hit_ratio(float t, vec3 XC) {
    float m = max(max(abs(XC.x), abs(XC.y)), abs(XC.z));
    float len = m > 0.0 ? m * length(XC / m) : 0.0;
    return len < 1e-6 ? 1.0 : t / len;
}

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

// depth(4): 4 evenly spaced points from P to the box exit find the first
// one behind the captured surface (P itself counts as in front: the camera
// sees it, and f's sign there is a rounding decision); up to 4 regula falsi
// steps then refine that bracket, and the hit is the latest iterate. With no
// point behind (the surface lies beyond the box) the box exit stands, so 0
// steps is exactly the box correction. Where the cube says nothing was hit
// (w = 0) the sky is at infinity: R.
vec3 correct_reflection(vec3 P, vec3 R, out float ratio) {
    vec3 C = probe.center.xyz;
    vec3 Pc = clamp(P, probe.box_min.xyz, probe.box_max.xyz);
    float tb = box_exit(Pc, R);
    float t = tb;  // the hit: the box exit unless the search brackets a nearer one
    float t0 = 0.0;
    float f0 = -1.0;
    float t1 = tb;
    float f1 = 0.0;
    bool bracket = false;
    for (int i = 1; i <= 4; ++i) {
        float ti = tb * float(i) / 4.0;
        float fi = depth_f(Pc, R, ti);
        if (fi >= 0.0) { t1 = ti; f1 = fi; bracket = true; break; }
        t0 = ti;
        f0 = fi;
    }
    if (bracket) {
        t = t1;
        float ft = f1;
        for (int i = 0; i < 4; ++i) {
            if (abs(f1 - f0) < 1e-6) break;
            t = clamp(t0 - f0 * (t1 - t0) / (f1 - f0), t0, t1);
            ft = depth_f(Pc, R, t);
            if (ft < 0.0) { t0 = t; f0 = ft; } else { t1 = t; f1 = ft; }
        }
        // A bracket whose ends do not meet is an occlusion edge seen from C
        // (the captured distance jumps there), not a surface: keep the box.
        if (abs(ft) > 0.05) t = tb;
    }
    vec3 XC = Pc + t * R - C;
    vec3 dir = lookup_direction(XC, R);
    if (textureLod(probe_distance, dir, 0.0).r <= 0.0) {
        ratio = 1.0;
        return R;
    }
    ratio = hit_ratio(t, XC);
    return dir;
}

void main() {
    vec3 P = v_position;
    vec3 view_raw = lighting.eye.xyz - P;
    bool normal_ok = dot(v_normal, v_normal) > 1e-30;
    vec3 V = safe_normalize(view_raw, normal_ok ? normalize(v_normal) : vec3(0.0, 1.0, 0.0));
    vec3 N = safe_normalize(v_normal, V);
    vec3 c_sum = vec3(0.0);
    c_sum += material.ambient_color * material.ambient_intensity;
    vec3 c_diffuse = material.diffuse_color * material.diffuse_intensity;
    vec3 c_specular = material.specular_color * material.specular_intensity;
    vec3 R_view = reflect(-V, N);  // R = -V + 2(N.V)N
    for (int i = 0; i < 1; ++i) {
        vec3 L = safe_normalize(lighting.lights[i].position.xyz - P, N);
        c_sum += c_diffuse * lighting.lights[i].diffuse.rgb * max(dot(N, L), 0.0);
        float lobe = dot(N, L) > 0.0 ? safe_pow(max(dot(R_view, L), 0.0), material.specular_power) : 0.0;
        c_sum += c_specular * lighting.lights[i].specular.rgb * lobe;
    }
    vec3 c_local = c_sum;
    vec3 I = -V;  // normalize(P - E)
    vec3 R = I - 2.0 * dot(N, I) * N;
    float ratio;  // |X - P| / |X - C|
    R = correct_reflection(P, R, ratio);
    float g = clamp(material.gloss, 0.0, 1.0) - 0.2 * log2(max(ratio, 1e-30));
    vec4 lod = material.environment_lod;
    float level = clamp(1.0 + (lod.y - g) * (g > lod.y ? lod.x : lod.z), 0.0, lod.w);
    vec3 c_env = textureLod(environment, R, level).rgb;
    vec3 c = mix(c_local, c_env, clamp(material.reflectance, 0.0, 1.0));
    out_color = vec4(c, 1.0);
}
