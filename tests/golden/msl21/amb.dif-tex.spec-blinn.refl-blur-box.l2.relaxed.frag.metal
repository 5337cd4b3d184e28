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
    float environment_levels;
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
    float3 _741;
    if (_245)
    {
        _741 = fast::normalize(in.v_normal);
    }
    else
    {
        _741 = float3(0.0, 1.0, 0.0);
    }
    float _468 = dot(_238, _238);
    float3 _742;
    if (_468 > 1.0000000031710768509710513471353e-30)
    {
        _742 = _238 * rsqrt(_468);
    }
    else
    {
        _742 = _741;
    }
    float3 _743;
    if (_245)
    {
        _743 = in.v_normal * rsqrt(_244);
    }
    else
    {
        _743 = _742;
    }
    float4 _293 = diffuse_texture.sample(diffuse_textureSmplr, in.v_uv);
    float3 _514 = fast::clamp((_293.xyz * float3(material.diffuse_color)) * material.diffuse_intensity, float3(0.0), float3(65504.0));
    float3 _520 = fast::clamp(float3(material.specular_color) * material.specular_intensity, float3(0.0), float3(65504.0));
    float3 _745;
    _745 = fast::clamp(fast::clamp(float3(material.ambient_color) * material.ambient_intensity, float3(0.0), float3(65504.0)), float3(0.0), float3(65504.0));
    float3 _604;
    for (int _744 = 0; _744 < 2; _745 = _604, _744++)
    {
        float3 _327 = lighting.lights[_744].position.xyz - in.v_position;
        float _528 = dot(_327, _327);
        float3 _751;
        if (_528 > 1.0000000031710768509710513471353e-30)
        {
            _751 = _327 * rsqrt(_528);
        }
        else
        {
            _751 = _743;
        }
        float _341 = dot(_743, _751);
        float3 _352 = _751 + _742;
        float _558 = dot(_352, _352);
        float3 _754;
        if (_558 > 1.0000000031710768509710513471353e-30)
        {
            _754 = _352 * rsqrt(_558);
        }
        else
        {
            _754 = _751;
        }
        float _757;
        if (_341 > 0.0)
        {
            float _368 = fast::max(dot(_743, _754), 0.0);
            float _756;
            do
            {
                if (material.specular_power <= 0.0)
                {
                    _756 = 1.0;
                    break;
                }
                float _755;
                if (_368 > 0.0)
                {
                    _755 = exp2(material.specular_power * log2(fast::min(_368, 1.0)));
                }
                else
                {
                    _755 = 0.0;
                }
                _756 = _755;
                break;
            } while(false);
            _757 = _756;
        }
        else
        {
            _757 = 0.0;
        }
        _604 = fast::clamp(fast::clamp(_745 + fast::clamp((_514 * lighting.lights[_744].diffuse.xyz) * fast::max(_341, 0.0), float3(0.0), float3(65504.0)), float3(0.0), float3(65504.0)) + fast::clamp((_520 * lighting.lights[_744].specular.xyz) * _757, float3(0.0), float3(65504.0)), float3(0.0), float3(65504.0));
    }
    float3 _397 = -_742;
    float3 _407 = _397 - (_743 * (2.0 * dot(_743, _397)));
    float3 _622 = fast::clamp(in.v_position, probe.box_min.xyz, probe.box_max.xyz);
    float3 _608 = _622;
    float3 _609 = _407;
    float3 _638 = probe.box_min.xyz;
    float3 _639 = probe.box_max.xyz;
    float _747;
    _747 = 3.0000000054977557577780399428115e+38;
    float _766;
    for (int _746 = 0; _746 < 3; _747 = _766, _746++)
    {
        if (_609[_746] > 0.0)
        {
            _766 = fast::min(_747, (_639[_746] - _608[_746]) / _609[_746]);
        }
        else
        {
            float _767;
            if (_609[_746] < 0.0)
            {
                _767 = fast::min(_747, (_638[_746] - _608[_746]) / _609[_746]);
            }
            else
            {
                _767 = _747;
            }
            _766 = _767;
        }
    }
    float3 _634 = (_622 + (_407 * fast::max(_747, 0.0))) - probe.center.xyz;
    float _714 = fast::max(fast::max(abs(_634.x), abs(_634.y)), abs(_634.z));
    float3 _748;
    if (_714 > 1.0000000031710768509710513471353e-30)
    {
        _748 = _634 / float3(_714);
    }
    else
    {
        _748 = _407;
    }
    out.out_color = float4(fast::clamp(mix(_745, fast::clamp(environment.sample(environmentSmplr, _748, level((1.0 - fast::clamp(material.gloss, 0.0, 1.0)) * fast::max(material.environment_levels - 1.0, 0.0))).xyz, float3(0.0), float3(65504.0)), float3(fast::clamp(material.reflectance, 0.0, 1.0))), float3(0.0), float3(65504.0)), 1.0);
    return out;
}

