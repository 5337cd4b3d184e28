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
    PointLight lights[2];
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
    vec4 environment_lod;
} material;

uniform sampler2D diffuse_texture;
uniform samplerCube environment;

in vec3 v_position;
in vec3 v_normal;
in vec2 v_uv;
layout(location = 0) out vec4 out_color;

void main()
{
    vec3 _238 = lighting.eye.xyz - v_position;
    float _244 = dot(v_normal, v_normal);
    bool _245 = _244 > 1.0000000031710768509710513471353e-30;
    vec3 _768;
    if (_245)
    {
        _768 = normalize(v_normal);
    }
    else
    {
        _768 = vec3(0.0, 1.0, 0.0);
    }
    float _490 = dot(_238, _238);
    vec3 _769;
    if (_490 > 1.0000000031710768509710513471353e-30)
    {
        _769 = _238 * inversesqrt(_490);
    }
    else
    {
        _769 = _768;
    }
    vec3 _770;
    if (_245)
    {
        _770 = v_normal * inversesqrt(_244);
    }
    else
    {
        _770 = _769;
    }
    vec4 _293 = texture(diffuse_texture, v_uv);
    vec3 _536 = clamp((_293.xyz * material.diffuse_color) * material.diffuse_intensity, vec3(0.0), vec3(65504.0));
    vec3 _542 = clamp(material.specular_color * material.specular_intensity, vec3(0.0), vec3(65504.0));
    vec3 _772;
    _772 = clamp(clamp(material.ambient_color * material.ambient_intensity, vec3(0.0), vec3(65504.0)), vec3(0.0), vec3(65504.0));
    vec3 _626;
    for (int _771 = 0; _771 < 2; _772 = _626, _771++)
    {
        vec3 _327 = lighting.lights[_771].position.xyz - v_position;
        float _550 = dot(_327, _327);
        vec3 _780;
        if (_550 > 1.0000000031710768509710513471353e-30)
        {
            _780 = _327 * inversesqrt(_550);
        }
        else
        {
            _780 = _770;
        }
        float _341 = dot(_770, _780);
        vec3 _352 = _780 + _769;
        float _580 = dot(_352, _352);
        vec3 _783;
        if (_580 > 1.0000000031710768509710513471353e-30)
        {
            _783 = _352 * inversesqrt(_580);
        }
        else
        {
            _783 = _780;
        }
        float _786;
        if (_341 > 0.0)
        {
            float _368 = max(dot(_770, _783), 0.0);
            float _785;
            do
            {
                if (material.specular_power <= 0.0)
                {
                    _785 = 1.0;
                    break;
                }
                float _784;
                if (_368 > 0.0)
                {
                    _784 = exp2(material.specular_power * log2(min(_368, 1.0)));
                }
                else
                {
                    _784 = 0.0;
                }
                _785 = _784;
                break;
            } while(false);
            _786 = _785;
        }
        else
        {
            _786 = 0.0;
        }
        _626 = clamp(clamp(_772 + clamp((_536 * lighting.lights[_771].diffuse.xyz) * max(_341, 0.0), vec3(0.0), vec3(65504.0)), vec3(0.0), vec3(65504.0)) + clamp((_542 * lighting.lights[_771].specular.xyz) * _786, vec3(0.0), vec3(65504.0)), vec3(0.0), vec3(65504.0));
    }
    vec3 _397 = -_769;
    vec3 _407 = _397 - (_770 * (2.0 * dot(_770, _397)));
    vec3 _644 = clamp(v_position, probe.box_min.xyz, probe.box_max.xyz);
    vec3 _630 = _644;
    vec3 _631 = _407;
    vec3 _660 = probe.box_min.xyz;
    vec3 _661 = probe.box_max.xyz;
    float _774;
    _774 = 3.0000000054977557577780399428115e+38;
    float _795;
    for (int _773 = 0; _773 < 3; _774 = _795, _773++)
    {
        if (_631[_773] > 0.0)
        {
            _795 = min(_774, (_661[_773] - _630[_773]) / _631[_773]);
        }
        else
        {
            float _796;
            if (_631[_773] < 0.0)
            {
                _796 = min(_774, (_660[_773] - _630[_773]) / _631[_773]);
            }
            else
            {
                _796 = _774;
            }
            _795 = _796;
        }
    }
    vec3 _656 = (_644 + (_407 * max(_774, 0.0))) - probe.center.xyz;
    float _736 = max(max(abs(_656.x), abs(_656.y)), abs(_656.z));
    vec3 _775;
    if (_736 > 1.0000000031710768509710513471353e-30)
    {
        _775 = _656 / vec3(_736);
    }
    else
    {
        _775 = _407;
    }
    float _417 = clamp(material.gloss, 0.0, 1.0);
    float _776;
    if (_417 > material.environment_lod.y)
    {
        _776 = material.environment_lod.x;
    }
    else
    {
        _776 = material.environment_lod.z;
    }
    out_color = vec4(clamp(mix(_772, clamp(textureLod(environment, _775, clamp((material.environment_lod.y - _417) * _776 + 1.0, 0.0, material.environment_lod.w)).xyz, vec3(0.0), vec3(65504.0)), vec3(clamp(material.reflectance, 0.0, 1.0))), vec3(0.0), vec3(65504.0)), 1.0);
}

