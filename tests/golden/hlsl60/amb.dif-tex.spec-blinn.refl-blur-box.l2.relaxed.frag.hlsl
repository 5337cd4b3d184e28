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
    float material_environment_levels : packoffset(c3.w);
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
    float3 _741;
    if (_245)
    {
        _741 = normalize(v_normal);
    }
    else
    {
        _741 = float3(0.0f, 1.0f, 0.0f);
    }
    float _468 = dot(_238, _238);
    float3 _742;
    if (_468 > 1.0000000031710768509710513471353e-30f)
    {
        _742 = _238 * rsqrt(_468);
    }
    else
    {
        _742 = _741;
    }
    float3 _743;
    if (_245)
    {
        _743 = v_normal * rsqrt(_244);
    }
    else
    {
        _743 = _742;
    }
    float4 _293 = diffuse_texture.Sample(_diffuse_texture_sampler, v_uv);
    float3 _514 = clamp((_293.xyz * material_diffuse_color) * material_diffuse_intensity, 0.0f.xxx, 65504.0f.xxx);
    float3 _520 = clamp(material_specular_color * material_specular_intensity, 0.0f.xxx, 65504.0f.xxx);
    float3 _745;
    _745 = clamp(clamp(material_ambient_color * material_ambient_intensity, 0.0f.xxx, 65504.0f.xxx), 0.0f.xxx, 65504.0f.xxx);
    float3 _604;
    for (int _744 = 0; _744 < 2; _745 = _604, _744++)
    {
        float3 _327 = lighting_lights[_744].position.xyz - v_position;
        float _528 = dot(_327, _327);
        float3 _751;
        if (_528 > 1.0000000031710768509710513471353e-30f)
        {
            _751 = _327 * rsqrt(_528);
        }
        else
        {
            _751 = _743;
        }
        float _341 = dot(_743, _751);
        float3 _352 = _751 + _742;
        float _558 = dot(_352, _352);
        float3 _754;
        if (_558 > 1.0000000031710768509710513471353e-30f)
        {
            _754 = _352 * rsqrt(_558);
        }
        else
        {
            _754 = _751;
        }
        float _757;
        if (_341 > 0.0f)
        {
            float _368 = max(dot(_743, _754), 0.0f);
            float _756;
            do
            {
                if (material_specular_power <= 0.0f)
                {
                    _756 = 1.0f;
                    break;
                }
                float _755;
                if (_368 > 0.0f)
                {
                    _755 = exp2(material_specular_power * log2(min(_368, 1.0f)));
                }
                else
                {
                    _755 = 0.0f;
                }
                _756 = _755;
                break;
            } while(false);
            _757 = _756;
        }
        else
        {
            _757 = 0.0f;
        }
        _604 = clamp(clamp(_745 + clamp((_514 * lighting_lights[_744].diffuse.xyz) * max(_341, 0.0f), 0.0f.xxx, 65504.0f.xxx), 0.0f.xxx, 65504.0f.xxx) + clamp((_520 * lighting_lights[_744].specular.xyz) * _757, 0.0f.xxx, 65504.0f.xxx), 0.0f.xxx, 65504.0f.xxx);
    }
    float3 _397 = -_742;
    float3 _407 = _397 - (_743 * (2.0f * dot(_743, _397)));
    float3 _622 = clamp(v_position, probe_box_min.xyz, probe_box_max.xyz);
    float3 _608 = _622;
    float3 _609 = _407;
    float3 _638 = probe_box_min.xyz;
    float3 _639 = probe_box_max.xyz;
    float _747;
    _747 = 3.0000000054977557577780399428115e+38f;
    float _766;
    for (int _746 = 0; _746 < 3; _747 = _766, _746++)
    {
        if (_609[_746] > 0.0f)
        {
            _766 = min(_747, (_639[_746] - _608[_746]) / _609[_746]);
        }
        else
        {
            float _767;
            if (_609[_746] < 0.0f)
            {
                _767 = min(_747, (_638[_746] - _608[_746]) / _609[_746]);
            }
            else
            {
                _767 = _747;
            }
            _766 = _767;
        }
    }
    float3 _634 = (_622 + (_407 * max(_747, 0.0f))) - probe_center.xyz;
    float _714 = max(max(abs(_634.x), abs(_634.y)), abs(_634.z));
    float3 _748;
    if (_714 > 1.0000000031710768509710513471353e-30f)
    {
        _748 = _634 / _714.xxx;
    }
    else
    {
        _748 = _407;
    }
    out_color = float4(clamp(lerp(_745, clamp(environment.SampleLevel(_environment_sampler, _748, (1.0f - clamp(material_gloss, 0.0f, 1.0f)) * max(material_environment_levels - 1.0f, 0.0f)).xyz, 0.0f.xxx, 65504.0f.xxx), clamp(material_reflectance, 0.0f, 1.0f).xxx), 0.0f.xxx, 65504.0f.xxx), 1.0f);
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
