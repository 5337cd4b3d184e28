cbuffer Transform : register(b0, space0)
{
    row_major float4x4 transform_model : packoffset(c0);
    row_major float4x4 transform_view_proj : packoffset(c4);
    row_major float4x4 transform_normal_matrix : packoffset(c8);
};


static float4 gl_Position;
static float3 in_position;
static float3 v_position;
static float3 v_normal;
static float3 in_normal;

struct SPIRV_Cross_Input
{
    float3 in_position : TEXCOORD0;
    float3 in_normal : TEXCOORD1;
};

struct SPIRV_Cross_Output
{
    float3 v_position : TEXCOORD0;
    float3 v_normal : TEXCOORD1;
    float4 gl_Position : SV_Position;
};

void vert_main()
{
    float4 _28 = mul(float4(in_position, 1.0f), transform_model);
    v_position = _28.xyz;
    v_normal = mul(in_normal, float3x3(transform_normal_matrix[0].xyz, transform_normal_matrix[1].xyz, transform_normal_matrix[2].xyz));
    gl_Position = mul(_28, transform_view_proj);
}

SPIRV_Cross_Output main(SPIRV_Cross_Input stage_input)
{
    in_position = stage_input.in_position;
    in_normal = stage_input.in_normal;
    vert_main();
    SPIRV_Cross_Output stage_output;
    stage_output.gl_Position = gl_Position;
    stage_output.v_position = v_position;
    stage_output.v_normal = v_normal;
    return stage_output;
}
