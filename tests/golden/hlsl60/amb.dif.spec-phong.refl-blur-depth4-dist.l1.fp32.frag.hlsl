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
    float3 _460 = lighting_eye.xyz - v_position;
    float _465 = dot(v_normal, v_normal);
    bool _466 = _465 > 1.0000000031710768509710513471353e-30f;
    float3 _1195;
    if (_466)
    {
        _1195 = normalize(v_normal);
    }
    else
    {
        _1195 = float3(0.0f, 1.0f, 0.0f);
    }
    float _669 = dot(_460, _460);
    float3 _1196;
    if (_669 > 1.0000000031710768509710513471353e-30f)
    {
        _1196 = _460 * rsqrt(_669);
    }
    else
    {
        _1196 = _1195;
    }
    float3 _1197;
    if (_466)
    {
        _1197 = v_normal * rsqrt(_465);
    }
    else
    {
        _1197 = _1196;
    }
    float3 _506 = material_diffuse_color * material_diffuse_intensity;
    float3 _513 = material_specular_color * material_specular_intensity;
    float3 _516 = -_1196;
    float3 _518 = reflect(_516, _1197);
    float3 _1199;
    _1199 = material_ambient_color * material_ambient_intensity;
    float3 _580;
    for (int _1198 = 0; _1198 < 1; _1199 = _580, _1198++)
    {
        float3 _533 = lighting_lights[_1198].position.xyz - v_position;
        float _705 = dot(_533, _533);
        float3 _1259;
        if (_705 > 1.0000000031710768509710513471353e-30f)
        {
            _1259 = _533 * rsqrt(_705);
        }
        else
        {
            _1259 = _1197;
        }
        float _546 = dot(_1197, _1259);
        float _1264;
        if (_546 > 0.0f)
        {
            float _562 = max(dot(_518, _1259), 0.0f);
            float _1263;
            do
            {
                if (material_specular_power <= 0.0f)
                {
                    _1263 = 1.0f;
                    break;
                }
                float _1262;
                if (_562 > 0.0f)
                {
                    _1262 = exp2(material_specular_power * log2(min(_562, 1.0f)));
                }
                else
                {
                    _1262 = 0.0f;
                }
                _1263 = _1262;
                break;
            } while(false);
            _1264 = _1263;
        }
        else
        {
            _1264 = 0.0f;
        }
        _580 = (_1199 + ((_506 * lighting_lights[_1198].diffuse.xyz) * max(_546, 0.0f))) + ((_513 * lighting_lights[_1198].specular.xyz) * _1264);
    }
    float3 _597 = _516 - (_1197 * (2.0f * dot(_1197, _516)));
    float3 _1255;
    float _1256;
    do
    {
        float3 _784 = clamp(v_position, probe_box_min.xyz, probe_box_max.xyz);
        float3 _746 = _784;
        float3 _747 = _597;
        float3 _894 = probe_box_min.xyz;
        float3 _895 = probe_box_max.xyz;
        float _1201;
        _1201 = 3.0000000054977557577780399428115e+38f;
        float _1271;
        for (int _1200 = 0; _1200 < 3; _1201 = _1271, _1200++)
        {
            if (_747[_1200] > 0.0f)
            {
                _1271 = min(_1201, (_895[_1200] - _746[_1200]) / _747[_1200]);
            }
            else
            {
                float _1272;
                if (_747[_1200] < 0.0f)
                {
                    _1272 = min(_1201, (_894[_1200] - _746[_1200]) / _747[_1200]);
                }
                else
                {
                    _1272 = _1201;
                }
                _1271 = _1272;
            }
        }
        float _955 = max(_1201, 0.0f);
        float _1223;
        float _1228;
        _1228 = 0.0f;
        _1223 = -1.0f;
        float _799;
        float _1007;
        bool _1207;
        float _1211;
        float _1215;
        int _1202 = 1;
        for (;;)
        {
            if (_1202 <= 4)
            {
                _799 = (_955 * float(_1202)) * 0.25f;
                float3 _973 = (_784 + (_597 * _799)) - probe_center.xyz;
                float _984 = max(max(abs(_973.x), abs(_973.y)), abs(_973.z));
                float _1203;
                if (_984 > 0.0f)
                {
                    _1203 = _984 * length(_973 / _984.xxx);
                }
                else
                {
                    _1203 = 0.0f;
                }
                float3 _1204;
                if (_984 > 1.0000000031710768509710513471353e-30f)
                {
                    _1204 = _973 / _984.xxx;
                }
                else
                {
                    _1204 = _597;
                }
                _1007 = mad(_1203, probe_distance.SampleLevel(_probe_distance_sampler, _1204, 0.0f).x, -1.0f);
                if (_1007 >= 0.0f)
                {
                    _1215 = _1007;
                    _1211 = _799;
                    _1207 = true;
                    break;
                }
                _1202++;
                _1228 = _799;
                _1223 = _1007;
                continue;
            }
            else
            {
                _1215 = 0.0f;
                _1211 = _955;
                _1207 = false;
                break;
            }
        }
        float _1242;
        if (_1207)
        {
            float _1240;
            float _1249;
            _1249 = _1211;
            _1240 = _1215;
            float _845;
            float _1085;
            float _1291;
            float _1292;
            float _1293;
            float _1294;
            int _1219 = 0;
            float _1220 = _1215;
            float _1221 = _1223;
            float _1226 = _1228;
            float _1231 = _1211;
            for (; _1219 < 4; _1231 = _1291, _1226 = _1292, _1221 = _1293, _1220 = _1294, _1219++, _1249 = _845, _1240 = _1085)
            {
                float _827 = _1220 - _1221;
                if (abs(_827) < 9.9999999747524270787835121154785e-07f)
                {
                    break;
                }
                _845 = clamp(_1226 - ((_1221 * (_1231 - _1226)) / _827), _1226, _1231);
                float3 _1051 = (_784 + (_597 * _845)) - probe_center.xyz;
                float _1062 = max(max(abs(_1051.x), abs(_1051.y)), abs(_1051.z));
                float _1232;
                if (_1062 > 0.0f)
                {
                    _1232 = _1062 * length(_1051 / _1062.xxx);
                }
                else
                {
                    _1232 = 0.0f;
                }
                float3 _1233;
                if (_1062 > 1.0000000031710768509710513471353e-30f)
                {
                    _1233 = _1051 / _1062.xxx;
                }
                else
                {
                    _1233 = _597;
                }
                _1085 = mad(_1232, probe_distance.SampleLevel(_probe_distance_sampler, _1233, 0.0f).x, -1.0f);
                bool _851 = _1085 < 0.0f;
                _1291 = _851 ? _1231 : _845;
                _1292 = _851 ? _845 : _1226;
                _1293 = _851 ? _1085 : _1221;
                _1294 = _851 ? _1220 : _1085;
            }
            _1242 = (abs(_1240) > 0.0500000007450580596923828125f) ? _955 : _1249;
        }
        else
        {
            _1242 = _955;
        }
        float3 _876 = (_784 + (_597 * _1242)) - probe_center.xyz;
        float _1126 = max(max(abs(_876.x), abs(_876.y)), abs(_876.z));
        float3 _1251;
        if (_1126 > 1.0000000031710768509710513471353e-30f)
        {
            _1251 = _876 / _1126.xxx;
        }
        else
        {
            _1251 = _597;
        }
        if (probe_distance.SampleLevel(_probe_distance_sampler, _1251, 0.0f).x <= 0.0f)
        {
            _1256 = 1.0f;
            _1255 = _597;
            break;
        }
        float _1253;
        if (_1126 > 0.0f)
        {
            _1253 = _1126 * length(_876 / _1126.xxx);
        }
        else
        {
            _1253 = 0.0f;
        }
        float _1254;
        if (_1253 < 9.9999999747524270787835121154785e-07f)
        {
            _1254 = 1.0f;
        }
        else
        {
            _1254 = _1242 / _1253;
        }
        _1256 = _1254;
        _1255 = _1251;
        break;
    } while(false);
    float _611 = max(material_environment_levels - 1.0f, 0.0f);
    out_color = float4(lerp(_1199, environment.SampleLevel(_environment_sampler, _1255, clamp((1.0f - mad(-0.20000000298023223876953125f, log2(max(_1256, 1.0000000031710768509710513471353e-30f)), clamp(material_gloss, 0.0f, 1.0f))) * _611, 0.0f, _611)).xyz, clamp(material_reflectance, 0.0f, 1.0f).xxx), 1.0f);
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
