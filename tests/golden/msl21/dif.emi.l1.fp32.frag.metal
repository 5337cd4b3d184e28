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
    float _131 = dot(in.v_normal, in.v_normal);
    float3 _161;
    if (_131 > 1.0000000031710768509710513471353e-30)
    {
        _161 = in.v_normal * rsqrt(_131);
    }
    else
    {
        _161 = float3(0.0, 1.0, 0.0);
    }
    float3 _63 = float3(material.diffuse_color) * material.diffuse_intensity;
    float3 _163;
    _163 = float3(0.0);
    float3 _107;
    for (int _162 = 0; _162 < 1; _163 = _107, _162++)
    {
        float3 _88 = lighting.lights[_162].position.xyz - in.v_position;
        float _149 = dot(_88, _88);
        float3 _164;
        if (_149 > 1.0000000031710768509710513471353e-30)
        {
            _164 = _88 * rsqrt(_149);
        }
        else
        {
            _164 = _161;
        }
        _107 = _163 + ((_63 * lighting.lights[_162].diffuse.xyz) * fast::max(dot(_161, _164), 0.0));
    }
    out.out_color = float4(fast::max(material.emissive_color, _163), 1.0);
    return out;
}

