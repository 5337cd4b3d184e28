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
    vec3 _233 = lighting.eye.xyz - v_position;
    float _239 = dot(v_normal, v_normal);
    bool _240 = _239 > 1.0000000031710768509710513471353e-30;
    vec3 _731;
    if (_240)
    {
        _731 = normalize(v_normal);
    }
    else
    {
        _731 = vec3(0.0, 1.0, 0.0);
    }
    float _457 = dot(_233, _233);
    vec3 _732;
    if (_457 > 1.0000000031710768509710513471353e-30)
    {
        _732 = _233 * inversesqrt(_457);
    }
    else
    {
        _732 = _731;
    }
    vec3 _733;
    if (_240)
    {
        _733 = v_normal * inversesqrt(_239);
    }
    else
    {
        _733 = _732;
    }
    vec4 _285 = texture(diffuse_texture, v_uv);
    vec3 _503 = clamp((_285.xyz * material.diffuse_color) * material.diffuse_intensity, vec3(0.0), vec3(65504.0));
    vec3 _509 = clamp(material.specular_color * material.specular_intensity, vec3(0.0), vec3(65504.0));
    vec3 _735;
    _735 = clamp(clamp(material.ambient_color * material.ambient_intensity, vec3(0.0), vec3(65504.0)), vec3(0.0), vec3(65504.0));
    vec3 _593;
    for (int _734 = 0; _734 < 2; _735 = _593, _734++)
    {
        vec3 _320 = lighting.lights[_734].position.xyz - v_position;
        float _517 = dot(_320, _320);
        vec3 _742;
        if (_517 > 1.0000000031710768509710513471353e-30)
        {
            _742 = _320 * inversesqrt(_517);
        }
        else
        {
            _742 = _733;
        }
        vec3 _345 = _742 + _732;
        float _547 = dot(_345, _345);
        vec3 _745;
        if (_547 > 1.0000000031710768509710513471353e-30)
        {
            _745 = _345 * inversesqrt(_547);
        }
        else
        {
            _745 = _742;
        }
        float _354 = max(dot(_733, _745), 0.0);
        float _747;
        do
        {
            if (material.specular_power <= 0.0)
            {
                _747 = 1.0;
                break;
            }
            float _746;
            if (_354 > 0.0)
            {
                _746 = exp2(material.specular_power * log2(min(_354, 1.0)));
            }
            else
            {
                _746 = 0.0;
            }
            _747 = _746;
            break;
        } while(false);
        _593 = clamp(clamp(_735 + clamp((_503 * lighting.lights[_734].diffuse.xyz) * max(dot(_733, _742), 0.0), vec3(0.0), vec3(65504.0)), vec3(0.0), vec3(65504.0)) + clamp((_509 * lighting.lights[_734].specular.xyz) * _747, vec3(0.0), vec3(65504.0)), vec3(0.0), vec3(65504.0));
    }
    vec3 _381 = -_732;
    vec3 _391 = _381 - (_733 * (2.0 * dot(_733, _381)));
    vec3 param = v_position;
    vec3 param_1 = _391;
    vec3 _741;
    do
    {
        vec3 _597 = material.box_min.xyz;
        vec3 _598 = material.box_max.xyz;
        bool _615 = any(lessThan(v_position, material.box_min.xyz));
        bool _623;
        if (!_615)
        {
            _623 = any(greaterThan(v_position, material.box_max.xyz));
        }
        else
        {
            _623 = _615;
        }
        if (_623)
        {
            _741 = _391;
            break;
        }
        float _737;
        _737 = 3.0000000054977557577780399428115e+38;
        float _754;
        for (int _736 = 0; _736 < 3; _737 = _754, _736++)
        {
            if (param_1[_736] > 0.0)
            {
                _754 = min(_737, (_598[_736] - param[_736]) / param_1[_736]);
            }
            else
            {
                float _755;
                if (param_1[_736] < 0.0)
                {
                    _755 = min(_737, (_597[_736] - param[_736]) / param_1[_736]);
                }
                else
                {
                    _755 = _737;
                }
                _754 = _755;
            }
        }
        vec3 _685 = (v_position + (_391 * max(_737, 0.0))) - material.probe_center.xyz;
        float _704 = max(max(abs(_685.x), abs(_685.y)), abs(_685.z));
        vec3 _738;
        if (_704 > 1.0000000031710768509710513471353e-30)
        {
            _738 = _685 / vec3(_704);
        }
        else
        {
            _738 = _391;
        }
        _741 = _738;
        break;
    } while(false);
    out_color = vec4(clamp(mix(_735, clamp(textureLod(environment, _741, (1.0 - clamp(material.gloss, 0.0, 1.0)) * max(material.environment_levels - 1.0, 0.0)).xyz, vec3(0.0), vec3(65504.0)), vec3(clamp(material.reflectance, 0.0, 1.0))), vec3(0.0), vec3(65504.0)), 1.0);
}

