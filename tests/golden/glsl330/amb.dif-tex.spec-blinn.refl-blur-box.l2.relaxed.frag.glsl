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
    float environment_levels;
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
    vec3 _741;
    if (_245)
    {
        _741 = normalize(v_normal);
    }
    else
    {
        _741 = vec3(0.0, 1.0, 0.0);
    }
    float _468 = dot(_238, _238);
    vec3 _742;
    if (_468 > 1.0000000031710768509710513471353e-30)
    {
        _742 = _238 * inversesqrt(_468);
    }
    else
    {
        _742 = _741;
    }
    vec3 _743;
    if (_245)
    {
        _743 = v_normal * inversesqrt(_244);
    }
    else
    {
        _743 = _742;
    }
    vec4 _293 = texture(diffuse_texture, v_uv);
    vec3 _514 = clamp((_293.xyz * material.diffuse_color) * material.diffuse_intensity, vec3(0.0), vec3(65504.0));
    vec3 _520 = clamp(material.specular_color * material.specular_intensity, vec3(0.0), vec3(65504.0));
    vec3 _745;
    _745 = clamp(clamp(material.ambient_color * material.ambient_intensity, vec3(0.0), vec3(65504.0)), vec3(0.0), vec3(65504.0));
    vec3 _604;
    for (int _744 = 0; _744 < 2; _745 = _604, _744++)
    {
        vec3 _327 = lighting.lights[_744].position.xyz - v_position;
        float _528 = dot(_327, _327);
        vec3 _751;
        if (_528 > 1.0000000031710768509710513471353e-30)
        {
            _751 = _327 * inversesqrt(_528);
        }
        else
        {
            _751 = _743;
        }
        float _341 = dot(_743, _751);
        vec3 _352 = _751 + _742;
        float _558 = dot(_352, _352);
        vec3 _754;
        if (_558 > 1.0000000031710768509710513471353e-30)
        {
            _754 = _352 * inversesqrt(_558);
        }
        else
        {
            _754 = _751;
        }
        float _757;
        if (_341 > 0.0)
        {
            float _368 = max(dot(_743, _754), 0.0);
            float _756;
            do
            {
                if (material.specular_power <= 0.0)
                {
                    _756 = 1.0;
                    break;
                }
                float _755;
                if (_368 > 0.0)
                {
                    _755 = exp2(material.specular_power * log2(min(_368, 1.0)));
                }
                else
                {
                    _755 = 0.0;
                }
                _756 = _755;
                break;
            } while(false);
            _757 = _756;
        }
        else
        {
            _757 = 0.0;
        }
        _604 = clamp(clamp(_745 + clamp((_514 * lighting.lights[_744].diffuse.xyz) * max(_341, 0.0), vec3(0.0), vec3(65504.0)), vec3(0.0), vec3(65504.0)) + clamp((_520 * lighting.lights[_744].specular.xyz) * _757, vec3(0.0), vec3(65504.0)), vec3(0.0), vec3(65504.0));
    }
    vec3 _397 = -_742;
    vec3 _407 = _397 - (_743 * (2.0 * dot(_743, _397)));
    vec3 _622 = clamp(v_position, probe.box_min.xyz, probe.box_max.xyz);
    vec3 _608 = _622;
    vec3 _609 = _407;
    vec3 _638 = probe.box_min.xyz;
    vec3 _639 = probe.box_max.xyz;
    float _747;
    _747 = 3.0000000054977557577780399428115e+38;
    float _766;
    for (int _746 = 0; _746 < 3; _747 = _766, _746++)
    {
        if (_609[_746] > 0.0)
        {
            _766 = min(_747, (_639[_746] - _608[_746]) / _609[_746]);
        }
        else
        {
            float _767;
            if (_609[_746] < 0.0)
            {
                _767 = min(_747, (_638[_746] - _608[_746]) / _609[_746]);
            }
            else
            {
                _767 = _747;
            }
            _766 = _767;
        }
    }
    vec3 _634 = (_622 + (_407 * max(_747, 0.0))) - probe.center.xyz;
    float _714 = max(max(abs(_634.x), abs(_634.y)), abs(_634.z));
    vec3 _748;
    if (_714 > 1.0000000031710768509710513471353e-30)
    {
        _748 = _634 / vec3(_714);
    }
    else
    {
        _748 = _407;
    }
    out_color = vec4(clamp(mix(_745, clamp(textureLod(environment, _748, (1.0 - clamp(material.gloss, 0.0, 1.0)) * max(material.environment_levels - 1.0, 0.0)).xyz, vec3(0.0), vec3(65504.0)), vec3(clamp(material.reflectance, 0.0, 1.0))), vec3(0.0), vec3(65504.0)), 1.0);
}

