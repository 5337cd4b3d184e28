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
    float gloss;
    float environment_levels;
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
    PointLight lights[2];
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

fragment main0_out main0(main0_in in [[stage_in]], constant Lighting& lighting [[buffer(17)]], constant Material& material [[buffer(18)]], texture2d<float> diffuse_texture [[texture(2)]], texturecube<float> environment [[texture(5)]], sampler diffuse_textureSmplr [[sampler(2)]], sampler environmentSmplr [[sampler(5)]])
{
    main0_out out = {};
    float3 _232 = lighting.eye.xyz - in.v_position;
    float _238 = dot(in.v_normal, in.v_normal);
    bool _239 = _238 > 1.0000000031710768509710513471353e-30;
    float3 _729;
    if (_239)
    {
        _729 = fast::normalize(in.v_normal);
    }
    else
    {
        _729 = float3(0.0, 1.0, 0.0);
    }
    float _456 = dot(_232, _232);
    float3 _730;
    if (_456 > 1.0000000031710768509710513471353e-30)
    {
        _730 = _232 * rsqrt(_456);
    }
    else
    {
        _730 = _729;
    }
    float3 _731;
    if (_239)
    {
        _731 = in.v_normal * rsqrt(_238);
    }
    else
    {
        _731 = _730;
    }
    float4 _284 = diffuse_texture.sample(diffuse_textureSmplr, in.v_uv);
    float3 _502 = fast::clamp((_284.xyz * float3(material.diffuse_color)) * material.diffuse_intensity, float3(0.0), float3(65504.0));
    float3 _508 = fast::clamp(float3(material.specular_color) * material.specular_intensity, float3(0.0), float3(65504.0));
    float3 _733;
    _733 = fast::clamp(fast::clamp(float3(material.ambient_color) * material.ambient_intensity, float3(0.0), float3(65504.0)), float3(0.0), float3(65504.0));
    float3 _591;
    for (int _732 = 0; _732 < 2; _733 = _591, _732++)
    {
        float3 _319 = lighting.lights[_732].position.xyz - in.v_position;
        float _516 = dot(_319, _319);
        float3 _740;
        if (_516 > 1.0000000031710768509710513471353e-30)
        {
            _740 = _319 * rsqrt(_516);
        }
        else
        {
            _740 = _731;
        }
        float3 _344 = _740 + _730;
        float _546 = dot(_344, _344);
        float3 _743;
        if (_546 > 1.0000000031710768509710513471353e-30)
        {
            _743 = _344 * rsqrt(_546);
        }
        else
        {
            _743 = _740;
        }
        float _353 = fast::max(dot(_731, _743), 0.0);
        float _745;
        do
        {
            if (material.specular_power <= 0.0)
            {
                _745 = 1.0;
                break;
            }
            float _744;
            if (_353 > 0.0)
            {
                _744 = exp2(material.specular_power * log2(_353));
            }
            else
            {
                _744 = 0.0;
            }
            _745 = _744;
            break;
        } while(false);
        _591 = fast::clamp(fast::clamp(_733 + fast::clamp((_502 * lighting.lights[_732].diffuse.xyz) * fast::max(dot(_731, _740), 0.0), float3(0.0), float3(65504.0)), float3(0.0), float3(65504.0)) + fast::clamp((_508 * lighting.lights[_732].specular.xyz) * _745, float3(0.0), float3(65504.0)), float3(0.0), float3(65504.0));
    }
    float3 _380 = -_730;
    float3 _390 = _380 - (_731 * (2.0 * dot(_731, _380)));
    float3 param = in.v_position;
    float3 param_1 = _390;
    float3 _739;
    do
    {
        float3 _595 = material.box_min.xyz;
        float3 _596 = material.box_max.xyz;
        bool _613 = any(in.v_position < material.box_min.xyz);
        bool _621;
        if (!_613)
        {
            _621 = any(in.v_position > material.box_max.xyz);
        }
        else
        {
            _621 = _613;
        }
        if (_621)
        {
            _739 = _390;
            break;
        }
        float _735;
        _735 = 3.0000000054977557577780399428115e+38;
        float _752;
        for (int _734 = 0; _734 < 3; _735 = _752, _734++)
        {
            if (param_1[_734] > 0.0)
            {
                _752 = fast::min(_735, (_596[_734] - param[_734]) / param_1[_734]);
            }
            else
            {
                float _753;
                if (param_1[_734] < 0.0)
                {
                    _753 = fast::min(_735, (_595[_734] - param[_734]) / param_1[_734]);
                }
                else
                {
                    _753 = _735;
                }
                _752 = _753;
            }
        }
        float3 _683 = (in.v_position + (_390 * fast::max(_735, 0.0))) - material.probe_center.xyz;
        float _702 = fast::max(fast::max(abs(_683.x), abs(_683.y)), abs(_683.z));
        float3 _736;
        if (_702 > 1.0000000031710768509710513471353e-30)
        {
            _736 = _683 / float3(_702);
        }
        else
        {
            _736 = _390;
        }
        _739 = _736;
        break;
    } while(false);
    out.out_color = float4(fast::clamp(mix(_733, fast::clamp(environment.sample(environmentSmplr, _739, level((1.0 - fast::clamp(material.gloss, 0.0, 1.0)) * fast::max(material.environment_levels - 1.0, 0.0))).xyz, float3(0.0), float3(65504.0)), float3(fast::clamp(material.reflectance, 0.0, 1.0))), float3(0.0), float3(65504.0)), 1.0);
    return out;
}

