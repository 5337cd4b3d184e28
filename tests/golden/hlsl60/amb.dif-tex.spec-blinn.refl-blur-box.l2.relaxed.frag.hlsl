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
    float3 _233 = lighting_eye.xyz - v_position;
    float _239 = dot(v_normal, v_normal);
    bool _240 = _239 > 1.0000000031710768509710513471353e-30f;
    float3 _731;
    if (_240)
    {
        _731 = normalize(v_normal);
    }
    else
    {
        _731 = float3(0.0f, 1.0f, 0.0f);
    }
    float _457 = dot(_233, _233);
    float3 _732;
    if (_457 > 1.0000000031710768509710513471353e-30f)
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
        _733 = v_normal * rsqrt(_239);
    }
    else
    {
        _733 = _732;
    }
    float4 _285 = diffuse_texture.Sample(_diffuse_texture_sampler, v_uv);
    float3 _503 = clamp((_285.xyz * material_diffuse_color) * material_diffuse_intensity, 0.0f.xxx, 65504.0f.xxx);
    float3 _509 = clamp(material_specular_color * material_specular_intensity, 0.0f.xxx, 65504.0f.xxx);
    float3 _735;
    _735 = clamp(clamp(material_ambient_color * material_ambient_intensity, 0.0f.xxx, 65504.0f.xxx), 0.0f.xxx, 65504.0f.xxx);
    float3 _593;
    for (int _734 = 0; _734 < 2; _735 = _593, _734++)
    {
        float3 _320 = lighting_lights[_734].position.xyz - v_position;
        float _517 = dot(_320, _320);
        float3 _742;
        if (_517 > 1.0000000031710768509710513471353e-30f)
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
        if (_547 > 1.0000000031710768509710513471353e-30f)
        {
            _745 = _345 * rsqrt(_547);
        }
        else
        {
            _745 = _742;
        }
        float _354 = max(dot(_733, _745), 0.0f);
        float _747;
        do
        {
            if (material_specular_power <= 0.0f)
            {
                _747 = 1.0f;
                break;
            }
            float _746;
            if (_354 > 0.0f)
            {
                _746 = exp2(material_specular_power * log2(min(_354, 1.0f)));
            }
            else
            {
                _746 = 0.0f;
            }
            _747 = _746;
            break;
        } while(false);
        _593 = clamp(clamp(_735 + clamp((_503 * lighting_lights[_734].diffuse.xyz) * max(dot(_733, _742), 0.0f), 0.0f.xxx, 65504.0f.xxx), 0.0f.xxx, 65504.0f.xxx) + clamp((_509 * lighting_lights[_734].specular.xyz) * _747, 0.0f.xxx, 65504.0f.xxx), 0.0f.xxx, 65504.0f.xxx);
    }
    float3 _381 = -_732;
    float3 _391 = _381 - (_733 * (2.0f * dot(_733, _381)));
    float3 param = v_position;
    float3 param_1 = _391;
    float3 _741;
    do
    {
        float3 _597 = material_box_min.xyz;
        float3 _598 = material_box_max.xyz;
        bool _615 = any(bool3(v_position.x < material_box_min.xyz.x, v_position.y < material_box_min.xyz.y, v_position.z < material_box_min.xyz.z));
        bool _623;
        if (!_615)
        {
            _623 = any(bool3(v_position.x > material_box_max.xyz.x, v_position.y > material_box_max.xyz.y, v_position.z > material_box_max.xyz.z));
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
        _737 = 3.0000000054977557577780399428115e+38f;
        float _754;
        for (int _736 = 0; _736 < 3; _737 = _754, _736++)
        {
            if (param_1[_736] > 0.0f)
            {
                _754 = min(_737, (_598[_736] - param[_736]) / param_1[_736]);
            }
            else
            {
                float _755;
                if (param_1[_736] < 0.0f)
                {
                    _755 = min(_737, (_597[_736] - param[_736]) / param_1[_736]);
                }
                else
                {
                    _755 = _737;
                }
                _754 = _755;
            }
        }
        float3 _685 = (v_position + (_391 * max(_737, 0.0f))) - material_probe_center.xyz;
        float _704 = max(max(abs(_685.x), abs(_685.y)), abs(_685.z));
        float3 _738;
        if (_704 > 1.0000000031710768509710513471353e-30f)
        {
            _738 = _685 / _704.xxx;
        }
        else
        {
            _738 = _391;
        }
        _741 = _738;
        break;
    } while(false);
    out_color = float4(clamp(lerp(_735, clamp(environment.SampleLevel(_environment_sampler, _741, (1.0f - clamp(material_gloss, 0.0f, 1.0f)) * max(material_environment_levels - 1.0f, 0.0f)).xyz, 0.0f.xxx, 65504.0f.xxx), clamp(material_reflectance, 0.0f, 1.0f).xxx), 0.0f.xxx, 65504.0f.xxx), 1.0f);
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
