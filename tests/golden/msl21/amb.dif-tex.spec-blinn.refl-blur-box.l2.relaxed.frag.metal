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
    float3 _719;
    if (_239)
    {
        _719 = fast::normalize(in.v_normal);
    }
    else
    {
        _719 = float3(0.0, 1.0, 0.0);
    }
    float _458 = dot(_232, _232);
    float3 _720;
    if (_458 > 1.0000000031710768509710513471353e-30)
    {
        _720 = _232 * rsqrt(_458);
    }
    else
    {
        _720 = _719;
    }
    float3 _721;
    if (_239)
    {
        _721 = in.v_normal * rsqrt(_238);
    }
    else
    {
        _721 = _720;
    }
    float4 _284 = diffuse_texture.sample(diffuse_textureSmplr, in.v_uv);
    float3 _292 = (_284.xyz * float3(material.diffuse_color)) * material.diffuse_intensity;
    float3 _300 = float3(material.specular_color) * material.specular_intensity;
    float3 _723;
    _723 = fast::clamp(fast::clamp(float3(material.ambient_color) * material.ambient_intensity, float3(0.0), float3(65504.0)), float3(0.0), float3(65504.0));
    float3 _743;
    for (int _722 = 0; _722 < 2; _723 = _743, _722++)
    {
        float3 _315 = lighting.lights[_722].position.xyz - in.v_position;
        float _506 = dot(_315, _315);
        float3 _730;
        if (_506 > 1.0000000031710768509710513471353e-30)
        {
            _730 = _315 * rsqrt(_506);
        }
        else
        {
            _730 = _721;
        }
        float _323 = dot(_721, _730);
        float3 _528 = fast::clamp(_723 + fast::clamp((_292 * lighting.lights[_722].diffuse.xyz) * fast::max(_323, 0.0), float3(0.0), float3(65504.0)), float3(0.0), float3(65504.0));
        if (_323 > 0.0)
        {
            float3 _346 = _730 + _720;
            float _536 = dot(_346, _346);
            float3 _733;
            if (_536 > 1.0000000031710768509710513471353e-30)
            {
                _733 = _346 * rsqrt(_536);
            }
            else
            {
                _733 = _730;
            }
            float _355 = fast::max(dot(_721, _733), 0.0);
            float _735;
            do
            {
                if (material.specular_power <= 0.0)
                {
                    _735 = 1.0;
                    break;
                }
                float _734;
                if (_355 > 0.0)
                {
                    _734 = exp2(material.specular_power * log2(_355));
                }
                else
                {
                    _734 = 0.0;
                }
                _735 = _734;
                break;
            } while(false);
            _743 = fast::clamp(_528 + fast::clamp((_300 * lighting.lights[_722].specular.xyz) * _735, float3(0.0), float3(65504.0)), float3(0.0), float3(65504.0));
        }
        else
        {
            _743 = _528;
        }
    }
    float3 _382 = -_720;
    float3 _392 = _382 - (_721 * (2.0 * dot(_721, _382)));
    float3 param = in.v_position;
    float3 param_1 = _392;
    float3 _729;
    do
    {
        float3 _585 = material.box_min.xyz;
        float3 _586 = material.box_max.xyz;
        bool _603 = any(in.v_position < material.box_min.xyz);
        bool _611;
        if (!_603)
        {
            _611 = any(in.v_position > material.box_max.xyz);
        }
        else
        {
            _611 = _603;
        }
        if (_611)
        {
            _729 = _392;
            break;
        }
        float _725;
        _725 = 3.0000000054977557577780399428115e+38;
        float _744;
        for (int _724 = 0; _724 < 3; _725 = _744, _724++)
        {
            if (param_1[_724] > 0.0)
            {
                _744 = fast::min(_725, (_586[_724] - param[_724]) / param_1[_724]);
            }
            else
            {
                float _745;
                if (param_1[_724] < 0.0)
                {
                    _745 = fast::min(_725, (_585[_724] - param[_724]) / param_1[_724]);
                }
                else
                {
                    _745 = _725;
                }
                _744 = _745;
            }
        }
        float3 _673 = (in.v_position + (_392 * fast::max(_725, 0.0))) - material.probe_center.xyz;
        float _692 = fast::max(fast::max(abs(_673.x), abs(_673.y)), abs(_673.z));
        float3 _726;
        if (_692 > 1.0000000031710768509710513471353e-30)
        {
            _726 = _673 / float3(_692);
        }
        else
        {
            _726 = _392;
        }
        _729 = _726;
        break;
    } while(false);
    out.out_color = float4(fast::clamp(mix(_723, fast::clamp(environment.sample(environmentSmplr, _729, level((1.0 - fast::clamp(material.gloss, 0.0, 1.0)) * fast::max(material.environment_levels - 1.0, 0.0))).xyz, float3(0.0), float3(65504.0)), float3(fast::clamp(material.reflectance, 0.0, 1.0))), float3(0.0), float3(65504.0)), 1.0);
    return out;
}

