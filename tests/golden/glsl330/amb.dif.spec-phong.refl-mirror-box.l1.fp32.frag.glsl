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
    vec3 _220 = lighting.eye.xyz - v_position;
    float _226 = dot(v_normal, v_normal);
    bool _227 = _226 > 1.0000000031710768509710513471353e-30;
    vec3 _595;
    if (_227)
    {
        _595 = normalize(v_normal);
    }
    else
    {
        _595 = vec3(0.0, 1.0, 0.0);
    }
    float _399 = dot(_220, _220);
    vec3 _596;
    if (_399 > 1.0000000031710768509710513471353e-30)
    {
        _596 = _220 * inversesqrt(_399);
    }
    else
    {
        _596 = _595;
    }
    vec3 _597;
    if (_227)
    {
        _597 = v_normal * inversesqrt(_226);
    }
    else
    {
        _597 = _596;
    }
    vec3 _265 = material.diffuse_color * material.diffuse_intensity;
    vec3 _273 = material.specular_color * material.specular_intensity;
    vec3 _276 = -_596;
    vec3 _278 = reflect(_276, _597);
    vec3 _599;
    _599 = material.ambient_color * material.ambient_intensity;
    vec3 _331;
    for (int _598 = 0; _598 < 1; _599 = _331, _598++)
    {
        vec3 _293 = lighting.lights[_598].position.xyz - v_position;
        float _435 = dot(_293, _293);
        vec3 _606;
        if (_435 > 1.0000000031710768509710513471353e-30)
        {
            _606 = _293 * inversesqrt(_435);
        }
        else
        {
            _606 = _597;
        }
        float _315 = max(dot(_278, _606), 0.0);
        float _610;
        do
        {
            if (material.specular_power <= 0.0)
            {
                _610 = 1.0;
                break;
            }
            float _609;
            if (_315 > 0.0)
            {
                _609 = exp2(material.specular_power * log2(min(_315, 1.0)));
            }
            else
            {
                _609 = 0.0;
            }
            _610 = _609;
            break;
        } while(false);
        _331 = (_599 + ((_265 * lighting.lights[_598].diffuse.xyz) * max(dot(_597, _606), 0.0))) + ((_273 * lighting.lights[_598].specular.xyz) * _610);
    }
    vec3 _348 = _276 - (_597 * (2.0 * dot(_597, _276)));
    vec3 param = v_position;
    vec3 param_1 = _348;
    vec3 _605;
    do
    {
        vec3 _473 = material.box_min.xyz;
        vec3 _474 = material.box_max.xyz;
        bool _491 = any(lessThan(v_position, material.box_min.xyz));
        bool _499;
        if (!_491)
        {
            _499 = any(greaterThan(v_position, material.box_max.xyz));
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
        _601 = 3.0000000054977557577780399428115e+38;
        float _615;
        for (int _600 = 0; _600 < 3; _601 = _615, _600++)
        {
            if (param_1[_600] > 0.0)
            {
                _615 = min(_601, (_474[_600] - param[_600]) / param_1[_600]);
            }
            else
            {
                float _616;
                if (param_1[_600] < 0.0)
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
        vec3 _561 = (v_position + (_348 * max(_601, 0.0))) - material.probe_center.xyz;
        float _580 = max(max(abs(_561.x), abs(_561.y)), abs(_561.z));
        vec3 _602;
        if (_580 > 1.0000000031710768509710513471353e-30)
        {
            _602 = _561 / vec3(_580);
        }
        else
        {
            _602 = _348;
        }
        _605 = _602;
        break;
    } while(false);
    out_color = vec4(mix(_599, textureLod(environment, _605, 0.0).xyz, vec3(clamp(material.reflectance, 0.0, 1.0))), 1.0);
}

