#version 330

layout(std140) uniform Transform
{
    mat4 model;
    mat4 view_proj;
    mat4 normal_matrix;
} transform;

layout(location = 0) in vec3 in_position;
out vec3 v_position;
out vec3 v_normal;
layout(location = 1) in vec3 in_normal;

void main()
{
    vec4 _28 = transform.model * vec4(in_position, 1.0);
    v_position = _28.xyz;
    v_normal = mat3(transform.normal_matrix[0].xyz, transform.normal_matrix[1].xyz, transform.normal_matrix[2].xyz) * in_normal;
    gl_Position = transform.view_proj * _28;
}

