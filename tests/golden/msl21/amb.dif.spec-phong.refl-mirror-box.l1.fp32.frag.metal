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
    PointLight lights[1];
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
    float3 _225 = lighting.eye.xyz - in.v_position;
    float _231 = dot(in.v_normal, in.v_normal);
    bool _232 = _231 > 1.0000000031710768509710513471353e-30;
    float3 _605;
    if (_232)
    {
        _605 = fast::normalize(in.v_normal);
    }
    else
    {
        _605 = float3(0.0, 1.0, 0.0);
    }
    float _410 = dot(_225, _225);
    float3 _606;
    if (_410 > 1.0000000031710768509710513471353e-30)
    {
        _606 = _225 * rsqrt(_410);
    }
    else
    {
        _606 = _605;
    }
    float3 _607;
    if (_232)
    {
        _607 = in.v_normal * rsqrt(_231);
    }
    else
    {
        _607 = _606;
    }
    float3 _272 = float3(material.diffuse_color) * material.diffuse_intensity;
    float3 _280 = float3(material.specular_color) * material.specular_intensity;
    float3 _283 = -_606;
    float3 _285 = reflect(_283, _607);
    float3 _609;
    _609 = float3(material.ambient_color) * material.ambient_intensity;
    float3 _347;
    for (int _608 = 0; _608 < 1; _609 = _347, _608++)
    {
        float3 _300 = lighting.lights[_608].position.xyz - in.v_position;
        float _446 = dot(_300, _300);
        float3 _615;
        if (_446 > 1.0000000031710768509710513471353e-30)
        {
            _615 = _300 * rsqrt(_446);
        }
        else
        {
            _615 = _607;
        }
        float _313 = dot(_607, _615);
        float _620;
        if (_313 > 0.0)
        {
            float _329 = fast::max(dot(_285, _615), 0.0);
            float _619;
            do
            {
                if (material.specular_power <= 0.0)
                {
                    _619 = 1.0;
                    break;
                }
                float _618;
                if (_329 > 0.0)
                {
                    _618 = exp2(material.specular_power * log2(fast::min(_329, 1.0)));
                }
                else
                {
                    _618 = 0.0;
                }
                _619 = _618;
                break;
            } while(false);
            _620 = _619;
        }
        else
        {
            _620 = 0.0;
        }
        _347 = (_609 + ((_272 * lighting.lights[_608].diffuse.xyz) * fast::max(_313, 0.0))) + ((_280 * lighting.lights[_608].specular.xyz) * _620);
    }
    float3 _364 = _283 - (_607 * (2.0 * dot(_607, _283)));
    float3 _498 = fast::clamp(in.v_position, probe.box_min.xyz, probe.box_max.xyz);
    float3 _484 = _498;
    float3 _485 = _364;
    float3 _514 = probe.box_min.xyz;
    float3 _515 = probe.box_max.xyz;
    float _611;
    _611 = 3.0000000054977557577780399428115e+38;
    float _627;
    for (int _610 = 0; _610 < 3; _611 = _627, _610++)
    {
        if (_485[_610] > 0.0)
        {
            _627 = fast::min(_611, (_515[_610] - _484[_610]) / _485[_610]);
        }
        else
        {
            float _628;
            if (_485[_610] < 0.0)
            {
                _628 = fast::min(_611, (_514[_610] - _484[_610]) / _485[_610]);
            }
            else
            {
                _628 = _611;
            }
            _627 = _628;
        }
    }
    float3 _510 = (_498 + (_364 * fast::max(_611, 0.0))) - probe.center.xyz;
    float _590 = fast::max(fast::max(abs(_510.x), abs(_510.y)), abs(_510.z));
    float3 _612;
    if (_590 > 1.0000000031710768509710513471353e-30)
    {
        _612 = _510 / float3(_590);
    }
    else
    {
        _612 = _364;
    }
    out.out_color = float4(mix(_609, environment.sample(environmentSmplr, _612, level(0.0)).xyz, float3(fast::clamp(material.reflectance, 0.0, 1.0))), 1.0);
    return out;
}

