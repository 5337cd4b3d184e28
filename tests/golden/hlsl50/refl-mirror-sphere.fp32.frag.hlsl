cbuffer Material : register(b2)
{
    float material_reflectance : packoffset(c0);
    float4 material_probe_center : packoffset(c1);
    float material_sphere_radius : packoffset(c2);
};

cbuffer Lighting : register(b1)
{
    float4 lighting_eye : packoffset(c0);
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
    float3 _146 = lighting_eye.xyz - v_position;
    float _152 = dot(v_normal, v_normal);
    bool _153 = _152 > 1.0000000031710768509710513471353e-30f;
    float3 _341;
    if (_153)
    {
        _341 = normalize(v_normal);
    }
    else
    {
        _341 = float3(0.0f, 1.0f, 0.0f);
    }
    float _229 = dot(_146, _146);
    float3 _342;
    if (_229 > 1.0000000031710768509710513471353e-30f)
    {
        _342 = _146 * rsqrt(_229);
    }
    else
    {
        _342 = _341;
    }
    float3 _343;
    if (_153)
    {
        _343 = v_normal * rsqrt(_152);
    }
    else
    {
        _343 = _342;
    }
    float3 _176 = -_342;
    float3 _186 = _176 - (_343 * (2.0f * dot(_343, _176)));
    float3 _345;
    do
    {
        float3 _280 = (v_position - material_probe_center.xyz) / material_sphere_radius.xxx;
        float _283 = dot(_280, _280);
        if ((_283 - 1.0f) > 0.0f)
        {
            _345 = _186;
            break;
        }
        float _292 = dot(_280, _186);
        float3 _307 = _280 + (_186 * ((-_292) + sqrt(max(mad(_292, _292, 1.0f - _283), 0.0f))));
        float _326 = max(max(abs(_307.x), abs(_307.y)), abs(_307.z));
        float3 _344;
        if (_326 > 1.0000000031710768509710513471353e-30f)
        {
            _344 = _307 / _326.xxx;
        }
        else
        {
            _344 = _186;
        }
        _345 = _344;
        break;
    } while(false);
    out_color = float4(environment.SampleLevel(_environment_sampler, _345, 0.0f).xyz * clamp(material_reflectance, 0.0f, 1.0f), 1.0f);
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
