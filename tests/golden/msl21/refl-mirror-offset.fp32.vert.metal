#include <metal_stdlib>
#include <simd/simd.h>

using namespace metal;

struct Transform
{
    float4x4 model;
    float4x4 view_proj;
    float4x4 normal_matrix;
};

struct main0_out
{
    float3 v_position [[user(locn0)]];
    float3 v_normal [[user(locn1)]];
    float4 gl_Position [[position]];
};

struct main0_in
{
    float3 in_position [[attribute(0)]];
    float3 in_normal [[attribute(1)]];
};

vertex main0_out main0(main0_in in [[stage_in]], constant Transform& transform [[buffer(16)]])
{
    main0_out out = {};
    float4 _28 = transform.model * float4(in.in_position, 1.0);
    out.v_position = _28.xyz;
    out.v_normal = float3x3(transform.normal_matrix[0].xyz, transform.normal_matrix[1].xyz, transform.normal_matrix[2].xyz) * in.in_normal;
    out.gl_Position = transform.view_proj * _28;
    return out;
}

