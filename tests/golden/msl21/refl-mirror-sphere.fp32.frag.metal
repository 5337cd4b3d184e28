#include <metal_stdlib>
#include <simd/simd.h>

using namespace metal;

struct Probe
{
    float4 center;
    float radius;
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
    float3 _173 = lighting.eye.xyz - in.v_position;
    float _179 = dot(in.v_normal, in.v_normal);
    bool _180 = _179 > 1.0000000031710768509710513471353e-30;
    float3 _391;
    if (_180)
    {
        _391 = fast::normalize(in.v_normal);
    }
    else
    {
        _391 = float3(0.0, 1.0, 0.0);
    }
    float _252 = dot(_173, _173);
    float3 _392;
    if (_252 > 1.0000000031710768509710513471353e-30)
    {
        _392 = _173 * rsqrt(_252);
    }
    else
    {
        _392 = _391;
    }
    float3 _393;
    if (_180)
    {
        _393 = in.v_normal * rsqrt(_179);
    }
    else
    {
        _393 = _392;
    }
    float3 _203 = -_392;
    float3 _213 = _203 - (_393 * (2.0 * dot(_393, _203)));
    float3 _303 = (in.v_position - probe.center.xyz) / float3(fast::max(probe.radius, 1.0000000031710768509710513471353e-30));
    float _314 = fast::max(fast::max(abs(_303.x), abs(_303.y)), abs(_303.z));
    float3 _394;
    if (_314 > 1.0)
    {
        _394 = _303 / float3(_314);
    }
    else
    {
        _394 = _303;
    }
    float _325 = dot(_394, _394);
    float3 _395;
    if (_325 > 1.0)
    {
        _395 = _394 * rsqrt(_325);
    }
    else
    {
        _395 = _394;
    }
    float _336 = dot(_395, _213);
    float3 _355 = _395 + (_213 * fast::max((-_336) + sqrt(fast::max(fma(_336, _336, 1.0 - dot(_395, _395)), 0.0)), 0.0));
    float _373 = fast::max(fast::max(abs(_355.x), abs(_355.y)), abs(_355.z));
    float3 _396;
    if (_373 > 1.0000000031710768509710513471353e-30)
    {
        _396 = _355 / float3(_373);
    }
    else
    {
        _396 = _213;
    }
    out.out_color = float4(environment.sample(environmentSmplr, _396, level(0.0)).xyz * fast::clamp(material.reflectance, 0.0, 1.0), 1.0);
    return out;
}

