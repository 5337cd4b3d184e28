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
    float material_gloss : packoffset(c3.z);
    float material_environment_levels : packoffset(c3.w);
};

TextureCube<float4> probe_distance : register(t6, space0);
SamplerState _probe_distance_sampler : register(s6, space0);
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
    float3 _433 = lighting_eye.xyz - v_position;
    float _439 = dot(v_normal, v_normal);
    bool _440 = _439 > 1.0000000031710768509710513471353e-30f;
    float3 _1235;
    if (_440)
    {
        _1235 = normalize(v_normal);
    }
    else
    {
        _1235 = float3(0.0f, 1.0f, 0.0f);
    }
    float _645 = dot(_433, _433);
    float3 _1236;
    if (_645 > 1.0000000031710768509710513471353e-30f)
    {
        _1236 = _433 * rsqrt(_645);
    }
    else
    {
        _1236 = _1235;
    }
    float3 _1237;
    if (_440)
    {
        _1237 = v_normal * rsqrt(_439);
    }
    else
    {
        _1237 = _1236;
    }
    float3 _480 = material_diffuse_color * material_diffuse_intensity;
    float3 _487 = material_specular_color * material_specular_intensity;
    float3 _490 = -_1236;
    float3 _492 = reflect(_490, _1237);
    float3 _1239;
    _1239 = material_ambient_color * material_ambient_intensity;
    float3 _554;
    for (int _1238 = 0; _1238 < 1; _1239 = _554, _1238++)
    {
        float3 _507 = lighting_lights[_1238].position.xyz - v_position;
        float _681 = dot(_507, _507);
        float3 _1290;
        if (_681 > 1.0000000031710768509710513471353e-30f)
        {
            _1290 = _507 * rsqrt(_681);
        }
        else
        {
            _1290 = _1237;
        }
        float _520 = dot(_1237, _1290);
        float _1295;
        if (_520 > 0.0f)
        {
            float _536 = max(dot(_492, _1290), 0.0f);
            float _1294;
            do
            {
                if (material_specular_power <= 0.0f)
                {
                    _1294 = 1.0f;
                    break;
                }
                float _1293;
                if (_536 > 0.0f)
                {
                    _1293 = exp2(material_specular_power * log2(min(_536, 1.0f)));
                }
                else
                {
                    _1293 = 0.0f;
                }
                _1294 = _1293;
                break;
            } while(false);
            _1295 = _1294;
        }
        else
        {
            _1295 = 0.0f;
        }
        _554 = (_1239 + ((_480 * lighting_lights[_1238].diffuse.xyz) * max(_520, 0.0f))) + ((_487 * lighting_lights[_1238].specular.xyz) * _1295);
    }
    float3 _571 = _490 - (_1237 * (2.0f * dot(_1237, _490)));
    float3 _1259;
    float _1260;
    do
    {
        float3 _758 = clamp(v_position, probe_box_min.xyz, probe_box_max.xyz);
        float3 _723 = _758;
        float3 _724 = _571;
        float3 _850 = probe_box_min.xyz;
        float3 _851 = probe_box_max.xyz;
        float _1241;
        _1241 = 3.0000000054977557577780399428115e+38f;
        float _1302;
        for (int _1240 = 0; _1240 < 3; _1241 = _1302, _1240++)
        {
            if (_724[_1240] > 0.0f)
            {
                _1302 = min(_1241, (_851[_1240] - _723[_1240]) / _724[_1240]);
            }
            else
            {
                float _1303;
                if (_724[_1240] < 0.0f)
                {
                    _1303 = min(_1241, (_850[_1240] - _723[_1240]) / _724[_1240]);
                }
                else
                {
                    _1303 = _1241;
                }
                _1302 = _1303;
            }
        }
        float _911 = max(_1241, 0.0f);
        float3 _929 = _758 - probe_center.xyz;
        float _940 = max(max(abs(_929.x), abs(_929.y)), abs(_929.z));
        float _1243;
        if (_940 > 0.0f)
        {
            _1243 = _940 * length(_929 / _940.xxx);
        }
        else
        {
            _1243 = 0.0f;
        }
        float3 _1244;
        if (_940 > 1.0000000031710768509710513471353e-30f)
        {
            _1244 = _929 / _940.xxx;
        }
        else
        {
            _1244 = _571;
        }
        float _963 = mad(_1243, probe_distance.SampleLevel(_probe_distance_sampler, _1244, 0.0f).x, -1.0f);
        float3 _1007 = (_758 + (_571 * _911)) - probe_center.xyz;
        float _1018 = max(max(abs(_1007.x), abs(_1007.y)), abs(_1007.z));
        float _1247;
        if (_1018 > 0.0f)
        {
            _1247 = _1018 * length(_1007 / _1018.xxx);
        }
        else
        {
            _1247 = 0.0f;
        }
        float3 _1248;
        if (_1018 > 1.0000000031710768509710513471353e-30f)
        {
            _1248 = _1007 / _1018.xxx;
        }
        else
        {
            _1248 = _571;
        }
        float _1041 = mad(_1247, probe_distance.SampleLevel(_probe_distance_sampler, _1248, 0.0f).x, -1.0f);
        float _1250;
        _1250 = _911;
        float _1306;
        float _1309;
        float _1313;
        float _1315;
        float _1319;
        int _1249 = 0;
        float _1261 = _1041;
        float _1262 = _963;
        float _1266 = 0.0f;
        float _1273 = _911;
        for (; _1249 < 4; _1273 = _1319, _1266 = _1315, _1262 = _1313, _1261 = _1309, _1250 = _1306, _1249++)
        {
            float _778 = _1261 - _1262;
            bool _780 = abs(_778) < 9.9999999747524270787835121154785e-07f;
            bool _789;
            if (!_780)
            {
                _789 = (_1262 < 0.0f) == (_1261 < 0.0f);
            }
            else
            {
                _789 = _780;
            }
            if (_789)
            {
                _1319 = _1273;
                _1315 = _1266;
                _1313 = _1262;
                _1309 = _1261;
                _1306 = _1250;
                continue;
            }
            float _805 = clamp(_1266 - ((_1262 * (_1273 - _1266)) / _778), _1266, _1273);
            float3 _1085 = (_758 + (_571 * _805)) - probe_center.xyz;
            float _1096 = max(max(abs(_1085.x), abs(_1085.y)), abs(_1085.z));
            float _1277;
            if (_1096 > 0.0f)
            {
                _1277 = _1096 * length(_1085 / _1096.xxx);
            }
            else
            {
                _1277 = 0.0f;
            }
            float3 _1278;
            if (_1096 > 1.0000000031710768509710513471353e-30f)
            {
                _1278 = _1085 / _1096.xxx;
            }
            else
            {
                _1278 = _571;
            }
            float _1119 = mad(_1277, probe_distance.SampleLevel(_probe_distance_sampler, _1278, 0.0f).x, -1.0f);
            bool _814 = (_1119 < 0.0f) == (_1262 < 0.0f);
            _1319 = _814 ? _1273 : _805;
            _1315 = _814 ? _805 : _1266;
            _1313 = _814 ? _1119 : _1262;
            _1309 = _814 ? _1261 : _1119;
            _1306 = _805;
        }
        float3 _832 = (_758 + (_571 * _1250)) - probe_center.xyz;
        float _1160 = max(max(abs(_832.x), abs(_832.y)), abs(_832.z));
        float3 _1255;
        if (_1160 > 1.0000000031710768509710513471353e-30f)
        {
            _1255 = _832 / _1160.xxx;
        }
        else
        {
            _1255 = _571;
        }
        if (probe_distance.SampleLevel(_probe_distance_sampler, _1255, 0.0f).x <= 0.0f)
        {
            _1260 = 1.0f;
            _1259 = _571;
            break;
        }
        float _1257;
        if (_1160 > 0.0f)
        {
            _1257 = _1160 * length(_832 / _1160.xxx);
        }
        else
        {
            _1257 = 0.0f;
        }
        float _1258;
        if (_1257 < 9.9999999747524270787835121154785e-07f)
        {
            _1258 = 1.0f;
        }
        else
        {
            _1258 = _1250 / _1257;
        }
        _1260 = _1258;
        _1259 = _1255;
        break;
    } while(false);
    float _585 = max(material_environment_levels - 1.0f, 0.0f);
    out_color = float4(lerp(_1239, environment.SampleLevel(_environment_sampler, _1259, clamp((1.0f - mad(-0.20000000298023223876953125f, log2(max(_1260, 1.0000000031710768509710513471353e-30f)), clamp(material_gloss, 0.0f, 1.0f))) * _585, 0.0f, _585)).xyz, clamp(material_reflectance, 0.0f, 1.0f).xxx), 1.0f);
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
