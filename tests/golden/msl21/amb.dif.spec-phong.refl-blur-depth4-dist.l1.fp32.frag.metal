#include <metal_stdlib>
#include <simd/simd.h>

using namespace metal;

struct Probe
{
    float4 center;
    float4 box_min;
    float4 box_max;
};

struct PointLight
{
    float4 position;
    float4 diffuse;
    float4 specular;
};

struct Lighting
{
    float4 eye;
    PointLight lights[1];
};

struct Material
{
    packed_float3 ambient_color;
    float ambient_intensity;
    packed_float3 diffuse_color;
    float diffuse_intensity;
    packed_float3 specular_color;
    float specular_intensity;
    float specular_power;
    float reflectance;
    float gloss;
    float4 environment_lod;
};

struct main0_out
{
    float4 out_color [[color(0)]];
};

struct main0_in
{
    float3 v_position [[user(locn0)]];
    float3 v_normal [[user(locn1)]];
};

fragment main0_out main0(main0_in in [[stage_in]], constant Lighting& lighting [[buffer(17)]], constant Material& material [[buffer(18)]], constant Probe& probe [[buffer(19)]], texturecube<float> environment [[texture(5)]], texturecube<float> probe_distance [[texture(6)]], sampler environmentSmplr [[sampler(5)]], sampler probe_distanceSmplr [[sampler(6)]])
{
    main0_out out = {};
    float3 _460 = lighting.eye.xyz - in.v_position;
    float _465 = dot(in.v_normal, in.v_normal);
    bool _466 = _465 > 1.0000000031710768509710513471353e-30;
    float3 _1216;
    if (_466)
    {
        _1216 = fast::normalize(in.v_normal);
    }
    else
    {
        _1216 = float3(0.0, 1.0, 0.0);
    }
    float _685 = dot(_460, _460);
    float3 _1217;
    if (_685 > 1.0000000031710768509710513471353e-30)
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
        _1218 = in.v_normal * rsqrt(_465);
    }
    else
    {
        _1218 = _1217;
    }
    float3 _506 = float3(material.diffuse_color) * material.diffuse_intensity;
    float3 _513 = float3(material.specular_color) * material.specular_intensity;
    float3 _516 = -_1217;
    float3 _518 = reflect(_516, _1218);
    float3 _1220;
    _1220 = float3(material.ambient_color) * material.ambient_intensity;
    float3 _580;
    for (int _1219 = 0; _1219 < 1; _1220 = _580, _1219++)
    {
        float3 _533 = lighting.lights[_1219].position.xyz - in.v_position;
        float _721 = dot(_533, _533);
        float3 _1282;
        if (_721 > 1.0000000031710768509710513471353e-30)
        {
            _1282 = _533 * rsqrt(_721);
        }
        else
        {
            _1282 = _1218;
        }
        float _546 = dot(_1218, _1282);
        float _1287;
        if (_546 > 0.0)
        {
            float _562 = fast::max(dot(_518, _1282), 0.0);
            float _1286;
            do
            {
                if (material.specular_power <= 0.0)
                {
                    _1286 = 1.0;
                    break;
                }
                float _1285;
                if (_562 > 0.0)
                {
                    _1285 = exp2(material.specular_power * log2(fast::min(_562, 1.0)));
                }
                else
                {
                    _1285 = 0.0;
                }
                _1286 = _1285;
                break;
            } while(false);
            _1287 = _1286;
        }
        else
        {
            _1287 = 0.0;
        }
        _580 = (_1220 + ((_506 * lighting.lights[_1219].diffuse.xyz) * fast::max(_546, 0.0))) + ((_513 * lighting.lights[_1219].specular.xyz) * _1287);
    }
    float3 _597 = _516 - (_1218 * (2.0 * dot(_1218, _516)));
    float3 _1276;
    float _1277;
    do
    {
        float3 _800 = fast::clamp(in.v_position, probe.box_min.xyz, probe.box_max.xyz);
        float3 _762 = _800;
        float3 _763 = _597;
        float3 _910 = probe.box_min.xyz;
        float3 _911 = probe.box_max.xyz;
        float _1222;
        _1222 = 3.0000000054977557577780399428115e+38;
        float _1294;
        for (int _1221 = 0; _1221 < 3; _1222 = _1294, _1221++)
        {
            if (_763[_1221] > 0.0)
            {
                _1294 = fast::min(_1222, (_911[_1221] - _762[_1221]) / _763[_1221]);
            }
            else
            {
                float _1295;
                if (_763[_1221] < 0.0)
                {
                    _1295 = fast::min(_1222, (_910[_1221] - _762[_1221]) / _763[_1221]);
                }
                else
                {
                    _1295 = _1222;
                }
                _1294 = _1295;
            }
        }
        float _971 = fast::max(_1222, 0.0);
        float _1244;
        float _1249;
        _1249 = 0.0;
        _1244 = -1.0;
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
                _815 = (_971 * float(_1223)) * 0.25;
                float3 _989 = (_800 + (_597 * _815)) - probe.center.xyz;
                float _1000 = fast::max(fast::max(abs(_989.x), abs(_989.y)), abs(_989.z));
                float _1224;
                if (_1000 > 0.0)
                {
                    _1224 = _1000 * length(_989 / float3(_1000));
                }
                else
                {
                    _1224 = 0.0;
                }
                float3 _1225;
                if (_1000 > 1.0000000031710768509710513471353e-30)
                {
                    _1225 = _989 / float3(_1000);
                }
                else
                {
                    _1225 = _597;
                }
                _1023 = fma(_1224, probe_distance.sample(probe_distanceSmplr, _1225, level(0.0)).x, -1.0);
                if (_1023 >= 0.0)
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
                _1236 = 0.0;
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
                if (abs(_843) < 9.9999999747524270787835121154785e-07)
                {
                    break;
                }
                _861 = fast::clamp(_1247 - ((_1242 * (_1252 - _1247)) / _843), _1247, _1252);
                float3 _1067 = (_800 + (_597 * _861)) - probe.center.xyz;
                float _1078 = fast::max(fast::max(abs(_1067.x), abs(_1067.y)), abs(_1067.z));
                float _1253;
                if (_1078 > 0.0)
                {
                    _1253 = _1078 * length(_1067 / float3(_1078));
                }
                else
                {
                    _1253 = 0.0;
                }
                float3 _1254;
                if (_1078 > 1.0000000031710768509710513471353e-30)
                {
                    _1254 = _1067 / float3(_1078);
                }
                else
                {
                    _1254 = _597;
                }
                _1101 = fma(_1253, probe_distance.sample(probe_distanceSmplr, _1254, level(0.0)).x, -1.0);
                bool _867 = _1101 < 0.0;
                _1314 = _867 ? _1252 : _861;
                _1315 = _867 ? _861 : _1247;
                _1316 = _867 ? _1101 : _1242;
                _1317 = _867 ? _1241 : _1101;
            }
            _1263 = (abs(_1261) > 0.0500000007450580596923828125) ? _971 : _1270;
        }
        else
        {
            _1263 = _971;
        }
        float3 _892 = (_800 + (_597 * _1263)) - probe.center.xyz;
        float _1142 = fast::max(fast::max(abs(_892.x), abs(_892.y)), abs(_892.z));
        float3 _1272;
        if (_1142 > 1.0000000031710768509710513471353e-30)
        {
            _1272 = _892 / float3(_1142);
        }
        else
        {
            _1272 = _597;
        }
        if (probe_distance.sample(probe_distanceSmplr, _1272, level(0.0)).x <= 0.0)
        {
            _1277 = 1.0;
            _1276 = _597;
            break;
        }
        float _1274;
        if (_1142 > 0.0)
        {
            _1274 = _1142 * length(_892 / float3(_1142));
        }
        else
        {
            _1274 = 0.0;
        }
        float _1275;
        if (_1274 < 9.9999999747524270787835121154785e-07)
        {
            _1275 = 1.0;
        }
        else
        {
            _1275 = _1263 / _1274;
        }
        _1277 = _1275;
        _1276 = _1272;
        break;
    } while(false);
    float _616 = fma(-0.20000000298023223876953125, log2(fast::max(_1277, 1.0000000031710768509710513471353e-30)), fast::clamp(material.gloss, 0.0, 1.0));
    float _1278;
    if (_616 > material.environment_lod.y)
    {
        _1278 = material.environment_lod.x;
    }
    else
    {
        _1278 = material.environment_lod.z;
    }
    out.out_color = float4(mix(_1220, environment.sample(environmentSmplr, _1276, level(fast::clamp(fma(material.environment_lod.y - _616, _1278, 1.0), 0.0, material.environment_lod.w))).xyz, float3(fast::clamp(material.reflectance, 0.0, 1.0))), 1.0);
    return out;
}

