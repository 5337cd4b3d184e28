#include <metal_stdlib>
#include <simd/simd.h>

using namespace metal;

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
    float4 probe_center;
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
    float3 _220 = lighting.eye.xyz - in.v_position;
    float _226 = dot(in.v_normal, in.v_normal);
    bool _227 = _226 > 1.0000000031710768509710513471353e-30;
    float3 _595;
    if (_227)
    {
        _595 = fast::normalize(in.v_normal);
    }
    else
    {
        _595 = float3(0.0, 1.0, 0.0);
    }
    float _399 = dot(_220, _220);
    float3 _596;
    if (_399 > 1.0000000031710768509710513471353e-30)
    {
        _596 = _220 * rsqrt(_399);
    }
    else
    {
        _596 = _595;
    }
    float3 _597;
    if (_227)
    {
        _597 = in.v_normal * rsqrt(_226);
    }
    else
    {
        _597 = _596;
    }
    float3 _265 = float3(material.diffuse_color) * material.diffuse_intensity;
    float3 _273 = float3(material.specular_color) * material.specular_intensity;
    float3 _276 = -_596;
    float3 _278 = reflect(_276, _597);
    float3 _599;
    _599 = float3(material.ambient_color) * material.ambient_intensity;
    float3 _331;
    for (int _598 = 0; _598 < 1; _599 = _331, _598++)
    {
        float3 _293 = lighting.lights[_598].position.xyz - in.v_position;
        float _435 = dot(_293, _293);
        float3 _606;
        if (_435 > 1.0000000031710768509710513471353e-30)
        {
            _606 = _293 * rsqrt(_435);
        }
        else
        {
            _606 = _597;
        }
        float _315 = fast::max(dot(_278, _606), 0.0);
        float _610;
        do
        {
            if (material.specular_power <= 0.0)
            {
                _610 = 1.0;
                break;
            }
            float _609;
            if (_315 > 0.0)
            {
                _609 = exp2(material.specular_power * log2(fast::min(_315, 1.0)));
            }
            else
            {
                _609 = 0.0;
            }
            _610 = _609;
            break;
        } while(false);
        _331 = (_599 + ((_265 * lighting.lights[_598].diffuse.xyz) * fast::max(dot(_597, _606), 0.0))) + ((_273 * lighting.lights[_598].specular.xyz) * _610);
    }
    float3 _348 = _276 - (_597 * (2.0 * dot(_597, _276)));
    float3 param = in.v_position;
    float3 param_1 = _348;
    float3 _605;
    do
    {
        float3 _473 = material.box_min.xyz;
        float3 _474 = material.box_max.xyz;
        bool _491 = any(in.v_position < material.box_min.xyz);
        bool _499;
        if (!_491)
        {
            _499 = any(in.v_position > material.box_max.xyz);
        }
        else
        {
            _499 = _491;
        }
        if (_499)
        {
            _605 = _348;
            break;
        }
        float _601;
        _601 = 3.0000000054977557577780399428115e+38;
        float _615;
        for (int _600 = 0; _600 < 3; _601 = _615, _600++)
        {
            if (param_1[_600] > 0.0)
            {
                _615 = fast::min(_601, (_474[_600] - param[_600]) / param_1[_600]);
            }
            else
            {
                float _616;
                if (param_1[_600] < 0.0)
                {
                    _616 = fast::min(_601, (_473[_600] - param[_600]) / param_1[_600]);
                }
                else
                {
                    _616 = _601;
                }
                _615 = _616;
            }
        }
        float3 _561 = (in.v_position + (_348 * fast::max(_601, 0.0))) - material.probe_center.xyz;
        float _580 = fast::max(fast::max(abs(_561.x), abs(_561.y)), abs(_561.z));
        float3 _602;
        if (_580 > 1.0000000031710768509710513471353e-30)
        {
            _602 = _561 / float3(_580);
        }
        else
        {
            _602 = _348;
        }
        _605 = _602;
        break;
    } while(false);
    out.out_color = float4(mix(_599, environment.sample(environmentSmplr, _605, level(0.0)).xyz, float3(fast::clamp(material.reflectance, 0.0, 1.0))), 1.0);
    return out;
}

