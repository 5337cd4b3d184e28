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
    float3 _219 = lighting.eye.xyz - in.v_position;
    float _225 = dot(in.v_normal, in.v_normal);
    bool _226 = _225 > 1.0000000031710768509710513471353e-30;
    float3 _593;
    if (_226)
    {
        _593 = fast::normalize(in.v_normal);
    }
    else
    {
        _593 = float3(0.0, 1.0, 0.0);
    }
    float _398 = dot(_219, _219);
    float3 _594;
    if (_398 > 1.0000000031710768509710513471353e-30)
    {
        _594 = _219 * rsqrt(_398);
    }
    else
    {
        _594 = _593;
    }
    float3 _595;
    if (_226)
    {
        _595 = in.v_normal * rsqrt(_225);
    }
    else
    {
        _595 = _594;
    }
    float3 _264 = float3(material.diffuse_color) * material.diffuse_intensity;
    float3 _272 = float3(material.specular_color) * material.specular_intensity;
    float3 _275 = -_594;
    float3 _277 = reflect(_275, _595);
    float3 _597;
    _597 = float3(material.ambient_color) * material.ambient_intensity;
    float3 _330;
    for (int _596 = 0; _596 < 1; _597 = _330, _596++)
    {
        float3 _292 = lighting.lights[_596].position.xyz - in.v_position;
        float _434 = dot(_292, _292);
        float3 _604;
        if (_434 > 1.0000000031710768509710513471353e-30)
        {
            _604 = _292 * rsqrt(_434);
        }
        else
        {
            _604 = _595;
        }
        float _314 = fast::max(dot(_277, _604), 0.0);
        float _608;
        do
        {
            if (material.specular_power <= 0.0)
            {
                _608 = 1.0;
                break;
            }
            float _607;
            if (_314 > 0.0)
            {
                _607 = exp2(material.specular_power * log2(_314));
            }
            else
            {
                _607 = 0.0;
            }
            _608 = _607;
            break;
        } while(false);
        _330 = (_597 + ((_264 * lighting.lights[_596].diffuse.xyz) * fast::max(dot(_595, _604), 0.0))) + ((_272 * lighting.lights[_596].specular.xyz) * _608);
    }
    float3 _347 = _275 - (_595 * (2.0 * dot(_595, _275)));
    float3 param = in.v_position;
    float3 param_1 = _347;
    float3 _603;
    do
    {
        float3 _471 = material.box_min.xyz;
        float3 _472 = material.box_max.xyz;
        bool _489 = any(in.v_position < material.box_min.xyz);
        bool _497;
        if (!_489)
        {
            _497 = any(in.v_position > material.box_max.xyz);
        }
        else
        {
            _497 = _489;
        }
        if (_497)
        {
            _603 = _347;
            break;
        }
        float _599;
        _599 = 3.0000000054977557577780399428115e+38;
        float _613;
        for (int _598 = 0; _598 < 3; _599 = _613, _598++)
        {
            if (param_1[_598] > 0.0)
            {
                _613 = fast::min(_599, (_472[_598] - param[_598]) / param_1[_598]);
            }
            else
            {
                float _614;
                if (param_1[_598] < 0.0)
                {
                    _614 = fast::min(_599, (_471[_598] - param[_598]) / param_1[_598]);
                }
                else
                {
                    _614 = _599;
                }
                _613 = _614;
            }
        }
        float3 _559 = (in.v_position + (_347 * fast::max(_599, 0.0))) - material.probe_center.xyz;
        float _578 = fast::max(fast::max(abs(_559.x), abs(_559.y)), abs(_559.z));
        float3 _600;
        if (_578 > 1.0000000031710768509710513471353e-30)
        {
            _600 = _559 / float3(_578);
        }
        else
        {
            _600 = _347;
        }
        _603 = _600;
        break;
    } while(false);
    out.out_color = float4(mix(_597, environment.sample(environmentSmplr, _603, level(0.0)).xyz, float3(fast::clamp(material.reflectance, 0.0, 1.0))), 1.0);
    return out;
}

