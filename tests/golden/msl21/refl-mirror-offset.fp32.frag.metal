#include <metal_stdlib>
#include <simd/simd.h>

using namespace metal;

struct Probe
{
    float4 center;
    float offset_distance;
};

struct Lighting
{
    float4 eye;
};

struct Material
{
    float reflectance;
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

fragment main0_out main0(main0_in in [[stage_in]], constant Lighting& lighting [[buffer(17)]], constant Material& material [[buffer(18)]], constant Probe& probe [[buffer(19)]], texturecube<float> environment [[texture(5)]], sampler environmentSmplr [[sampler(5)]])
{
    main0_out out = {};
    float3 _110 = lighting.eye.xyz - in.v_position;
    float _116 = dot(in.v_normal, in.v_normal);
    bool _117 = _116 > 1.0000000031710768509710513471353e-30;
    float3 _266;
    if (_117)
    {
        _266 = fast::normalize(in.v_normal);
    }
    else
    {
        _266 = float3(0.0, 1.0, 0.0);
    }
    float _191 = dot(_110, _110);
    float3 _267;
    if (_191 > 1.0000000031710768509710513471353e-30)
    {
        _267 = _110 * rsqrt(_191);
    }
    else
    {
        _267 = _266;
    }
    float3 _268;
    if (_117)
    {
        _268 = in.v_normal * rsqrt(_116);
    }
    else
    {
        _268 = _267;
    }
    float3 _142 = -_267;
    float3 _152 = _142 - (_268 * (2.0 * dot(_268, _142)));
    float3 _234 = (in.v_position - probe.center.xyz) + (_152 * probe.offset_distance);
    float _251 = fast::max(fast::max(abs(_234.x), abs(_234.y)), abs(_234.z));
    float3 _269;
    if (_251 > 1.0000000031710768509710513471353e-30)
    {
        _269 = _234 / float3(_251);
    }
    else
    {
        _269 = _152;
    }
    out.out_color = float4(environment.sample(environmentSmplr, _269, level(0.0)).xyz * fast::clamp(material.reflectance, 0.0, 1.0), 1.0);
    return out;
}

