struct PointLight
{
    float4 position;
    float4 diffuse;
    float4 specular;
};

cbuffer Material : register(b2)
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

cbuffer Lighting : register(b1)
{
    float4 lighting_eye : packoffset(c0);
    PointLight lighting_lights[1] : packoffset(c1);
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
    float3 _219 = lighting_eye.xyz - v_position;
    float _225 = dot(v_normal, v_normal);
    bool _226 = _225 > 1.0000000031710768509710513471353e-30f;
    float3 _593;
    if (_226)
    {
        _593 = normalize(v_normal);
    }
    else
    {
        _593 = float3(0.0f, 1.0f, 0.0f);
    }
    float _398 = dot(_219, _219);
    float3 _594;
    if (_398 > 1.0000000031710768509710513471353e-30f)
    {
        _594 = _219 * rsqrt(_398);
    }
    else
    {
        _594 = _593;
    }
    float3 _595;
    if (_226)
    {
        _595 = v_normal * rsqrt(_225);
    }
    else
    {
        _595 = _594;
    }
    float3 _264 = material_diffuse_color * material_diffuse_intensity;
    float3 _272 = material_specular_color * material_specular_intensity;
    float3 _275 = -_594;
    float3 _277 = reflect(_275, _595);
    float3 _597;
    _597 = material_ambient_color * material_ambient_intensity;
    float3 _330;
    for (int _596 = 0; _596 < 1; _597 = _330, _596++)
    {
        float3 _292 = lighting_lights[_596].position.xyz - v_position;
        float _434 = dot(_292, _292);
        float3 _604;
        if (_434 > 1.0000000031710768509710513471353e-30f)
        {
            _604 = _292 * rsqrt(_434);
        }
        else
        {
            _604 = _595;
        }
        float _314 = max(dot(_277, _604), 0.0f);
        float _608;
        do
        {
            if (material_specular_power <= 0.0f)
            {
                _608 = 1.0f;
                break;
            }
            float _607;
            if (_314 > 0.0f)
            {
                _607 = exp2(material_specular_power * log2(_314));
            }
            else
            {
                _607 = 0.0f;
            }
            _608 = _607;
            break;
        } while(false);
        _330 = (_597 + ((_264 * lighting_lights[_596].diffuse.xyz) * max(dot(_595, _604), 0.0f))) + ((_272 * lighting_lights[_596].specular.xyz) * _608);
    }
    float3 _347 = _275 - (_595 * (2.0f * dot(_595, _275)));
    float3 param = v_position;
    float3 param_1 = _347;
    float3 _603;
    do
    {
        float3 _471 = material_box_min.xyz;
        float3 _472 = material_box_max.xyz;
        bool _489 = any(bool3(v_position.x < material_box_min.xyz.x, v_position.y < material_box_min.xyz.y, v_position.z < material_box_min.xyz.z));
        bool _497;
        if (!_489)
        {
            _497 = any(bool3(v_position.x > material_box_max.xyz.x, v_position.y > material_box_max.xyz.y, v_position.z > material_box_max.xyz.z));
        }
        else
        {
            _497 = _489;
        }
        if (_497)
        {
            _603 = _347;
            break;
        }
        float _599;
        _599 = 3.0000000054977557577780399428115e+38f;
        float _613;
        for (int _598 = 0; _598 < 3; _599 = _613, _598++)
        {
            if (param_1[_598] > 0.0f)
            {
                _613 = min(_599, (_472[_598] - param[_598]) / param_1[_598]);
            }
            else
            {
                float _614;
                if (param_1[_598] < 0.0f)
                {
                    _614 = min(_599, (_471[_598] - param[_598]) / param_1[_598]);
                }
                else
                {
                    _614 = _599;
                }
                _613 = _614;
            }
        }
        float3 _559 = (v_position + (_347 * max(_599, 0.0f))) - material_probe_center.xyz;
        float _578 = max(max(abs(_559.x), abs(_559.y)), abs(_559.z));
        float3 _600;
        if (_578 > 1.0000000031710768509710513471353e-30f)
        {
            _600 = _559 / _578.xxx;
        }
        else
        {
            _600 = _347;
        }
        _603 = _600;
        break;
    } while(false);
    out_color = float4(lerp(_597, environment.SampleLevel(_environment_sampler, _603, 0.0f).xyz, clamp(material_reflectance, 0.0f, 1.0f).xxx), 1.0f);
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
