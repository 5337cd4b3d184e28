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
} material;

uniform samplerCube environment;

in vec3 v_position;
in vec3 v_normal;
layout(location = 0) out vec4 out_color;

void main()
{
    vec3 _225 = lighting.eye.xyz - v_position;
    float _231 = dot(v_normal, v_normal);
    bool _232 = _231 > 1.0000000031710768509710513471353e-30;
    vec3 _605;
    if (_232)
    {
        _605 = normalize(v_normal);
    }
    else
    {
        _605 = vec3(0.0, 1.0, 0.0);
    }
    float _410 = dot(_225, _225);
    vec3 _606;
    if (_410 > 1.0000000031710768509710513471353e-30)
    {
        _606 = _225 * inversesqrt(_410);
    }
    else
    {
        _606 = _605;
    }
    vec3 _607;
    if (_232)
    {
        _607 = v_normal * inversesqrt(_231);
    }
    else
    {
        _607 = _606;
    }
    vec3 _272 = material.diffuse_color * material.diffuse_intensity;
    vec3 _280 = material.specular_color * material.specular_intensity;
    vec3 _283 = -_606;
    vec3 _285 = reflect(_283, _607);
    vec3 _609;
    _609 = material.ambient_color * material.ambient_intensity;
    vec3 _347;
    for (int _608 = 0; _608 < 1; _609 = _347, _608++)
    {
        vec3 _300 = lighting.lights[_608].position.xyz - v_position;
        float _446 = dot(_300, _300);
        vec3 _615;
        if (_446 > 1.0000000031710768509710513471353e-30)
        {
            _615 = _300 * inversesqrt(_446);
        }
        else
        {
            _615 = _607;
        }
        float _313 = dot(_607, _615);
        float _620;
        if (_313 > 0.0)
        {
            float _329 = max(dot(_285, _615), 0.0);
            float _619;
            do
            {
                if (material.specular_power <= 0.0)
                {
                    _619 = 1.0;
                    break;
                }
                float _618;
                if (_329 > 0.0)
                {
                    _618 = exp2(material.specular_power * log2(min(_329, 1.0)));
                }
                else
                {
                    _618 = 0.0;
                }
                _619 = _618;
                break;
            } while(false);
            _620 = _619;
        }
        else
        {
            _620 = 0.0;
        }
        _347 = (_609 + ((_272 * lighting.lights[_608].diffuse.xyz) * max(_313, 0.0))) + ((_280 * lighting.lights[_608].specular.xyz) * _620);
    }
    vec3 _364 = _283 - (_607 * (2.0 * dot(_607, _283)));
    vec3 _498 = clamp(v_position, probe.box_min.xyz, probe.box_max.xyz);
    vec3 _484 = _498;
    vec3 _485 = _364;
    vec3 _514 = probe.box_min.xyz;
    vec3 _515 = probe.box_max.xyz;
    float _611;
    _611 = 3.0000000054977557577780399428115e+38;
    float _627;
    for (int _610 = 0; _610 < 3; _611 = _627, _610++)
    {
        if (_485[_610] > 0.0)
        {
            _627 = min(_611, (_515[_610] - _484[_610]) / _485[_610]);
        }
        else
        {
            float _628;
            if (_485[_610] < 0.0)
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
    vec3 _510 = (_498 + (_364 * max(_611, 0.0))) - probe.center.xyz;
    float _590 = max(max(abs(_510.x), abs(_510.y)), abs(_510.z));
    vec3 _612;
    if (_590 > 1.0000000031710768509710513471353e-30)
    {
        _612 = _510 / vec3(_590);
    }
    else
    {
        _612 = _364;
    }
    out_color = vec4(mix(_609, textureLod(environment, _612, 0.0).xyz, vec3(clamp(material.reflectance, 0.0, 1.0))), 1.0);
}

