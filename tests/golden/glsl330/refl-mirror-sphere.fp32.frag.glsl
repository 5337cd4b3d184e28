#version 330

layout(std140) uniform Probe
{
    vec4 center;
    float radius;
} probe;

layout(std140) uniform Lighting
{
    vec4 eye;
} lighting;

layout(std140) uniform Material
{
    float reflectance;
} material;

uniform samplerCube environment;

in vec3 v_position;
in vec3 v_normal;
layout(location = 0) out vec4 out_color;

void main()
{
    vec3 _173 = lighting.eye.xyz - v_position;
    float _179 = dot(v_normal, v_normal);
    bool _180 = _179 > 1.0000000031710768509710513471353e-30;
    vec3 _391;
    if (_180)
    {
        _391 = normalize(v_normal);
    }
    else
    {
        _391 = vec3(0.0, 1.0, 0.0);
    }
    float _252 = dot(_173, _173);
    vec3 _392;
    if (_252 > 1.0000000031710768509710513471353e-30)
    {
        _392 = _173 * inversesqrt(_252);
    }
    else
    {
        _392 = _391;
    }
    vec3 _393;
    if (_180)
    {
        _393 = v_normal * inversesqrt(_179);
    }
    else
    {
        _393 = _392;
    }
    vec3 _203 = -_392;
    vec3 _213 = _203 - (_393 * (2.0 * dot(_393, _203)));
    vec3 _303 = (v_position - probe.center.xyz) / vec3(max(probe.radius, 1.0000000031710768509710513471353e-30));
    float _314 = max(max(abs(_303.x), abs(_303.y)), abs(_303.z));
    vec3 _394;
    if (_314 > 1.0)
    {
        _394 = _303 / vec3(_314);
    }
    else
    {
        _394 = _303;
    }
    float _325 = dot(_394, _394);
    vec3 _395;
    if (_325 > 1.0)
    {
        _395 = _394 * inversesqrt(_325);
    }
    else
    {
        _395 = _394;
    }
    float _336 = dot(_395, _213);
    vec3 _355 = _395 + (_213 * max((-_336) + sqrt(max(_336 * _336 + (1.0 - dot(_395, _395)), 0.0)), 0.0));
    float _373 = max(max(abs(_355.x), abs(_355.y)), abs(_355.z));
    vec3 _396;
    if (_373 > 1.0000000031710768509710513471353e-30)
    {
        _396 = _355 / vec3(_373);
    }
    else
    {
        _396 = _213;
    }
    out_color = vec4(textureLod(environment, _396, 0.0).xyz * clamp(material.reflectance, 0.0, 1.0), 1.0);
}

