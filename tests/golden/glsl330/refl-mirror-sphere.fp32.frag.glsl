#version 330

layout(std140) uniform Material
{
    float reflectance;
    vec4 probe_center;
    float sphere_radius;
} material;

layout(std140) uniform Lighting
{
    vec4 eye;
} lighting;

uniform samplerCube environment;

in vec3 v_position;
in vec3 v_normal;
layout(location = 0) out vec4 out_color;

void main()
{
    vec3 _146 = lighting.eye.xyz - v_position;
    float _152 = dot(v_normal, v_normal);
    bool _153 = _152 > 1.0000000031710768509710513471353e-30;
    vec3 _341;
    if (_153)
    {
        _341 = normalize(v_normal);
    }
    else
    {
        _341 = vec3(0.0, 1.0, 0.0);
    }
    float _229 = dot(_146, _146);
    vec3 _342;
    if (_229 > 1.0000000031710768509710513471353e-30)
    {
        _342 = _146 * inversesqrt(_229);
    }
    else
    {
        _342 = _341;
    }
    vec3 _343;
    if (_153)
    {
        _343 = v_normal * inversesqrt(_152);
    }
    else
    {
        _343 = _342;
    }
    vec3 _176 = -_342;
    vec3 _186 = _176 - (_343 * (2.0 * dot(_343, _176)));
    vec3 _345;
    do
    {
        vec3 _280 = (v_position - material.probe_center.xyz) / vec3(material.sphere_radius);
        float _283 = dot(_280, _280);
        if ((_283 - 1.0) > 0.0)
        {
            _345 = _186;
            break;
        }
        float _292 = dot(_280, _186);
        vec3 _307 = _280 + (_186 * ((-_292) + sqrt(max(_292 * _292 + (1.0 - _283), 0.0))));
        float _326 = max(max(abs(_307.x), abs(_307.y)), abs(_307.z));
        vec3 _344;
        if (_326 > 1.0000000031710768509710513471353e-30)
        {
            _344 = _307 / vec3(_326);
        }
        else
        {
            _344 = _186;
        }
        _345 = _344;
        break;
    } while(false);
    out_color = vec4(textureLod(environment, _345, 0.0).xyz * clamp(material.reflectance, 0.0, 1.0), 1.0);
}

