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
    vec3 _460 = lighting.eye.xyz - v_position;
    float _465 = dot(v_normal, v_normal);
    bool _466 = _465 > 1.0000000031710768509710513471353e-30;
    vec3 _1195;
    if (_466)
    {
        _1195 = normalize(v_normal);
    }
    else
    {
        _1195 = vec3(0.0, 1.0, 0.0);
    }
    float _669 = dot(_460, _460);
    vec3 _1196;
    if (_669 > 1.0000000031710768509710513471353e-30)
    {
        _1196 = _460 * inversesqrt(_669);
    }
    else
    {
        _1196 = _1195;
    }
    vec3 _1197;
    if (_466)
    {
        _1197 = v_normal * inversesqrt(_465);
    }
    else
    {
        _1197 = _1196;
    }
    vec3 _506 = material.diffuse_color * material.diffuse_intensity;
    vec3 _513 = material.specular_color * material.specular_intensity;
    vec3 _516 = -_1196;
    vec3 _518 = reflect(_516, _1197);
    vec3 _1199;
    _1199 = material.ambient_color * material.ambient_intensity;
    vec3 _580;
    for (int _1198 = 0; _1198 < 1; _1199 = _580, _1198++)
    {
        vec3 _533 = lighting.lights[_1198].position.xyz - v_position;
        float _705 = dot(_533, _533);
        vec3 _1259;
        if (_705 > 1.0000000031710768509710513471353e-30)
        {
            _1259 = _533 * inversesqrt(_705);
        }
        else
        {
            _1259 = _1197;
        }
        float _546 = dot(_1197, _1259);
        float _1264;
        if (_546 > 0.0)
        {
            float _562 = max(dot(_518, _1259), 0.0);
            float _1263;
            do
            {
                if (material.specular_power <= 0.0)
                {
                    _1263 = 1.0;
                    break;
                }
                float _1262;
                if (_562 > 0.0)
                {
                    _1262 = exp2(material.specular_power * log2(min(_562, 1.0)));
                }
                else
                {
                    _1262 = 0.0;
                }
                _1263 = _1262;
                break;
            } while(false);
            _1264 = _1263;
        }
        else
        {
            _1264 = 0.0;
        }
        _580 = (_1199 + ((_506 * lighting.lights[_1198].diffuse.xyz) * max(_546, 0.0))) + ((_513 * lighting.lights[_1198].specular.xyz) * _1264);
    }
    vec3 _597 = _516 - (_1197 * (2.0 * dot(_1197, _516)));
    vec3 _1255;
    float _1256;
    do
    {
        vec3 _784 = clamp(v_position, probe.box_min.xyz, probe.box_max.xyz);
        vec3 _746 = _784;
        vec3 _747 = _597;
        vec3 _894 = probe.box_min.xyz;
        vec3 _895 = probe.box_max.xyz;
        float _1201;
        _1201 = 3.0000000054977557577780399428115e+38;
        float _1271;
        for (int _1200 = 0; _1200 < 3; _1201 = _1271, _1200++)
        {
            if (_747[_1200] > 0.0)
            {
                _1271 = min(_1201, (_895[_1200] - _746[_1200]) / _747[_1200]);
            }
            else
            {
                float _1272;
                if (_747[_1200] < 0.0)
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
        float _955 = max(_1201, 0.0);
        float _1223;
        float _1228;
        _1228 = 0.0;
        _1223 = -1.0;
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
                _799 = (_955 * float(_1202)) * 0.25;
                vec3 _973 = (_784 + (_597 * _799)) - probe.center.xyz;
                float _984 = max(max(abs(_973.x), abs(_973.y)), abs(_973.z));
                float _1203;
                if (_984 > 0.0)
                {
                    _1203 = _984 * length(_973 / vec3(_984));
                }
                else
                {
                    _1203 = 0.0;
                }
                vec3 _1204;
                if (_984 > 1.0000000031710768509710513471353e-30)
                {
                    _1204 = _973 / vec3(_984);
                }
                else
                {
                    _1204 = _597;
                }
                _1007 = _1203 * textureLod(probe_distance, _1204, 0.0).x + (-1.0);
                if (_1007 >= 0.0)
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
                _1215 = 0.0;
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
                if (abs(_827) < 9.9999999747524270787835121154785e-07)
                {
                    break;
                }
                _845 = clamp(_1226 - ((_1221 * (_1231 - _1226)) / _827), _1226, _1231);
                vec3 _1051 = (_784 + (_597 * _845)) - probe.center.xyz;
                float _1062 = max(max(abs(_1051.x), abs(_1051.y)), abs(_1051.z));
                float _1232;
                if (_1062 > 0.0)
                {
                    _1232 = _1062 * length(_1051 / vec3(_1062));
                }
                else
                {
                    _1232 = 0.0;
                }
                vec3 _1233;
                if (_1062 > 1.0000000031710768509710513471353e-30)
                {
                    _1233 = _1051 / vec3(_1062);
                }
                else
                {
                    _1233 = _597;
                }
                _1085 = _1232 * textureLod(probe_distance, _1233, 0.0).x + (-1.0);
                bool _851 = _1085 < 0.0;
                _1291 = _851 ? _1231 : _845;
                _1292 = _851 ? _845 : _1226;
                _1293 = _851 ? _1085 : _1221;
                _1294 = _851 ? _1220 : _1085;
            }
            _1242 = (abs(_1240) > 0.0500000007450580596923828125) ? _955 : _1249;
        }
        else
        {
            _1242 = _955;
        }
        vec3 _876 = (_784 + (_597 * _1242)) - probe.center.xyz;
        float _1126 = max(max(abs(_876.x), abs(_876.y)), abs(_876.z));
        vec3 _1251;
        if (_1126 > 1.0000000031710768509710513471353e-30)
        {
            _1251 = _876 / vec3(_1126);
        }
        else
        {
            _1251 = _597;
        }
        if (textureLod(probe_distance, _1251, 0.0).x <= 0.0)
        {
            _1256 = 1.0;
            _1255 = _597;
            break;
        }
        float _1253;
        if (_1126 > 0.0)
        {
            _1253 = _1126 * length(_876 / vec3(_1126));
        }
        else
        {
            _1253 = 0.0;
        }
        float _1254;
        if (_1253 < 9.9999999747524270787835121154785e-07)
        {
            _1254 = 1.0;
        }
        else
        {
            _1254 = _1242 / _1253;
        }
        _1256 = _1254;
        _1255 = _1251;
        break;
    } while(false);
    float _611 = max(material.environment_levels - 1.0, 0.0);
    out_color = vec4(mix(_1199, textureLod(environment, _1255, clamp((1.0 - ((-0.20000000298023223876953125) * log2(max(_1256, 1.0000000031710768509710513471353e-30)) + clamp(material.gloss, 0.0, 1.0))) * _611, 0.0, _611)).xyz, vec3(clamp(material.reflectance, 0.0, 1.0))), 1.0);
}

