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
    float gloss;
    float environment_levels;
    vec4 probe_center;
    vec4 box_min;
    vec4 box_max;
} material;

layout(std140) uniform Lighting
{
    vec4 eye;
    PointLight lights[2];
} lighting;

uniform sampler2D diffuse_texture;
uniform samplerCube environment;

in vec3 v_position;
in vec3 v_normal;
in vec2 v_uv;
layout(location = 0) out vec4 out_color;

void main()
{
    vec3 _232 = lighting.eye.xyz - v_position;
    float _238 = dot(v_normal, v_normal);
    bool _239 = _238 > 1.0000000031710768509710513471353e-30;
    vec3 _729;
    if (_239)
    {
        _729 = normalize(v_normal);
    }
    else
    {
        _729 = vec3(0.0, 1.0, 0.0);
    }
    float _456 = dot(_232, _232);
    vec3 _730;
    if (_456 > 1.0000000031710768509710513471353e-30)
    {
        _730 = _232 * inversesqrt(_456);
    }
    else
    {
        _730 = _729;
    }
    vec3 _731;
    if (_239)
    {
        _731 = v_normal * inversesqrt(_238);
    }
    else
    {
        _731 = _730;
    }
    vec4 _284 = texture(diffuse_texture, v_uv);
    vec3 _502 = clamp((_284.xyz * material.diffuse_color) * material.diffuse_intensity, vec3(0.0), vec3(65504.0));
    vec3 _508 = clamp(material.specular_color * material.specular_intensity, vec3(0.0), vec3(65504.0));
    vec3 _733;
    _733 = clamp(clamp(material.ambient_color * material.ambient_intensity, vec3(0.0), vec3(65504.0)), vec3(0.0), vec3(65504.0));
    vec3 _591;
    for (int _732 = 0; _732 < 2; _733 = _591, _732++)
    {
        vec3 _319 = lighting.lights[_732].position.xyz - v_position;
        float _516 = dot(_319, _319);
        vec3 _740;
        if (_516 > 1.0000000031710768509710513471353e-30)
        {
            _740 = _319 * inversesqrt(_516);
        }
        else
        {
            _740 = _731;
        }
        vec3 _344 = _740 + _730;
        float _546 = dot(_344, _344);
        vec3 _743;
        if (_546 > 1.0000000031710768509710513471353e-30)
        {
            _743 = _344 * inversesqrt(_546);
        }
        else
        {
            _743 = _740;
        }
        float _353 = max(dot(_731, _743), 0.0);
        float _745;
        do
        {
            if (material.specular_power <= 0.0)
            {
                _745 = 1.0;
                break;
            }
            float _744;
            if (_353 > 0.0)
            {
                _744 = exp2(material.specular_power * log2(_353));
            }
            else
            {
                _744 = 0.0;
            }
            _745 = _744;
            break;
        } while(false);
        _591 = clamp(clamp(_733 + clamp((_502 * lighting.lights[_732].diffuse.xyz) * max(dot(_731, _740), 0.0), vec3(0.0), vec3(65504.0)), vec3(0.0), vec3(65504.0)) + clamp((_508 * lighting.lights[_732].specular.xyz) * _745, vec3(0.0), vec3(65504.0)), vec3(0.0), vec3(65504.0));
    }
    vec3 _380 = -_730;
    vec3 _390 = _380 - (_731 * (2.0 * dot(_731, _380)));
    vec3 param = v_position;
    vec3 param_1 = _390;
    vec3 _739;
    do
    {
        vec3 _595 = material.box_min.xyz;
        vec3 _596 = material.box_max.xyz;
        bool _613 = any(lessThan(v_position, material.box_min.xyz));
        bool _621;
        if (!_613)
        {
            _621 = any(greaterThan(v_position, material.box_max.xyz));
        }
        else
        {
            _621 = _613;
        }
        if (_621)
        {
            _739 = _390;
            break;
        }
        float _735;
        _735 = 3.0000000054977557577780399428115e+38;
        float _752;
        for (int _734 = 0; _734 < 3; _735 = _752, _734++)
        {
            if (param_1[_734] > 0.0)
            {
                _752 = min(_735, (_596[_734] - param[_734]) / param_1[_734]);
            }
            else
            {
                float _753;
                if (param_1[_734] < 0.0)
                {
                    _753 = min(_735, (_595[_734] - param[_734]) / param_1[_734]);
                }
                else
                {
                    _753 = _735;
                }
                _752 = _753;
            }
        }
        vec3 _683 = (v_position + (_390 * max(_735, 0.0))) - material.probe_center.xyz;
        float _702 = max(max(abs(_683.x), abs(_683.y)), abs(_683.z));
        vec3 _736;
        if (_702 > 1.0000000031710768509710513471353e-30)
        {
            _736 = _683 / vec3(_702);
        }
        else
        {
            _736 = _390;
        }
        _739 = _736;
        break;
    } while(false);
    out_color = vec4(clamp(mix(_733, clamp(textureLod(environment, _739, (1.0 - clamp(material.gloss, 0.0, 1.0)) * max(material.environment_levels - 1.0, 0.0)).xyz, vec3(0.0), vec3(65504.0)), vec3(clamp(material.reflectance, 0.0, 1.0))), vec3(0.0), vec3(65504.0)), 1.0);
}

