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
    PointLight lighting_lights[1] : packoffset(c1);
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
    float3 _225 = lighting_eye.xyz - v_position;
    float _231 = dot(v_normal, v_normal);
    bool _232 = _231 > 1.0000000031710768509710513471353e-30f;
    float3 _605;
    if (_232)
    {
        _605 = normalize(v_normal);
    }
    else
    {
        _605 = float3(0.0f, 1.0f, 0.0f);
    }
    float _410 = dot(_225, _225);
    float3 _606;
    if (_410 > 1.0000000031710768509710513471353e-30f)
    {
        _606 = _225 * rsqrt(_410);
    }
    else
    {
        _606 = _605;
    }
    float3 _607;
    if (_232)
    {
        _607 = v_normal * rsqrt(_231);
    }
    else
    {
        _607 = _606;
    }
    float3 _272 = material_diffuse_color * material_diffuse_intensity;
    float3 _280 = material_specular_color * material_specular_intensity;
    float3 _283 = -_606;
    float3 _285 = reflect(_283, _607);
    float3 _609;
    _609 = material_ambient_color * material_ambient_intensity;
    float3 _347;
    for (int _608 = 0; _608 < 1; _609 = _347, _608++)
    {
        float3 _300 = lighting_lights[_608].position.xyz - v_position;
        float _446 = dot(_300, _300);
        float3 _615;
        if (_446 > 1.0000000031710768509710513471353e-30f)
        {
            _615 = _300 * rsqrt(_446);
        }
        else
        {
            _615 = _607;
        }
        float _313 = dot(_607, _615);
        float _620;
        if (_313 > 0.0f)
        {
            float _329 = max(dot(_285, _615), 0.0f);
            float _619;
            do
            {
                if (material_specular_power <= 0.0f)
                {
                    _619 = 1.0f;
                    break;
                }
                float _618;
                if (_329 > 0.0f)
                {
                    _618 = exp2(material_specular_power * log2(min(_329, 1.0f)));
                }
                else
                {
                    _618 = 0.0f;
                }
                _619 = _618;
                break;
            } while(false);
            _620 = _619;
        }
        else
        {
            _620 = 0.0f;
        }
        _347 = (_609 + ((_272 * lighting_lights[_608].diffuse.xyz) * max(_313, 0.0f))) + ((_280 * lighting_lights[_608].specular.xyz) * _620);
    }
    float3 _364 = _283 - (_607 * (2.0f * dot(_607, _283)));
    float3 _498 = clamp(v_position, probe_box_min.xyz, probe_box_max.xyz);
    float3 _484 = _498;
    float3 _485 = _364;
    float3 _514 = probe_box_min.xyz;
    float3 _515 = probe_box_max.xyz;
    float _611;
    _611 = 3.0000000054977557577780399428115e+38f;
    float _627;
    for (int _610 = 0; _610 < 3; _611 = _627, _610++)
    {
        if (_485[_610] > 0.0f)
        {
            _627 = min(_611, (_515[_610] - _484[_610]) / _485[_610]);
        }
        else
        {
            float _628;
            if (_485[_610] < 0.0f)
            {
                _628 = min(_611, (_514[_610] - _484[_610]) / _485[_610]);
            }
            else
            {
                _628 = _611;
            }
            _627 = _628;
        }
    }
    float3 _510 = (_498 + (_364 * max(_611, 0.0f))) - probe_center.xyz;
    float _590 = max(max(abs(_510.x), abs(_510.y)), abs(_510.z));
    float3 _612;
    if (_590 > 1.0000000031710768509710513471353e-30f)
    {
        _612 = _510 / _590.xxx;
    }
    else
    {
        _612 = _364;
    }
    out_color = float4(lerp(_609, environment.SampleLevel(_environment_sampler, _612, 0.0f).xyz, clamp(material_reflectance, 0.0f, 1.0f).xxx), 1.0f);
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
