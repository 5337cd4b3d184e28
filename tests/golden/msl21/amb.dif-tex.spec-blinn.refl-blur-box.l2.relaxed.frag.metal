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
    float3 _233 = lighting.eye.xyz - in.v_position;
    float _239 = dot(in.v_normal, in.v_normal);
    bool _240 = _239 > 1.0000000031710768509710513471353e-30;
    float3 _731;
    if (_240)
    {
        _731 = fast::normalize(in.v_normal);
    }
    else
    {
        _731 = float3(0.0, 1.0, 0.0);
    }
    float _457 = dot(_233, _233);
    float3 _732;
    if (_457 > 1.0000000031710768509710513471353e-30)
    {
        _732 = _233 * rsqrt(_457);
    }
    else
    {
        _732 = _731;
    }
    float3 _733;
    if (_240)
    {
        _733 = in.v_normal * rsqrt(_239);
    }
    else
    {
        _733 = _732;
    }
    float4 _285 = diffuse_texture.sample(diffuse_textureSmplr, in.v_uv);
    float3 _503 = fast::clamp((_285.xyz * float3(material.diffuse_color)) * material.diffuse_intensity, float3(0.0), float3(65504.0));
    float3 _509 = fast::clamp(float3(material.specular_color) * material.specular_intensity, float3(0.0), float3(65504.0));
    float3 _735;
    _735 = fast::clamp(fast::clamp(float3(material.ambient_color) * material.ambient_intensity, float3(0.0), float3(65504.0)), float3(0.0), float3(65504.0));
    float3 _593;
    for (int _734 = 0; _734 < 2; _735 = _593, _734++)
    {
        float3 _320 = lighting.lights[_734].position.xyz - in.v_position;
        float _517 = dot(_320, _320);
        float3 _742;
        if (_517 > 1.0000000031710768509710513471353e-30)
        {
            _742 = _320 * rsqrt(_517);
        }
        else
        {
            _742 = _733;
        }
        float3 _345 = _742 + _732;
        float _547 = dot(_345, _345);
        float3 _745;
        if (_547 > 1.0000000031710768509710513471353e-30)
        {
            _745 = _345 * rsqrt(_547);
        }
        else
        {
            _745 = _742;
        }
        float _354 = fast::max(dot(_733, _745), 0.0);
        float _747;
        do
        {
            if (material.specular_power <= 0.0)
            {
                _747 = 1.0;
                break;
            }
            float _746;
            if (_354 > 0.0)
            {
                _746 = exp2(material.specular_power * log2(fast::min(_354, 1.0)));
            }
            else
            {
                _746 = 0.0;
            }
            _747 = _746;
            break;
        } while(false);
        _593 = fast::clamp(fast::clamp(_735 + fast::clamp((_503 * lighting.lights[_734].diffuse.xyz) * fast::max(dot(_733, _742), 0.0), float3(0.0), float3(65504.0)), float3(0.0), float3(65504.0)) + fast::clamp((_509 * lighting.lights[_734].specular.xyz) * _747, float3(0.0), float3(65504.0)), float3(0.0), float3(65504.0));
    }
    float3 _381 = -_732;
    float3 _391 = _381 - (_733 * (2.0 * dot(_733, _381)));
    float3 param = in.v_position;
    float3 param_1 = _391;
    float3 _741;
    do
    {
        float3 _597 = material.box_min.xyz;
        float3 _598 = material.box_max.xyz;
        bool _615 = any(in.v_position < material.box_min.xyz);
        bool _623;
        if (!_615)
        {
            _623 = any(in.v_position > material.box_max.xyz);
        }
        else
        {
            _623 = _615;
        }
        if (_623)
        {
            _741 = _391;
            break;
        }
        float _737;
        _737 = 3.0000000054977557577780399428115e+38;
        float _754;
        for (int _736 = 0; _736 < 3; _737 = _754, _736++)
        {
            if (param_1[_736] > 0.0)
            {
                _754 = fast::min(_737, (_598[_736] - param[_736]) / param_1[_736]);
            }
            else
            {
                float _755;
                if (param_1[_736] < 0.0)
                {
                    _755 = fast::min(_737, (_597[_736] - param[_736]) / param_1[_736]);
                }
                else
                {
                    _755 = _737;
                }
                _754 = _755;
            }
        }
        float3 _685 = (in.v_position + (_391 * fast::max(_737, 0.0))) - material.probe_center.xyz;
        float _704 = fast::max(fast::max(abs(_685.x), abs(_685.y)), abs(_685.z));
        float3 _738;
        if (_704 > 1.0000000031710768509710513471353e-30)
        {
            _738 = _685 / float3(_704);
        }
        else
        {
            _738 = _391;
        }
        _741 = _738;
        break;
    } while(false);
    out.out_color = float4(fast::clamp(mix(_735, fast::clamp(environment.sample(environmentSmplr, _741, level((1.0 - fast::clamp(material.gloss, 0.0, 1.0)) * fast::max(material.environment_levels - 1.0, 0.0))).xyz, float3(0.0), float3(65504.0)), float3(fast::clamp(material.reflectance, 0.0, 1.0))), float3(0.0), float3(65504.0)), 1.0);
    return out;
}

