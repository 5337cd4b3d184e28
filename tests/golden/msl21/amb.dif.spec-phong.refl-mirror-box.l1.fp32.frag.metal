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
    float3 _599;
    if (_226)
    {
        _599 = fast::normalize(in.v_normal);
    }
    else
    {
        _599 = float3(0.0, 1.0, 0.0);
    }
    float _404 = dot(_219, _219);
    float3 _600;
    if (_404 > 1.0000000031710768509710513471353e-30)
    {
        _600 = _219 * rsqrt(_404);
    }
    else
    {
        _600 = _599;
    }
    float3 _601;
    if (_226)
    {
        _601 = in.v_normal * rsqrt(_225);
    }
    else
    {
        _601 = _600;
    }
    float3 _264 = float3(material.diffuse_color) * material.diffuse_intensity;
    float3 _272 = float3(material.specular_color) * material.specular_intensity;
    float3 _275 = -_600;
    float3 _277 = reflect(_275, _601);
    float3 _603;
    _603 = float3(material.ambient_color) * material.ambient_intensity;
    float3 _620;
    for (int _602 = 0; _602 < 1; _603 = _620, _602++)
    {
        float3 _292 = lighting.lights[_602].position.xyz - in.v_position;
        float _440 = dot(_292, _292);
        float3 _610;
        if (_440 > 1.0000000031710768509710513471353e-30)
        {
            _610 = _292 * rsqrt(_440);
        }
        else
        {
            _610 = _601;
        }
        float _300 = dot(_601, _610);
        float3 _311 = _603 + ((_264 * lighting.lights[_602].diffuse.xyz) * fast::max(_300, 0.0));
        if (_300 > 0.0)
        {
            float _320 = fast::max(dot(_277, _610), 0.0);
            float _614;
            do
            {
                if (material.specular_power <= 0.0)
                {
                    _614 = 1.0;
                    break;
                }
                float _613;
                if (_320 > 0.0)
                {
                    _613 = exp2(material.specular_power * log2(_320));
                }
                else
                {
                    _613 = 0.0;
                }
                _614 = _613;
                break;
            } while(false);
            _620 = _311 + ((_272 * lighting.lights[_602].specular.xyz) * _614);
        }
        else
        {
            _620 = _311;
        }
    }
    float3 _353 = _275 - (_601 * (2.0 * dot(_601, _275)));
    float3 param = in.v_position;
    float3 param_1 = _353;
    float3 _609;
    do
    {
        float3 _477 = material.box_min.xyz;
        float3 _478 = material.box_max.xyz;
        bool _495 = any(in.v_position < material.box_min.xyz);
        bool _503;
        if (!_495)
        {
            _503 = any(in.v_position > material.box_max.xyz);
        }
        else
        {
            _503 = _495;
        }
        if (_503)
        {
            _609 = _353;
            break;
        }
        float _605;
        _605 = 3.0000000054977557577780399428115e+38;
        float _621;
        for (int _604 = 0; _604 < 3; _605 = _621, _604++)
        {
            if (param_1[_604] > 0.0)
            {
                _621 = fast::min(_605, (_478[_604] - param[_604]) / param_1[_604]);
            }
            else
            {
                float _622;
                if (param_1[_604] < 0.0)
                {
                    _622 = fast::min(_605, (_477[_604] - param[_604]) / param_1[_604]);
                }
                else
                {
                    _622 = _605;
                }
                _621 = _622;
            }
        }
        float3 _565 = (in.v_position + (_353 * fast::max(_605, 0.0))) - material.probe_center.xyz;
        float _584 = fast::max(fast::max(abs(_565.x), abs(_565.y)), abs(_565.z));
        float3 _606;
        if (_584 > 1.0000000031710768509710513471353e-30)
        {
            _606 = _565 / float3(_584);
        }
        else
        {
            _606 = _353;
        }
        _609 = _606;
        break;
    } while(false);
    out.out_color = float4(mix(_603, environment.sample(environmentSmplr, _609, level(0.0)).xyz, float3(fast::clamp(material.reflectance, 0.0, 1.0))), 1.0);
    return out;
}

