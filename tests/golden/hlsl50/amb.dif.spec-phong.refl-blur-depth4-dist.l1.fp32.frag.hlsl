struct PointLight
{
    float4 position;
    float4 diffuse;
    float4 specular;
};

cbuffer Probe : register(b3)
{
    float4 probe_center : packoffset(c0);
    float4 probe_box_min : packoffset(c1);
    float4 probe_box_max : packoffset(c2);
};

cbuffer Lighting : register(b1)
{
    float4 lighting_eye : packoffset(c0);
    PointLight lighting_lights[1] : packoffset(c1);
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
    float material_gloss : packoffset(c3.z);
    float4 material_environment_lod : packoffset(c4);
};

TextureCube<float4> probe_distance : register(t6);
SamplerState _probe_distance_sampler : register(s6);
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
    float3 _460 = lighting_eye.xyz - v_position;
    float _465 = dot(v_normal, v_normal);
    bool _466 = _465 > 1.0000000031710768509710513471353e-30f;
    float3 _1216;
    if (_466)
    {
        _1216 = normalize(v_normal);
    }
    else
    {
        _1216 = float3(0.0f, 1.0f, 0.0f);
    }
    float _685 = dot(_460, _460);
    float3 _1217;
    if (_685 > 1.0000000031710768509710513471353e-30f)
    {
        _1217 = _460 * rsqrt(_685);
    }
    else
    {
        _1217 = _1216;
    }
    float3 _1218;
    if (_466)
    {
        _1218 = v_normal * rsqrt(_465);
    }
    else
    {
        _1218 = _1217;
    }
    float3 _506 = material_diffuse_color * material_diffuse_intensity;
    float3 _513 = material_specular_color * material_specular_intensity;
    float3 _516 = -_1217;
    float3 _518 = reflect(_516, _1218);
    float3 _1220;
    _1220 = material_ambient_color * material_ambient_intensity;
    float3 _580;
    for (int _1219 = 0; _1219 < 1; _1220 = _580, _1219++)
    {
        float3 _533 = lighting_lights[_1219].position.xyz - v_position;
        float _721 = dot(_533, _533);
        float3 _1282;
        if (_721 > 1.0000000031710768509710513471353e-30f)
        {
            _1282 = _533 * rsqrt(_721);
        }
        else
        {
            _1282 = _1218;
        }
        float _546 = dot(_1218, _1282);
        float _1287;
        if (_546 > 0.0f)
        {
            float _562 = max(dot(_518, _1282), 0.0f);
            float _1286;
            do
            {
                if (material_specular_power <= 0.0f)
                {
                    _1286 = 1.0f;
                    break;
                }
                float _1285;
                if (_562 > 0.0f)
                {
                    _1285 = exp2(material_specular_power * log2(min(_562, 1.0f)));
                }
                else
                {
                    _1285 = 0.0f;
                }
                _1286 = _1285;
                break;
            } while(false);
            _1287 = _1286;
        }
        else
        {
            _1287 = 0.0f;
        }
        _580 = (_1220 + ((_506 * lighting_lights[_1219].diffuse.xyz) * max(_546, 0.0f))) + ((_513 * lighting_lights[_1219].specular.xyz) * _1287);
    }
    float3 _597 = _516 - (_1218 * (2.0f * dot(_1218, _516)));
    float3 _1276;
    float _1277;
    do
    {
        float3 _800 = clamp(v_position, probe_box_min.xyz, probe_box_max.xyz);
        float3 _762 = _800;
        float3 _763 = _597;
        float3 _910 = probe_box_min.xyz;
        float3 _911 = probe_box_max.xyz;
        float _1222;
        _1222 = 3.0000000054977557577780399428115e+38f;
        float _1294;
        for (int _1221 = 0; _1221 < 3; _1222 = _1294, _1221++)
        {
            if (_763[_1221] > 0.0f)
            {
                _1294 = min(_1222, (_911[_1221] - _762[_1221]) / _763[_1221]);
            }
            else
            {
                float _1295;
                if (_763[_1221] < 0.0f)
                {
                    _1295 = min(_1222, (_910[_1221] - _762[_1221]) / _763[_1221]);
                }
                else
                {
                    _1295 = _1222;
                }
                _1294 = _1295;
            }
        }
        float _971 = max(_1222, 0.0f);
        float _1244;
        float _1249;
        _1249 = 0.0f;
        _1244 = -1.0f;
        float _815;
        float _1023;
        bool _1228;
        float _1232;
        float _1236;
        int _1223 = 1;
        for (;;)
        {
            if (_1223 <= 4)
            {
                _815 = (_971 * float(_1223)) * 0.25f;
                float3 _989 = (_800 + (_597 * _815)) - probe_center.xyz;
                float _1000 = max(max(abs(_989.x), abs(_989.y)), abs(_989.z));
                float _1224;
                if (_1000 > 0.0f)
                {
                    _1224 = _1000 * length(_989 / _1000.xxx);
                }
                else
                {
                    _1224 = 0.0f;
                }
                float3 _1225;
                if (_1000 > 1.0000000031710768509710513471353e-30f)
                {
                    _1225 = _989 / _1000.xxx;
                }
                else
                {
                    _1225 = _597;
                }
                _1023 = mad(_1224, probe_distance.SampleLevel(_probe_distance_sampler, _1225, 0.0f).x, -1.0f);
                if (_1023 >= 0.0f)
                {
                    _1236 = _1023;
                    _1232 = _815;
                    _1228 = true;
                    break;
                }
                _1223++;
                _1249 = _815;
                _1244 = _1023;
                continue;
            }
            else
            {
                _1236 = 0.0f;
                _1232 = _971;
                _1228 = false;
                break;
            }
        }
        float _1263;
        if (_1228)
        {
            float _1261;
            float _1270;
            _1270 = _1232;
            _1261 = _1236;
            float _861;
            float _1101;
            float _1314;
            float _1315;
            float _1316;
            float _1317;
            int _1240 = 0;
            float _1241 = _1236;
            float _1242 = _1244;
            float _1247 = _1249;
            float _1252 = _1232;
            for (; _1240 < 4; _1252 = _1314, _1247 = _1315, _1242 = _1316, _1241 = _1317, _1240++, _1270 = _861, _1261 = _1101)
            {
                float _843 = _1241 - _1242;
                if (abs(_843) < 9.9999999747524270787835121154785e-07f)
                {
                    break;
                }
                _861 = clamp(_1247 - ((_1242 * (_1252 - _1247)) / _843), _1247, _1252);
                float3 _1067 = (_800 + (_597 * _861)) - probe_center.xyz;
                float _1078 = max(max(abs(_1067.x), abs(_1067.y)), abs(_1067.z));
                float _1253;
                if (_1078 > 0.0f)
                {
                    _1253 = _1078 * length(_1067 / _1078.xxx);
                }
                else
                {
                    _1253 = 0.0f;
                }
                float3 _1254;
                if (_1078 > 1.0000000031710768509710513471353e-30f)
                {
                    _1254 = _1067 / _1078.xxx;
                }
                else
                {
                    _1254 = _597;
                }
                _1101 = mad(_1253, probe_distance.SampleLevel(_probe_distance_sampler, _1254, 0.0f).x, -1.0f);
                bool _867 = _1101 < 0.0f;
                _1314 = _867 ? _1252 : _861;
                _1315 = _867 ? _861 : _1247;
                _1316 = _867 ? _1101 : _1242;
                _1317 = _867 ? _1241 : _1101;
            }
            _1263 = (abs(_1261) > 0.0500000007450580596923828125f) ? _971 : _1270;
        }
        else
        {
            _1263 = _971;
        }
        float3 _892 = (_800 + (_597 * _1263)) - probe_center.xyz;
        float _1142 = max(max(abs(_892.x), abs(_892.y)), abs(_892.z));
        float3 _1272;
        if (_1142 > 1.0000000031710768509710513471353e-30f)
        {
            _1272 = _892 / _1142.xxx;
        }
        else
        {
            _1272 = _597;
        }
        if (probe_distance.SampleLevel(_probe_distance_sampler, _1272, 0.0f).x <= 0.0f)
        {
            _1277 = 1.0f;
            _1276 = _597;
            break;
        }
        float _1274;
        if (_1142 > 0.0f)
        {
            _1274 = _1142 * length(_892 / _1142.xxx);
        }
        else
        {
            _1274 = 0.0f;
        }
        float _1275;
        if (_1274 < 9.9999999747524270787835121154785e-07f)
        {
            _1275 = 1.0f;
        }
        else
        {
            _1275 = _1263 / _1274;
        }
        _1277 = _1275;
        _1276 = _1272;
        break;
    } while(false);
    float _616 = mad(-0.20000000298023223876953125f, log2(max(_1277, 1.0000000031710768509710513471353e-30f)), clamp(material_gloss, 0.0f, 1.0f));
    float _1278;
    if (_616 > material_environment_lod.y)
    {
        _1278 = material_environment_lod.x;
    }
    else
    {
        _1278 = material_environment_lod.z;
    }
    out_color = float4(lerp(_1220, environment.SampleLevel(_environment_sampler, _1276, clamp(mad(material_environment_lod.y - _616, _1278, 1.0f), 0.0f, material_environment_lod.w)).xyz, clamp(material_reflectance, 0.0f, 1.0f).xxx), 1.0f);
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
