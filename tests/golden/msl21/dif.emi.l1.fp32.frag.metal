#include <metal_stdlib>
#include <simd/simd.h>

using namespace metal;

struct Material
{
    packed_float3 diffuse_color;
    float diffuse_intensity;
    float3 emissive_color;
};

struct PointLight
{
    float4 position;
    float4 diffuse;
};

struct Lighting
{
    PointLight lights[1];
};

struct main0_out
{
    float4 out_color [[color(0)]];
};

struct main0_in
{
    float3 v_position [[user(locn0)]];
    float3 v_normal [[user(locn1)]];
};

fragment main0_out main0(main0_in in [[stage_in]], constant Lighting& lighting [[buffer(17)]], constant Material& material [[buffer(18)]])
{
    main0_out out = {};
    float _129 = dot(in.v_normal, in.v_normal);
    float3 _159;
    if (_129 > 1.0000000031710768509710513471353e-30)
    {
        _159 = in.v_normal * rsqrt(_129);
    }
    else
    {
        _159 = float3(0.0, 1.0, 0.0);
    }
    float3 _63 = float3(material.diffuse_color) * material.diffuse_intensity;
    float3 _161;
    _161 = float3(0.0);
    float3 _105;
    for (int _160 = 0; _160 < 1; _161 = _105, _160++)
    {
        float3 _88 = lighting.lights[_160].position.xyz - in.v_position;
        float _147 = dot(_88, _88);
        float3 _162;
        if (_147 > 1.0000000031710768509710513471353e-30)
        {
            _162 = _88 * rsqrt(_147);
        }
        else
        {
            _162 = _159;
        }
        _105 = _161 + ((_63 * lighting.lights[_160].diffuse.xyz) * fast::max(dot(_159, _162), 0.0));
    }
    out.out_color = float4(fast::max(material.emissive_color, _161), 1.0);
    return out;
}

