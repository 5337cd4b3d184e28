#version 330

struct PointLight
{
    vec4 position;
    vec4 diffuse;
    vec4 specular;
};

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
    vec4 probe_center;
    vec4 box_min;
    vec4 box_max;
} material;

layout(std140) uniform Lighting
{
    vec4 eye;
    PointLight lights[1];
} lighting;

uniform samplerCube environment;

in vec3 v_position;
in vec3 v_normal;
layout(location = 0) out vec4 out_color;

void main()
{
    vec3 _219 = lighting.eye.xyz - v_position;
    float _225 = dot(v_normal, v_normal);
    bool _226 = _225 > 1.0000000031710768509710513471353e-30;
    vec3 _593;
    if (_226)
    {
        _593 = normalize(v_normal);
    }
    else
    {
        _593 = vec3(0.0, 1.0, 0.0);
    }
    float _398 = dot(_219, _219);
    vec3 _594;
    if (_398 > 1.0000000031710768509710513471353e-30)
    {
        _594 = _219 * inversesqrt(_398);
    }
    else
    {
        _594 = _593;
    }
    vec3 _595;
    if (_226)
    {
        _595 = v_normal * inversesqrt(_225);
    }
    else
    {
        _595 = _594;
    }
    vec3 _264 = material.diffuse_color * material.diffuse_intensity;
    vec3 _272 = material.specular_color * material.specular_intensity;
    vec3 _275 = -_594;
    vec3 _277 = reflect(_275, _595);
    vec3 _597;
    _597 = material.ambient_color * material.ambient_intensity;
    vec3 _330;
    for (int _596 = 0; _596 < 1; _597 = _330, _596++)
    {
        vec3 _292 = lighting.lights[_596].position.xyz - v_position;
        float _434 = dot(_292, _292);
        vec3 _604;
        if (_434 > 1.0000000031710768509710513471353e-30)
        {
            _604 = _292 * inversesqrt(_434);
        }
        else
        {
            _604 = _595;
        }
        float _314 = max(dot(_277, _604), 0.0);
        float _608;
        do
        {
            if (material.specular_power <= 0.0)
            {
                _608 = 1.0;
                break;
            }
            float _607;
            if (_314 > 0.0)
            {
                _607 = exp2(material.specular_power * log2(_314));
            }
            else
            {
                _607 = 0.0;
            }
            _608 = _607;
            break;
        } while(false);
        _330 = (_597 + ((_264 * lighting.lights[_596].diffuse.xyz) * max(dot(_595, _604), 0.0))) + ((_272 * lighting.lights[_596].specular.xyz) * _608);
    }
    vec3 _347 = _275 - (_595 * (2.0 * dot(_595, _275)));
    vec3 param = v_position;
    vec3 param_1 = _347;
    vec3 _603;
    do
    {
        vec3 _471 = material.box_min.xyz;
        vec3 _472 = material.box_max.xyz;
        bool _489 = any(lessThan(v_position, material.box_min.xyz));
        bool _497;
        if (!_489)
        {
            _497 = any(greaterThan(v_position, material.box_max.xyz));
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
        _599 = 3.0000000054977557577780399428115e+38;
        float _613;
        for (int _598 = 0; _598 < 3; _599 = _613, _598++)
        {
            if (param_1[_598] > 0.0)
            {
                _613 = min(_599, (_472[_598] - param[_598]) / param_1[_598]);
            }
            else
            {
                float _614;
                if (param_1[_598] < 0.0)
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
        vec3 _559 = (v_position + (_347 * max(_599, 0.0))) - material.probe_center.xyz;
        float _578 = max(max(abs(_559.x), abs(_559.y)), abs(_559.z));
        vec3 _600;
        if (_578 > 1.0000000031710768509710513471353e-30)
        {
            _600 = _559 / vec3(_578);
        }
        else
        {
            _600 = _347;
        }
        _603 = _600;
        break;
    } while(false);
    out_color = vec4(mix(_597, textureLod(environment, _603, 0.0).xyz, vec3(clamp(material.reflectance, 0.0, 1.0))), 1.0);
}

