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
    vec3 _719;
    if (_239)
    {
        _719 = normalize(v_normal);
    }
    else
    {
        _719 = vec3(0.0, 1.0, 0.0);
    }
    float _458 = dot(_232, _232);
    vec3 _720;
    if (_458 > 1.0000000031710768509710513471353e-30)
    {
        _720 = _232 * inversesqrt(_458);
    }
    else
    {
        _720 = _719;
    }
    vec3 _721;
    if (_239)
    {
        _721 = v_normal * inversesqrt(_238);
    }
    else
    {
        _721 = _720;
    }
    vec4 _284 = texture(diffuse_texture, v_uv);
    vec3 _292 = (_284.xyz * material.diffuse_color) * material.diffuse_intensity;
    vec3 _300 = material.specular_color * material.specular_intensity;
    vec3 _723;
    _723 = clamp(clamp(material.ambient_color * material.ambient_intensity, vec3(0.0), vec3(65504.0)), vec3(0.0), vec3(65504.0));
    vec3 _743;
    for (int _722 = 0; _722 < 2; _723 = _743, _722++)
    {
        vec3 _315 = lighting.lights[_722].position.xyz - v_position;
        float _506 = dot(_315, _315);
        vec3 _730;
        if (_506 > 1.0000000031710768509710513471353e-30)
        {
            _730 = _315 * inversesqrt(_506);
        }
        else
        {
            _730 = _721;
        }
        float _323 = dot(_721, _730);
        vec3 _528 = clamp(_723 + clamp((_292 * lighting.lights[_722].diffuse.xyz) * max(_323, 0.0), vec3(0.0), vec3(65504.0)), vec3(0.0), vec3(65504.0));
        if (_323 > 0.0)
        {
            vec3 _346 = _730 + _720;
            float _536 = dot(_346, _346);
            vec3 _733;
            if (_536 > 1.0000000031710768509710513471353e-30)
            {
                _733 = _346 * inversesqrt(_536);
            }
            else
            {
                _733 = _730;
            }
            float _355 = max(dot(_721, _733), 0.0);
            float _735;
            do
            {
                if (material.specular_power <= 0.0)
                {
                    _735 = 1.0;
                    break;
                }
                float _734;
                if (_355 > 0.0)
                {
                    _734 = exp2(material.specular_power * log2(_355));
                }
                else
                {
                    _734 = 0.0;
                }
                _735 = _734;
                break;
            } while(false);
            _743 = clamp(_528 + clamp((_300 * lighting.lights[_722].specular.xyz) * _735, vec3(0.0), vec3(65504.0)), vec3(0.0), vec3(65504.0));
        }
        else
        {
            _743 = _528;
        }
    }
    vec3 _382 = -_720;
    vec3 _392 = _382 - (_721 * (2.0 * dot(_721, _382)));
    vec3 param = v_position;
    vec3 param_1 = _392;
    vec3 _729;
    do
    {
        vec3 _585 = material.box_min.xyz;
        vec3 _586 = material.box_max.xyz;
        bool _603 = any(lessThan(v_position, material.box_min.xyz));
        bool _611;
        if (!_603)
        {
            _611 = any(greaterThan(v_position, material.box_max.xyz));
        }
        else
        {
            _611 = _603;
        }
        if (_611)
        {
            _729 = _392;
            break;
        }
        float _725;
        _725 = 3.0000000054977557577780399428115e+38;
        float _744;
        for (int _724 = 0; _724 < 3; _725 = _744, _724++)
        {
            if (param_1[_724] > 0.0)
            {
                _744 = min(_725, (_586[_724] - param[_724]) / param_1[_724]);
            }
            else
            {
                float _745;
                if (param_1[_724] < 0.0)
                {
                    _745 = min(_725, (_585[_724] - param[_724]) / param_1[_724]);
                }
                else
                {
                    _745 = _725;
                }
                _744 = _745;
            }
        }
        vec3 _673 = (v_position + (_392 * max(_725, 0.0))) - material.probe_center.xyz;
        float _692 = max(max(abs(_673.x), abs(_673.y)), abs(_673.z));
        vec3 _726;
        if (_692 > 1.0000000031710768509710513471353e-30)
        {
            _726 = _673 / vec3(_692);
        }
        else
        {
            _726 = _392;
        }
        _729 = _726;
        break;
    } while(false);
    out_color = vec4(clamp(mix(_723, clamp(textureLod(environment, _729, (1.0 - clamp(material.gloss, 0.0, 1.0)) * max(material.environment_levels - 1.0, 0.0)).xyz, vec3(0.0), vec3(65504.0)), vec3(clamp(material.reflectance, 0.0, 1.0))), vec3(0.0), vec3(65504.0)), 1.0);
}

