cbuffer Probe : register(b3)
{
    float4 probe_center : packoffset(c0);
    float probe_radius : packoffset(c1);
};

cbuffer Lighting : register(b1)
{
    float4 lighting_eye : packoffset(c0);
};

cbuffer Material : register(b2)
{
    float material_reflectance : packoffset(c0);
};

TextureCube<float4> environment : register(t5);
SamplerState _environment_sampler : register(s5);

static float3 v_position;
static float3 v_normal;
static float4 out_color;

struct SPIRV_Cross_Input
{
    float3 v_position : TEXCOORD0;
    float3 v_normal : TEXCOORD1;
};

struct SPIRV_Cross_Output
{
    float4 out_color : SV_Target0;
};

void frag_main()
{
    float3 _173 = lighting_eye.xyz - v_position;
    float _179 = dot(v_normal, v_normal);
    bool _180 = _179 > 1.0000000031710768509710513471353e-30f;
    float3 _391;
    if (_180)
    {
        _391 = normalize(v_normal);
    }
    else
    {
        _391 = float3(0.0f, 1.0f, 0.0f);
    }
    float _252 = dot(_173, _173);
    float3 _392;
    if (_252 > 1.0000000031710768509710513471353e-30f)
    {
        _392 = _173 * rsqrt(_252);
    }
    else
    {
        _392 = _391;
    }
    float3 _393;
    if (_180)
    {
        _393 = v_normal * rsqrt(_179);
    }
    else
    {
        _393 = _392;
    }
    float3 _203 = -_392;
    float3 _213 = _203 - (_393 * (2.0f * dot(_393, _203)));
    float3 _303 = (v_position - probe_center.xyz) / max(probe_radius, 1.0000000031710768509710513471353e-30f).xxx;
    float _314 = max(max(abs(_303.x), abs(_303.y)), abs(_303.z));
    float3 _394;
    if (_314 > 1.0f)
    {
        _394 = _303 / _314.xxx;
    }
    else
    {
        _394 = _303;
    }
    float _325 = dot(_394, _394);
    float3 _395;
    if (_325 > 1.0f)
    {
        _395 = _394 * rsqrt(_325);
    }
    else
    {
        _395 = _394;
    }
    float _336 = dot(_395, _213);
    float3 _355 = _395 + (_213 * max((-_336) + sqrt(max(mad(_336, _336, 1.0f - dot(_395, _395)), 0.0f)), 0.0f));
    float _373 = max(max(abs(_355.x), abs(_355.y)), abs(_355.z));
    float3 _396;
    if (_373 > 1.0000000031710768509710513471353e-30f)
    {
        _396 = _355 / _373.xxx;
    }
    else
    {
        _396 = _213;
    }
    out_color = float4(environment.SampleLevel(_environment_sampler, _396, 0.0f).xyz * clamp(material_reflectance, 0.0f, 1.0f), 1.0f);
}

SPIRV_Cross_Output main(SPIRV_Cross_Input stage_input)
{
    v_position = stage_input.v_position;
    v_normal = stage_input.v_normal;
    frag_main();
    SPIRV_Cross_Output stage_output;
    stage_output.out_color = out_color;
    return stage_output;
}
