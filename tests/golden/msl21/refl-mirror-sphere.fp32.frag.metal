#include <metal_stdlib>
#include <simd/simd.h>

using namespace metal;

struct Material
{
    float reflectance;
    float4 probe_center;
    float sphere_radius;
};

struct Lighting
{
    float4 eye;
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

fragment main0_out main0(main0_in in [[stage_in]], constant Lighting& lighting [[buffer(17)]], constant Material& material [[buffer(18)]], texturecube<float> environment [[texture(5)]], sampler environmentSmplr [[sampler(5)]])
{
    main0_out out = {};
    float3 _146 = lighting.eye.xyz - in.v_position;
    float _152 = dot(in.v_normal, in.v_normal);
    bool _153 = _152 > 1.0000000031710768509710513471353e-30;
    float3 _341;
    if (_153)
    {
        _341 = fast::normalize(in.v_normal);
    }
    else
    {
        _341 = float3(0.0, 1.0, 0.0);
    }
    float _229 = dot(_146, _146);
    float3 _342;
    if (_229 > 1.0000000031710768509710513471353e-30)
    {
        _342 = _146 * rsqrt(_229);
    }
    else
    {
        _342 = _341;
    }
    float3 _343;
    if (_153)
    {
        _343 = in.v_normal * rsqrt(_152);
    }
    else
    {
        _343 = _342;
    }
    float3 _176 = -_342;
    float3 _186 = _176 - (_343 * (2.0 * dot(_343, _176)));
    float3 _345;
    do
    {
        float3 _280 = (in.v_position - material.probe_center.xyz) / float3(material.sphere_radius);
        float _283 = dot(_280, _280);
        if ((_283 - 1.0) > 0.0)
        {
            _345 = _186;
            break;
        }
        float _292 = dot(_280, _186);
        float3 _307 = _280 + (_186 * ((-_292) + sqrt(fast::max(fma(_292, _292, 1.0 - _283), 0.0))));
        float _326 = fast::max(fast::max(abs(_307.x), abs(_307.y)), abs(_307.z));
        float3 _344;
        if (_326 > 1.0000000031710768509710513471353e-30)
        {
            _344 = _307 / float3(_326);
        }
        else
        {
            _344 = _186;
        }
        _345 = _344;
        break;
    } while(false);
    out.out_color = float4(environment.sample(environmentSmplr, _345, level(0.0)).xyz * fast::clamp(material.reflectance, 0.0, 1.0), 1.0);
    return out;
}

