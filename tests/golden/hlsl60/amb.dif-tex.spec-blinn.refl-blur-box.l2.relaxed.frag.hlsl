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
    float3 _729;
    if (_239)
    {
        _729 = normalize(v_normal);
    }
    else
    {
        _729 = float3(0.0f, 1.0f, 0.0f);
    }
    float _456 = dot(_232, _232);
    float3 _730;
    if (_456 > 1.0000000031710768509710513471353e-30f)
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
        _731 = v_normal * rsqrt(_238);
    }
    else
    {
        _731 = _730;
    }
    float4 _284 = diffuse_texture.Sample(_diffuse_texture_sampler, v_uv);
    float3 _502 = clamp((_284.xyz * material_diffuse_color) * material_diffuse_intensity, 0.0f.xxx, 65504.0f.xxx);
    float3 _508 = clamp(material_specular_color * material_specular_intensity, 0.0f.xxx, 65504.0f.xxx);
    float3 _733;
    _733 = clamp(clamp(material_ambient_color * material_ambient_intensity, 0.0f.xxx, 65504.0f.xxx), 0.0f.xxx, 65504.0f.xxx);
    float3 _591;
    for (int _732 = 0; _732 < 2; _733 = _591, _732++)
    {
        float3 _319 = lighting_lights[_732].position.xyz - v_position;
        float _516 = dot(_319, _319);
        float3 _740;
        if (_516 > 1.0000000031710768509710513471353e-30f)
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
        if (_546 > 1.0000000031710768509710513471353e-30f)
        {
            _743 = _344 * rsqrt(_546);
        }
        else
        {
            _743 = _740;
        }
        float _353 = max(dot(_731, _743), 0.0f);
        float _745;
        do
        {
            if (material_specular_power <= 0.0f)
            {
                _745 = 1.0f;
                break;
            }
            float _744;
            if (_353 > 0.0f)
            {
                _744 = exp2(material_specular_power * log2(_353));
            }
            else
            {
                _744 = 0.0f;
            }
            _745 = _744;
            break;
        } while(false);
        _591 = clamp(clamp(_733 + clamp((_502 * lighting_lights[_732].diffuse.xyz) * max(dot(_731, _740), 0.0f), 0.0f.xxx, 65504.0f.xxx), 0.0f.xxx, 65504.0f.xxx) + clamp((_508 * lighting_lights[_732].specular.xyz) * _745, 0.0f.xxx, 65504.0f.xxx), 0.0f.xxx, 65504.0f.xxx);
    }
    float3 _380 = -_730;
    float3 _390 = _380 - (_731 * (2.0f * dot(_731, _380)));
    float3 param = v_position;
    float3 param_1 = _390;
    float3 _739;
    do
    {
        float3 _595 = material_box_min.xyz;
        float3 _596 = material_box_max.xyz;
        bool _613 = any(bool3(v_position.x < material_box_min.xyz.x, v_position.y < material_box_min.xyz.y, v_position.z < material_box_min.xyz.z));
        bool _621;
        if (!_613)
        {
            _621 = any(bool3(v_position.x > material_box_max.xyz.x, v_position.y > material_box_max.xyz.y, v_position.z > material_box_max.xyz.z));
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
        _735 = 3.0000000054977557577780399428115e+38f;
        float _752;
        for (int _734 = 0; _734 < 3; _735 = _752, _734++)
        {
            if (param_1[_734] > 0.0f)
            {
                _752 = min(_735, (_596[_734] - param[_734]) / param_1[_734]);
            }
            else
            {
                float _753;
                if (param_1[_734] < 0.0f)
                {
                    _753 = min(_735, (_595[_734] - param[_734]) / param_1[_734]);
                }
                else
                {
                    _753 = _735;
                }
                _752 = _753;
            }
        }
        float3 _683 = (v_position + (_390 * max(_735, 0.0f))) - material_probe_center.xyz;
        float _702 = max(max(abs(_683.x), abs(_683.y)), abs(_683.z));
        float3 _736;
        if (_702 > 1.0000000031710768509710513471353e-30f)
        {
            _736 = _683 / _702.xxx;
        }
        else
        {
            _736 = _390;
        }
        _739 = _736;
        break;
    } while(false);
    out_color = float4(clamp(lerp(_733, clamp(environment.SampleLevel(_environment_sampler, _739, (1.0f - clamp(material_gloss, 0.0f, 1.0f)) * max(material_environment_levels - 1.0f, 0.0f)).xyz, 0.0f.xxx, 65504.0f.xxx), clamp(material_reflectance, 0.0f, 1.0f).xxx), 0.0f.xxx, 65504.0f.xxx), 1.0f);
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
