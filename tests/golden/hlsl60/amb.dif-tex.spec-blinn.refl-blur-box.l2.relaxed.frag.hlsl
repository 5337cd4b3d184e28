struct PointLight
{
    float4 position;
    float4 diffuse;
    float4 specular;
};

cbuffer Probe : register(b3, space0)
{
    float4 probe_center : packoffset(c0);
    float4 probe_box_min : packoffset(c1);
    float4 probe_box_max : packoffset(c2);
};

cbuffer Lighting : register(b1, space0)
{
    float4 lighting_eye : packoffset(c0);
    PointLight lighting_lights[2] : packoffset(c1);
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
    float4 material_environment_lod : packoffset(c4);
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
    float3 _238 = lighting_eye.xyz - v_position;
    float _244 = dot(v_normal, v_normal);
    bool _245 = _244 > 1.0000000031710768509710513471353e-30f;
    float3 _768;
    if (_245)
    {
        _768 = normalize(v_normal);
    }
    else
    {
        _768 = float3(0.0f, 1.0f, 0.0f);
    }
    float _490 = dot(_238, _238);
    float3 _769;
    if (_490 > 1.0000000031710768509710513471353e-30f)
    {
        _769 = _238 * rsqrt(_490);
    }
    else
    {
        _769 = _768;
    }
    float3 _770;
    if (_245)
    {
        _770 = v_normal * rsqrt(_244);
    }
    else
    {
        _770 = _769;
    }
    float4 _293 = diffuse_texture.Sample(_diffuse_texture_sampler, v_uv);
    float3 _536 = clamp((_293.xyz * material_diffuse_color) * material_diffuse_intensity, 0.0f.xxx, 65504.0f.xxx);
    float3 _542 = clamp(material_specular_color * material_specular_intensity, 0.0f.xxx, 65504.0f.xxx);
    float3 _772;
    _772 = clamp(clamp(material_ambient_color * material_ambient_intensity, 0.0f.xxx, 65504.0f.xxx), 0.0f.xxx, 65504.0f.xxx);
    float3 _626;
    for (int _771 = 0; _771 < 2; _772 = _626, _771++)
    {
        float3 _327 = lighting_lights[_771].position.xyz - v_position;
        float _550 = dot(_327, _327);
        float3 _780;
        if (_550 > 1.0000000031710768509710513471353e-30f)
        {
            _780 = _327 * rsqrt(_550);
        }
        else
        {
            _780 = _770;
        }
        float _341 = dot(_770, _780);
        float3 _352 = _780 + _769;
        float _580 = dot(_352, _352);
        float3 _783;
        if (_580 > 1.0000000031710768509710513471353e-30f)
        {
            _783 = _352 * rsqrt(_580);
        }
        else
        {
            _783 = _780;
        }
        float _786;
        if (_341 > 0.0f)
        {
            float _368 = max(dot(_770, _783), 0.0f);
            float _785;
            do
            {
                if (material_specular_power <= 0.0f)
                {
                    _785 = 1.0f;
                    break;
                }
                float _784;
                if (_368 > 0.0f)
                {
                    _784 = exp2(material_specular_power * log2(min(_368, 1.0f)));
                }
                else
                {
                    _784 = 0.0f;
                }
                _785 = _784;
                break;
            } while(false);
            _786 = _785;
        }
        else
        {
            _786 = 0.0f;
        }
        _626 = clamp(clamp(_772 + clamp((_536 * lighting_lights[_771].diffuse.xyz) * max(_341, 0.0f), 0.0f.xxx, 65504.0f.xxx), 0.0f.xxx, 65504.0f.xxx) + clamp((_542 * lighting_lights[_771].specular.xyz) * _786, 0.0f.xxx, 65504.0f.xxx), 0.0f.xxx, 65504.0f.xxx);
    }
    float3 _397 = -_769;
    float3 _407 = _397 - (_770 * (2.0f * dot(_770, _397)));
    float3 _644 = clamp(v_position, probe_box_min.xyz, probe_box_max.xyz);
    float3 _630 = _644;
    float3 _631 = _407;
    float3 _660 = probe_box_min.xyz;
    float3 _661 = probe_box_max.xyz;
    float _774;
    _774 = 3.0000000054977557577780399428115e+38f;
    float _795;
    for (int _773 = 0; _773 < 3; _774 = _795, _773++)
    {
        if (_631[_773] > 0.0f)
        {
            _795 = min(_774, (_661[_773] - _630[_773]) / _631[_773]);
        }
        else
        {
            float _796;
            if (_631[_773] < 0.0f)
            {
                _796 = min(_774, (_660[_773] - _630[_773]) / _631[_773]);
            }
            else
            {
                _796 = _774;
            }
            _795 = _796;
        }
    }
    float3 _656 = (_644 + (_407 * max(_774, 0.0f))) - probe_center.xyz;
    float _736 = max(max(abs(_656.x), abs(_656.y)), abs(_656.z));
    float3 _775;
    if (_736 > 1.0000000031710768509710513471353e-30f)
    {
        _775 = _656 / _736.xxx;
    }
    else
    {
        _775 = _407;
    }
    float _417 = clamp(material_gloss, 0.0f, 1.0f);
    float _776;
    if (_417 > material_environment_lod.y)
    {
        _776 = material_environment_lod.x;
    }
    else
    {
        _776 = material_environment_lod.z;
    }
    out_color = float4(clamp(lerp(_772, clamp(environment.SampleLevel(_environment_sampler, _775, clamp(mad(material_environment_lod.y - _417, _776, 1.0f), 0.0f, material_environment_lod.w)).xyz, 0.0f.xxx, 65504.0f.xxx), clamp(material_reflectance, 0.0f, 1.0f).xxx), 0.0f.xxx, 65504.0f.xxx), 1.0f);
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
