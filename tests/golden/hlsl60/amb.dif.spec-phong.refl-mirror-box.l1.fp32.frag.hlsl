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
    float4 material_probe_center : packoffset(c4);
    float4 material_box_min : packoffset(c5);
    float4 material_box_max : packoffset(c6);
};

cbuffer Lighting : register(b1, space0)
{
    float4 lighting_eye : packoffset(c0);
    PointLight lighting_lights[1] : packoffset(c1);
};

TextureCube<float4> environment : register(t5, space0);
SamplerState _environment_sampler : register(s5, space0);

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
    float3 _219 = lighting_eye.xyz - v_position;
    float _225 = dot(v_normal, v_normal);
    bool _226 = _225 > 1.0000000031710768509710513471353e-30f;
    float3 _599;
    if (_226)
    {
        _599 = normalize(v_normal);
    }
    else
    {
        _599 = float3(0.0f, 1.0f, 0.0f);
    }
    float _404 = dot(_219, _219);
    float3 _600;
    if (_404 > 1.0000000031710768509710513471353e-30f)
    {
        _600 = _219 * rsqrt(_404);
    }
    else
    {
        _600 = _599;
    }
    float3 _601;
    if (_226)
    {
        _601 = v_normal * rsqrt(_225);
    }
    else
    {
        _601 = _600;
    }
    float3 _264 = material_diffuse_color * material_diffuse_intensity;
    float3 _272 = material_specular_color * material_specular_intensity;
    float3 _275 = -_600;
    float3 _277 = reflect(_275, _601);
    float3 _603;
    _603 = material_ambient_color * material_ambient_intensity;
    float3 _620;
    for (int _602 = 0; _602 < 1; _603 = _620, _602++)
    {
        float3 _292 = lighting_lights[_602].position.xyz - v_position;
        float _440 = dot(_292, _292);
        float3 _610;
        if (_440 > 1.0000000031710768509710513471353e-30f)
        {
            _610 = _292 * rsqrt(_440);
        }
        else
        {
            _610 = _601;
        }
        float _300 = dot(_601, _610);
        float3 _311 = _603 + ((_264 * lighting_lights[_602].diffuse.xyz) * max(_300, 0.0f));
        if (_300 > 0.0f)
        {
            float _320 = max(dot(_277, _610), 0.0f);
            float _614;
            do
            {
                if (material_specular_power <= 0.0f)
                {
                    _614 = 1.0f;
                    break;
                }
                float _613;
                if (_320 > 0.0f)
                {
                    _613 = exp2(material_specular_power * log2(_320));
                }
                else
                {
                    _613 = 0.0f;
                }
                _614 = _613;
                break;
            } while(false);
            _620 = _311 + ((_272 * lighting_lights[_602].specular.xyz) * _614);
        }
        else
        {
            _620 = _311;
        }
    }
    float3 _353 = _275 - (_601 * (2.0f * dot(_601, _275)));
    float3 param = v_position;
    float3 param_1 = _353;
    float3 _609;
    do
    {
        float3 _477 = material_box_min.xyz;
        float3 _478 = material_box_max.xyz;
        bool _495 = any(bool3(v_position.x < material_box_min.xyz.x, v_position.y < material_box_min.xyz.y, v_position.z < material_box_min.xyz.z));
        bool _503;
        if (!_495)
        {
            _503 = any(bool3(v_position.x > material_box_max.xyz.x, v_position.y > material_box_max.xyz.y, v_position.z > material_box_max.xyz.z));
        }
        else
        {
            _503 = _495;
        }
        if (_503)
        {
            _609 = _353;
            break;
        }
        float _605;
        _605 = 3.0000000054977557577780399428115e+38f;
        float _621;
        for (int _604 = 0; _604 < 3; _605 = _621, _604++)
        {
            if (param_1[_604] > 0.0f)
            {
                _621 = min(_605, (_478[_604] - param[_604]) / param_1[_604]);
            }
            else
            {
                float _622;
                if (param_1[_604] < 0.0f)
                {
                    _622 = min(_605, (_477[_604] - param[_604]) / param_1[_604]);
                }
                else
                {
                    _622 = _605;
                }
                _621 = _622;
            }
        }
        float3 _565 = (v_position + (_353 * max(_605, 0.0f))) - material_probe_center.xyz;
        float _584 = max(max(abs(_565.x), abs(_565.y)), abs(_565.z));
        float3 _606;
        if (_584 > 1.0000000031710768509710513471353e-30f)
        {
            _606 = _565 / _584.xxx;
        }
        else
        {
            _606 = _353;
        }
        _609 = _606;
        break;
    } while(false);
    out_color = float4(lerp(_603, environment.SampleLevel(_environment_sampler, _609, 0.0f).xyz, clamp(material_reflectance, 0.0f, 1.0f).xxx), 1.0f);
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
