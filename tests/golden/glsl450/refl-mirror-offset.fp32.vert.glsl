#version 450
// glint variant refl-mirror-offset.fp32 (4c2d9b2f5bee8919)
layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;

layout(set = 0, binding = 0, std140) uniform Transform {
    mat4 model;
    mat4 view_proj;
    mat4 normal_matrix;  // inverse transpose of model
} transform;

layout(location = 0) out vec3 v_position;
layout(location = 1) out vec3 v_normal;

void main() {
    vec4 world = transform.model * vec4(in_position, 1.0);
    v_position = world.xyz;
    v_normal = mat3(transform.normal_matrix) * in_normal;
    gl_Position = transform.view_proj * world;
}
