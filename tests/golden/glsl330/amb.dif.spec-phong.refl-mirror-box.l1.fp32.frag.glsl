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
    vec3 _599;
    if (_226)
    {
        _599 = normalize(v_normal);
    }
    else
    {
        _599 = vec3(0.0, 1.0, 0.0);
    }
    float _404 = dot(_219, _219);
    vec3 _600;
    if (_404 > 1.0000000031710768509710513471353e-30)
    {
        _600 = _219 * inversesqrt(_404);
    }
    else
    {
        _600 = _599;
    }
    vec3 _601;
    if (_226)
    {
        _601 = v_normal * inversesqrt(_225);
    }
    else
    {
        _601 = _600;
    }
    vec3 _264 = material.diffuse_color * material.diffuse_intensity;
    vec3 _272 = material.specular_color * material.specular_intensity;
    vec3 _275 = -_600;
    vec3 _277 = reflect(_275, _601);
    vec3 _603;
    _603 = material.ambient_color * material.ambient_intensity;
    vec3 _620;
    for (int _602 = 0; _602 < 1; _603 = _620, _602++)
    {
        vec3 _292 = lighting.lights[_602].position.xyz - v_position;
        float _440 = dot(_292, _292);
        vec3 _610;
        if (_440 > 1.0000000031710768509710513471353e-30)
        {
            _610 = _292 * inversesqrt(_440);
        }
        else
        {
            _610 = _601;
        }
        float _300 = dot(_601, _610);
        vec3 _311 = _603 + ((_264 * lighting.lights[_602].diffuse.xyz) * max(_300, 0.0));
        if (_300 > 0.0)
        {
            float _320 = max(dot(_277, _610), 0.0);
            float _614;
            do
            {
                if (material.specular_power <= 0.0)
                {
                    _614 = 1.0;
                    break;
                }
                float _613;
                if (_320 > 0.0)
                {
                    _613 = exp2(material.specular_power * log2(_320));
                }
                else
                {
                    _613 = 0.0;
                }
                _614 = _613;
                break;
            } while(false);
            _620 = _311 + ((_272 * lighting.lights[_602].specular.xyz) * _614);
        }
        else
        {
            _620 = _311;
        }
    }
    vec3 _353 = _275 - (_601 * (2.0 * dot(_601, _275)));
    vec3 param = v_position;
    vec3 param_1 = _353;
    vec3 _609;
    do
    {
        vec3 _477 = material.box_min.xyz;
        vec3 _478 = material.box_max.xyz;
        bool _495 = any(lessThan(v_position, material.box_min.xyz));
        bool _503;
        if (!_495)
        {
            _503 = any(greaterThan(v_position, material.box_max.xyz));
        }
        else
        {
            _503 = _495;
        }
        if (_503)
        {
            _609 = _353;
            break;
        }
        float _605;
        _605 = 3.0000000054977557577780399428115e+38;
        float _621;
        for (int _604 = 0; _604 < 3; _605 = _621, _604++)
        {
            if (param_1[_604] > 0.0)
            {
                _621 = min(_605, (_478[_604] - param[_604]) / param_1[_604]);
            }
            else
            {
                float _622;
                if (param_1[_604] < 0.0)
                {
                    _622 = min(_605, (_477[_604] - param[_604]) / param_1[_604]);
                }
                else
                {
                    _622 = _605;
                }
                _621 = _622;
            }
        }
        vec3 _565 = (v_position + (_353 * max(_605, 0.0))) - material.probe_center.xyz;
        float _584 = max(max(abs(_565.x), abs(_565.y)), abs(_565.z));
        vec3 _606;
        if (_584 > 1.0000000031710768509710513471353e-30)
        {
            _606 = _565 / vec3(_584);
        }
        else
        {
            _606 = _353;
        }
        _609 = _606;
        break;
    } while(false);
    out_color = vec4(mix(_603, textureLod(environment, _609, 0.0).xyz, vec3(clamp(material.reflectance, 0.0, 1.0))), 1.0);
}

