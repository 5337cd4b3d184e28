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
    float3 _220 = lighting_eye.xyz - v_position;
    float _226 = dot(v_normal, v_normal);
    bool _227 = _226 > 1.0000000031710768509710513471353e-30f;
    float3 _595;
    if (_227)
    {
        _595 = normalize(v_normal);
    }
    else
    {
        _595 = float3(0.0f, 1.0f, 0.0f);
    }
    float _399 = dot(_220, _220);
    float3 _596;
    if (_399 > 1.0000000031710768509710513471353e-30f)
    {
        _596 = _220 * rsqrt(_399);
    }
    else
    {
        _596 = _595;
    }
    float3 _597;
    if (_227)
    {
        _597 = v_normal * rsqrt(_226);
    }
    else
    {
        _597 = _596;
    }
    float3 _265 = material_diffuse_color * material_diffuse_intensity;
    float3 _273 = material_specular_color * material_specular_intensity;
    float3 _276 = -_596;
    float3 _278 = reflect(_276, _597);
    float3 _599;
    _599 = material_ambient_color * material_ambient_intensity;
    float3 _331;
    for (int _598 = 0; _598 < 1; _599 = _331, _598++)
    {
        float3 _293 = lighting_lights[_598].position.xyz - v_position;
        float _435 = dot(_293, _293);
        float3 _606;
        if (_435 > 1.0000000031710768509710513471353e-30f)
        {
            _606 = _293 * rsqrt(_435);
        }
        else
        {
            _606 = _597;
        }
        float _315 = max(dot(_278, _606), 0.0f);
        float _610;
        do
        {
            if (material_specular_power <= 0.0f)
            {
                _610 = 1.0f;
                break;
            }
            float _609;
            if (_315 > 0.0f)
            {
                _609 = exp2(material_specular_power * log2(min(_315, 1.0f)));
            }
            else
            {
                _609 = 0.0f;
            }
            _610 = _609;
            break;
        } while(false);
        _331 = (_599 + ((_265 * lighting_lights[_598].diffuse.xyz) * max(dot(_597, _606), 0.0f))) + ((_273 * lighting_lights[_598].specular.xyz) * _610);
    }
    float3 _348 = _276 - (_597 * (2.0f * dot(_597, _276)));
    float3 param = v_position;
    float3 param_1 = _348;
    float3 _605;
    do
    {
        float3 _473 = material_box_min.xyz;
        float3 _474 = material_box_max.xyz;
        bool _491 = any(bool3(v_position.x < material_box_min.xyz.x, v_position.y < material_box_min.xyz.y, v_position.z < material_box_min.xyz.z));
        bool _499;
        if (!_491)
        {
            _499 = any(bool3(v_position.x > material_box_max.xyz.x, v_position.y > material_box_max.xyz.y, v_position.z > material_box_max.xyz.z));
        }
        else
        {
            _499 = _491;
        }
        if (_499)
        {
            _605 = _348;
            break;
        }
        float _601;
        _601 = 3.0000000054977557577780399428115e+38f;
        float _615;
        for (int _600 = 0; _600 < 3; _601 = _615, _600++)
        {
            if (param_1[_600] > 0.0f)
            {
                _615 = min(_601, (_474[_600] - param[_600]) / param_1[_600]);
            }
            else
            {
                float _616;
                if (param_1[_600] < 0.0f)
                {
                    _616 = min(_601, (_473[_600] - param[_600]) / param_1[_600]);
                }
                else
                {
                    _616 = _601;
                }
                _615 = _616;
            }
        }
        float3 _561 = (v_position + (_348 * max(_601, 0.0f))) - material_probe_center.xyz;
        float _580 = max(max(abs(_561.x), abs(_561.y)), abs(_561.z));
        float3 _602;
        if (_580 > 1.0000000031710768509710513471353e-30f)
        {
            _602 = _561 / _580.xxx;
        }
        else
        {
            _602 = _348;
        }
        _605 = _602;
        break;
    } while(false);
    out_color = float4(lerp(_599, environment.SampleLevel(_environment_sampler, _605, 0.0f).xyz, clamp(material_reflectance, 0.0f, 1.0f).xxx), 1.0f);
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
