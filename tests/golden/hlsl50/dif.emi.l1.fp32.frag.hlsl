struct PointLight
{
    float4 position;
    float4 diffuse;
};

cbuffer Material : register(b2)
{
    float3 material_diffuse_color : packoffset(c0);
    float material_diffuse_intensity : packoffset(c0.w);
    float3 material_emissive_color : packoffset(c1);
};

cbuffer Lighting : register(b1)
{
    PointLight lighting_lights[1] : packoffset(c0);
};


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
    float _129 = dot(v_normal, v_normal);
    float3 _159;
    if (_129 > 1.0000000031710768509710513471353e-30f)
    {
        _159 = v_normal * rsqrt(_129);
    }
    else
    {
        _159 = float3(0.0f, 1.0f, 0.0f);
    }
    float3 _63 = material_diffuse_color * material_diffuse_intensity;
    float3 _161;
    _161 = 0.0f.xxx;
    float3 _105;
    for (int _160 = 0; _160 < 1; _161 = _105, _160++)
    {
        float3 _88 = lighting_lights[_160].position.xyz - v_position;
        float _147 = dot(_88, _88);
        float3 _162;
        if (_147 > 1.0000000031710768509710513471353e-30f)
        {
            _162 = _88 * rsqrt(_147);
        }
        else
        {
            _162 = _159;
        }
        _105 = _161 + ((_63 * lighting_lights[_160].diffuse.xyz) * max(dot(_159, _162), 0.0f));
    }
    out_color = float4(max(material_emissive_color, _161), 1.0f);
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
