struct PointLight
{
    float4 position;
    float4 diffuse;
    float4 specular;
};

cbuffer Material : register(b2, space0)
{
    float3 material_ambient_color : packoffset(c0);
    float material_ambient_intensity : packoffset(c0.w);
    float3 material_diffuse_color : packoffset(c1);
    float material_diffuse_intensity : packoffset(c1.w);
    float3 material_specular_color : packoffset(c2);
    float material_specular_intensity : packoffset(c2.w);
    float material_specular_power : packoffset(c3);
    float material_reflectance : packoffset(c3.y);
    float material_gloss : packoffset(c3.z);
    float material_environment_levels : packoffset(c3.w);
    float4 material_probe_center : packoffset(c4);
    float4 material_box_min : packoffset(c5);
    float4 material_box_max : packoffset(c6);
};

cbuffer Lighting : register(b1, space0)
{
    float4 lighting_eye : packoffset(c0);
    PointLight lighting_lights[2] : packoffset(c1);
};

Texture2D<float4> diffuse_texture : register(t2, space0);
SamplerState _diffuse_texture_sampler : register(s2, space0);
TextureCube<float4> environment : register(t5, space0);
SamplerState _environment_sampler : register(s5, space0);

static float3 v_position;
static float3 v_normal;
static float2 v_uv;
static float4 out_color;

struct SPIRV_Cross_Input
{
    float3 v_position : TEXCOORD0;
    float3 v_normal : TEXCOORD1;
    float2 v_uv : TEXCOORD2;
};

struct SPIRV_Cross_Output
{
    float4 out_color : SV_Target0;
};

void frag_main()
{
    float3 _232 = lighting_eye.xyz - v_position;
    float _238 = dot(v_normal, v_normal);
    bool _239 = _238 > 1.0000000031710768509710513471353e-30f;
    float3 _719;
    if (_239)
    {
        _719 = normalize(v_normal);
    }
    else
    {
        _719 = float3(0.0f, 1.0f, 0.0f);
    }
    float _458 = dot(_232, _232);
    float3 _720;
    if (_458 > 1.0000000031710768509710513471353e-30f)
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
        _721 = v_normal * rsqrt(_238);
    }
    else
    {
        _721 = _720;
    }
    float4 _284 = diffuse_texture.Sample(_diffuse_texture_sampler, v_uv);
    float3 _292 = (_284.xyz * material_diffuse_color) * material_diffuse_intensity;
    float3 _300 = material_specular_color * material_specular_intensity;
    float3 _723;
    _723 = clamp(clamp(material_ambient_color * material_ambient_intensity, 0.0f.xxx, 65504.0f.xxx), 0.0f.xxx, 65504.0f.xxx);
    float3 _743;
    for (int _722 = 0; _722 < 2; _723 = _743, _722++)
    {
        float3 _315 = lighting_lights[_722].position.xyz - v_position;
        float _506 = dot(_315, _315);
        float3 _730;
        if (_506 > 1.0000000031710768509710513471353e-30f)
        {
            _730 = _315 * rsqrt(_506);
        }
        else
        {
            _730 = _721;
        }
        float _323 = dot(_721, _730);
        float3 _528 = clamp(_723 + clamp((_292 * lighting_lights[_722].diffuse.xyz) * max(_323, 0.0f), 0.0f.xxx, 65504.0f.xxx), 0.0f.xxx, 65504.0f.xxx);
        if (_323 > 0.0f)
        {
            float3 _346 = _730 + _720;
            float _536 = dot(_346, _346);
            float3 _733;
            if (_536 > 1.0000000031710768509710513471353e-30f)
            {
                _733 = _346 * rsqrt(_536);
            }
            else
            {
                _733 = _730;
            }
            float _355 = max(dot(_721, _733), 0.0f);
            float _735;
            do
            {
                if (material_specular_power <= 0.0f)
                {
                    _735 = 1.0f;
                    break;
                }
                float _734;
                if (_355 > 0.0f)
                {
                    _734 = exp2(material_specular_power * log2(_355));
                }
                else
                {
                    _734 = 0.0f;
                }
                _735 = _734;
                break;
            } while(false);
            _743 = clamp(_528 + clamp((_300 * lighting_lights[_722].specular.xyz) * _735, 0.0f.xxx, 65504.0f.xxx), 0.0f.xxx, 65504.0f.xxx);
        }
        else
        {
            _743 = _528;
        }
    }
    float3 _382 = -_720;
    float3 _392 = _382 - (_721 * (2.0f * dot(_721, _382)));
    float3 param = v_position;
    float3 param_1 = _392;
    float3 _729;
    do
    {
        float3 _585 = material_box_min.xyz;
        float3 _586 = material_box_max.xyz;
        bool _603 = any(bool3(v_position.x < material_box_min.xyz.x, v_position.y < material_box_min.xyz.y, v_position.z < material_box_min.xyz.z));
        bool _611;
        if (!_603)
        {
            _611 = any(bool3(v_position.x > material_box_max.xyz.x, v_position.y > material_box_max.xyz.y, v_position.z > material_box_max.xyz.z));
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
        _725 = 3.0000000054977557577780399428115e+38f;
        float _744;
        for (int _724 = 0; _724 < 3; _725 = _744, _724++)
        {
            if (param_1[_724] > 0.0f)
            {
                _744 = min(_725, (_586[_724] - param[_724]) / param_1[_724]);
            }
            else
            {
                float _745;
                if (param_1[_724] < 0.0f)
                {
                    _745 = min(_725, (_585[_724] - param[_724]) / param_1[_724]);
                }
                else
                {
                    _745 = _725;
                }
                _744 = _745;
            }
        }
        float3 _673 = (v_position + (_392 * max(_725, 0.0f))) - material_probe_center.xyz;
        float _692 = max(max(abs(_673.x), abs(_673.y)), abs(_673.z));
        float3 _726;
        if (_692 > 1.0000000031710768509710513471353e-30f)
        {
            _726 = _673 / _692.xxx;
        }
        else
        {
            _726 = _392;
        }
        _729 = _726;
        break;
    } while(false);
    out_color = float4(clamp(lerp(_723, clamp(environment.SampleLevel(_environment_sampler, _729, (1.0f - clamp(material_gloss, 0.0f, 1.0f)) * max(material_environment_levels - 1.0f, 0.0f)).xyz, 0.0f.xxx, 65504.0f.xxx), clamp(material_reflectance, 0.0f, 1.0f).xxx), 0.0f.xxx, 65504.0f.xxx), 1.0f);
}

SPIRV_Cross_Output main(SPIRV_Cross_Input stage_input)
{
    v_position = stage_input.v_position;
    v_normal = stage_input.v_normal;
    v_uv = stage_input.v_uv;
    frag_main();
    SPIRV_Cross_Output stage_output;
    stage_output.out_color = out_color;
    return stage_output;
}
