#include <metal_stdlib>
#include <simd/simd.h>

using namespace metal;

struct Probe
{
    float4 center;
    float4 box_min;
    float4 box_max;
};

struct PointLight
{
    float4 position;
    float4 diffuse;
    float4 specular;
};

struct Lighting
{
    float4 eye;
    PointLight lights[2];
};

struct Material
{
    packed_float3 ambient_color;
    float ambient_intensity;
    packed_float3 diffuse_color;
    float diffuse_intensity;
    packed_float3 specular_color;
    float specular_intensity;
    float specular_power;
    float reflectance;
    float gloss;
    float4 environment_lod;
};

struct main0_out
{
    float4 out_color [[color(0)]];
};

struct main0_in
{
    float3 v_position [[user(locn0)]];
    float3 v_normal [[user(locn1)]];
    float2 v_uv [[user(locn2)]];
};

fragment main0_out main0(main0_in in [[stage_in]], constant Lighting& lighting [[buffer(17)]], constant Material& material [[buffer(18)]], constant Probe& probe [[buffer(19)]], texture2d<float> diffuse_texture [[texture(2)]], texturecube<float> environment [[texture(5)]], sampler diffuse_textureSmplr [[sampler(2)]], sampler environmentSmplr [[sampler(5)]])
{
    main0_out out = {};
    float3 _238 = lighting.eye.xyz - in.v_position;
    float _244 = dot(in.v_normal, in.v_normal);
    bool _245 = _244 > 1.0000000031710768509710513471353e-30;
    float3 _768;
    if (_245)
    {
        _768 = fast::normalize(in.v_normal);
    }
    else
    {
        _768 = float3(0.0, 1.0, 0.0);
    }
    float _490 = dot(_238, _238);
    float3 _769;
    if (_490 > 1.0000000031710768509710513471353e-30)
    {
        _769 = _238 * rsqrt(_490);
    }
    else
    {
        _769 = _768;
    }
    float3 _770;
    if (_245)
    {
        _770 = in.v_normal * rsqrt(_244);
    }
    else
    {
        _770 = _769;
    }
    float4 _293 = diffuse_texture.sample(diffuse_textureSmplr, in.v_uv);
    float3 _536 = fast::clamp((_293.xyz * float3(material.diffuse_color)) * material.diffuse_intensity, float3(0.0), float3(65504.0));
    float3 _542 = fast::clamp(float3(material.specular_color) * material.specular_intensity, float3(0.0), float3(65504.0));
    float3 _772;
    _772 = fast::clamp(fast::clamp(float3(material.ambient_color) * material.ambient_intensity, float3(0.0), float3(65504.0)), float3(0.0), float3(65504.0));
    float3 _626;
    for (int _771 = 0; _771 < 2; _772 = _626, _771++)
    {
        float3 _327 = lighting.lights[_771].position.xyz - in.v_position;
        float _550 = dot(_327, _327);
        float3 _780;
        if (_550 > 1.0000000031710768509710513471353e-30)
        {
            _780 = _327 * rsqrt(_550);
        }
        else
        {
            _780 = _770;
        }
        float _341 = dot(_770, _780);
        float3 _352 = _780 + _769;
        float _580 = dot(_352, _352);
        float3 _783;
        if (_580 > 1.0000000031710768509710513471353e-30)
        {
            _783 = _352 * rsqrt(_580);
        }
        else
        {
            _783 = _780;
        }
        float _786;
        if (_341 > 0.0)
        {
            float _368 = fast::max(dot(_770, _783), 0.0);
            float _785;
            do
            {
                if (material.specular_power <= 0.0)
                {
                    _785 = 1.0;
                    break;
                }
                float _784;
                if (_368 > 0.0)
                {
                    _784 = exp2(material.specular_power * log2(fast::min(_368, 1.0)));
                }
                else
                {
                    _784 = 0.0;
                }
                _785 = _784;
                break;
            } while(false);
            _786 = _785;
        }
        else
        {
            _786 = 0.0;
        }
        _626 = fast::clamp(fast::clamp(_772 + fast::clamp((_536 * lighting.lights[_771].diffuse.xyz) * fast::max(_341, 0.0), float3(0.0), float3(65504.0)), float3(0.0), float3(65504.0)) + fast::clamp((_542 * lighting.lights[_771].specular.xyz) * _786, float3(0.0), float3(65504.0)), float3(0.0), float3(65504.0));
    }
    float3 _397 = -_769;
    float3 _407 = _397 - (_770 * (2.0 * dot(_770, _397)));
    float3 _644 = fast::clamp(in.v_position, probe.box_min.xyz, probe.box_max.xyz);
    float3 _630 = _644;
    float3 _631 = _407;
    float3 _660 = probe.box_min.xyz;
    float3 _661 = probe.box_max.xyz;
    float _774;
    _774 = 3.0000000054977557577780399428115e+38;
    float _795;
    for (int _773 = 0; _773 < 3; _774 = _795, _773++)
    {
        if (_631[_773] > 0.0)
        {
            _795 = fast::min(_774, (_661[_773] - _630[_773]) / _631[_773]);
        }
        else
        {
            float _796;
            if (_631[_773] < 0.0)
            {
                _796 = fast::min(_774, (_660[_773] - _630[_773]) / _631[_773]);
            }
            else
            {
                _796 = _774;
            }
            _795 = _796;
        }
    }
    float3 _656 = (_644 + (_407 * fast::max(_774, 0.0))) - probe.center.xyz;
    float _736 = fast::max(fast::max(abs(_656.x), abs(_656.y)), abs(_656.z));
    float3 _775;
    if (_736 > 1.0000000031710768509710513471353e-30)
    {
        _775 = _656 / float3(_736);
    }
    else
    {
        _775 = _407;
    }
    float _417 = fast::clamp(material.gloss, 0.0, 1.0);
    float _776;
    if (_417 > material.environment_lod.y)
    {
        _776 = material.environment_lod.x;
    }
    else
    {
        _776 = material.environment_lod.z;
    }
    out.out_color = float4(fast::clamp(mix(_772, fast::clamp(environment.sample(environmentSmplr, _775, level(fast::clamp(fma(material.environment_lod.y - _417, _776, 1.0), 0.0, material.environment_lod.w))).xyz, float3(0.0), float3(65504.0)), float3(fast::clamp(material.reflectance, 0.0, 1.0))), float3(0.0), float3(65504.0)), 1.0);
    return out;
}

