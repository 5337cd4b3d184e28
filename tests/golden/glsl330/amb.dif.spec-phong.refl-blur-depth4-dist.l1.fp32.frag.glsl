#version 330

struct PointLight
{
    vec4 position;
    vec4 diffuse;
    vec4 specular;
};

layout(std140) uniform Probe
{
    vec4 center;
    vec4 box_min;
    vec4 box_max;
} probe;

layout(std140) uniform Lighting
{
    vec4 eye;
    PointLight lights[1];
} lighting;

layout(std140) uniform Material
{
    vec3 ambient_color;
    float ambient_intensity;
    vec3 diffuse_color;
    float diffuse_intensity;
    vec3 specular_color;
    float specular_intensity;
    float specular_power;
    float reflectance;
    float gloss;
    float environment_levels;
} material;

uniform samplerCube probe_distance;
uniform samplerCube environment;

in vec3 v_position;
in vec3 v_normal;
layout(location = 0) out vec4 out_color;

void main()
{
    vec3 _433 = lighting.eye.xyz - v_position;
    float _439 = dot(v_normal, v_normal);
    bool _440 = _439 > 1.0000000031710768509710513471353e-30;
    vec3 _1235;
    if (_440)
    {
        _1235 = normalize(v_normal);
    }
    else
    {
        _1235 = vec3(0.0, 1.0, 0.0);
    }
    float _645 = dot(_433, _433);
    vec3 _1236;
    if (_645 > 1.0000000031710768509710513471353e-30)
    {
        _1236 = _433 * inversesqrt(_645);
    }
    else
    {
        _1236 = _1235;
    }
    vec3 _1237;
    if (_440)
    {
        _1237 = v_normal * inversesqrt(_439);
    }
    else
    {
        _1237 = _1236;
    }
    vec3 _480 = material.diffuse_color * material.diffuse_intensity;
    vec3 _487 = material.specular_color * material.specular_intensity;
    vec3 _490 = -_1236;
    vec3 _492 = reflect(_490, _1237);
    vec3 _1239;
    _1239 = material.ambient_color * material.ambient_intensity;
    vec3 _554;
    for (int _1238 = 0; _1238 < 1; _1239 = _554, _1238++)
    {
        vec3 _507 = lighting.lights[_1238].position.xyz - v_position;
        float _681 = dot(_507, _507);
        vec3 _1290;
        if (_681 > 1.0000000031710768509710513471353e-30)
        {
            _1290 = _507 * inversesqrt(_681);
        }
        else
        {
            _1290 = _1237;
        }
        float _520 = dot(_1237, _1290);
        float _1295;
        if (_520 > 0.0)
        {
            float _536 = max(dot(_492, _1290), 0.0);
            float _1294;
            do
            {
                if (material.specular_power <= 0.0)
                {
                    _1294 = 1.0;
                    break;
                }
                float _1293;
                if (_536 > 0.0)
                {
                    _1293 = exp2(material.specular_power * log2(min(_536, 1.0)));
                }
                else
                {
                    _1293 = 0.0;
                }
                _1294 = _1293;
                break;
            } while(false);
            _1295 = _1294;
        }
        else
        {
            _1295 = 0.0;
        }
        _554 = (_1239 + ((_480 * lighting.lights[_1238].diffuse.xyz) * max(_520, 0.0))) + ((_487 * lighting.lights[_1238].specular.xyz) * _1295);
    }
    vec3 _571 = _490 - (_1237 * (2.0 * dot(_1237, _490)));
    vec3 _1259;
    float _1260;
    do
    {
        vec3 _758 = clamp(v_position, probe.box_min.xyz, probe.box_max.xyz);
        vec3 _723 = _758;
        vec3 _724 = _571;
        vec3 _850 = probe.box_min.xyz;
        vec3 _851 = probe.box_max.xyz;
        float _1241;
        _1241 = 3.0000000054977557577780399428115e+38;
        float _1302;
        for (int _1240 = 0; _1240 < 3; _1241 = _1302, _1240++)
        {
            if (_724[_1240] > 0.0)
            {
                _1302 = min(_1241, (_851[_1240] - _723[_1240]) / _724[_1240]);
            }
            else
            {
                float _1303;
                if (_724[_1240] < 0.0)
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
        float _911 = max(_1241, 0.0);
        vec3 _929 = _758 - probe.center.xyz;
        float _940 = max(max(abs(_929.x), abs(_929.y)), abs(_929.z));
        float _1243;
        if (_940 > 0.0)
        {
            _1243 = _940 * length(_929 / vec3(_940));
        }
        else
        {
            _1243 = 0.0;
        }
        vec3 _1244;
        if (_940 > 1.0000000031710768509710513471353e-30)
        {
            _1244 = _929 / vec3(_940);
        }
        else
        {
            _1244 = _571;
        }
        float _963 = _1243 * textureLod(probe_distance, _1244, 0.0).x + (-1.0);
        vec3 _1007 = (_758 + (_571 * _911)) - probe.center.xyz;
        float _1018 = max(max(abs(_1007.x), abs(_1007.y)), abs(_1007.z));
        float _1247;
        if (_1018 > 0.0)
        {
            _1247 = _1018 * length(_1007 / vec3(_1018));
        }
        else
        {
            _1247 = 0.0;
        }
        vec3 _1248;
        if (_1018 > 1.0000000031710768509710513471353e-30)
        {
            _1248 = _1007 / vec3(_1018);
        }
        else
        {
            _1248 = _571;
        }
        float _1041 = _1247 * textureLod(probe_distance, _1248, 0.0).x + (-1.0);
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
        float _1266 = 0.0;
        float _1273 = _911;
        for (; _1249 < 4; _1273 = _1319, _1266 = _1315, _1262 = _1313, _1261 = _1309, _1250 = _1306, _1249++)
        {
            float _778 = _1261 - _1262;
            bool _780 = abs(_778) < 9.9999999747524270787835121154785e-07;
            bool _789;
            if (!_780)
            {
                _789 = (_1262 < 0.0) == (_1261 < 0.0);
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
            vec3 _1085 = (_758 + (_571 * _805)) - probe.center.xyz;
            float _1096 = max(max(abs(_1085.x), abs(_1085.y)), abs(_1085.z));
            float _1277;
            if (_1096 > 0.0)
            {
                _1277 = _1096 * length(_1085 / vec3(_1096));
            }
            else
            {
                _1277 = 0.0;
            }
            vec3 _1278;
            if (_1096 > 1.0000000031710768509710513471353e-30)
            {
                _1278 = _1085 / vec3(_1096);
            }
            else
            {
                _1278 = _571;
            }
            float _1119 = _1277 * textureLod(probe_distance, _1278, 0.0).x + (-1.0);
            bool _814 = (_1119 < 0.0) == (_1262 < 0.0);
            _1319 = _814 ? _1273 : _805;
            _1315 = _814 ? _805 : _1266;
            _1313 = _814 ? _1119 : _1262;
            _1309 = _814 ? _1261 : _1119;
            _1306 = _805;
        }
        vec3 _832 = (_758 + (_571 * _1250)) - probe.center.xyz;
        float _1160 = max(max(abs(_832.x), abs(_832.y)), abs(_832.z));
        vec3 _1255;
        if (_1160 > 1.0000000031710768509710513471353e-30)
        {
            _1255 = _832 / vec3(_1160);
        }
        else
        {
            _1255 = _571;
        }
        if (textureLod(probe_distance, _1255, 0.0).x <= 0.0)
        {
            _1260 = 1.0;
            _1259 = _571;
            break;
        }
        float _1257;
        if (_1160 > 0.0)
        {
            _1257 = _1160 * length(_832 / vec3(_1160));
        }
        else
        {
            _1257 = 0.0;
        }
        float _1258;
        if (_1257 < 9.9999999747524270787835121154785e-07)
        {
            _1258 = 1.0;
        }
        else
        {
            _1258 = _1250 / _1257;
        }
        _1260 = _1258;
        _1259 = _1255;
        break;
    } while(false);
    float _585 = max(material.environment_levels - 1.0, 0.0);
    out_color = vec4(mix(_1239, textureLod(environment, _1259, clamp((1.0 - ((-0.20000000298023223876953125) * log2(max(_1260, 1.0000000031710768509710513471353e-30)) + clamp(material.gloss, 0.0, 1.0))) * _585, 0.0, _585)).xyz, vec3(clamp(material.reflectance, 0.0, 1.0))), 1.0);
}

