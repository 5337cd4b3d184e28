cbuffer Probe : register(b3)
{
    float4 probe_center : packoffset(c0);
    float probe_offset_distance : packoffset(c1);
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
    float3 _110 = lighting_eye.xyz - v_position;
    float _116 = dot(v_normal, v_normal);
    bool _117 = _116 > 1.0000000031710768509710513471353e-30f;
    float3 _266;
    if (_117)
    {
        _266 = normalize(v_normal);
    }
    else
    {
        _266 = float3(0.0f, 1.0f, 0.0f);
    }
    float _191 = dot(_110, _110);
    float3 _267;
    if (_191 > 1.0000000031710768509710513471353e-30f)
    {
        _267 = _110 * rsqrt(_191);
    }
    else
    {
        _267 = _266;
    }
    float3 _268;
    if (_117)
    {
        _268 = v_normal * rsqrt(_116);
    }
    else
    {
        _268 = _267;
    }
    float3 _142 = -_267;
    float3 _152 = _142 - (_268 * (2.0f * dot(_268, _142)));
    float3 _234 = (v_position - probe_center.xyz) + (_152 * probe_offset_distance);
    float _251 = max(max(abs(_234.x), abs(_234.y)), abs(_234.z));
    float3 _269;
    if (_251 > 1.0000000031710768509710513471353e-30f)
    {
        _269 = _234 / _251.xxx;
    }
    else
    {
        _269 = _152;
    }
    out_color = float4(environment.SampleLevel(_environment_sampler, _269, 0.0f).xyz * clamp(material_reflectance, 0.0f, 1.0f), 1.0f);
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
