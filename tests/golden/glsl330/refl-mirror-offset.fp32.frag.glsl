#version 330

layout(std140) uniform Probe
{
    vec4 center;
    float offset_distance;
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
    vec3 _110 = lighting.eye.xyz - v_position;
    float _116 = dot(v_normal, v_normal);
    bool _117 = _116 > 1.0000000031710768509710513471353e-30;
    vec3 _266;
    if (_117)
    {
        _266 = normalize(v_normal);
    }
    else
    {
        _266 = vec3(0.0, 1.0, 0.0);
    }
    float _191 = dot(_110, _110);
    vec3 _267;
    if (_191 > 1.0000000031710768509710513471353e-30)
    {
        _267 = _110 * inversesqrt(_191);
    }
    else
    {
        _267 = _266;
    }
    vec3 _268;
    if (_117)
    {
        _268 = v_normal * inversesqrt(_116);
    }
    else
    {
        _268 = _267;
    }
    vec3 _142 = -_267;
    vec3 _152 = _142 - (_268 * (2.0 * dot(_268, _142)));
    vec3 _234 = (v_position - probe.center.xyz) + (_152 * probe.offset_distance);
    float _251 = max(max(abs(_234.x), abs(_234.y)), abs(_234.z));
    vec3 _269;
    if (_251 > 1.0000000031710768509710513471353e-30)
    {
        _269 = _234 / vec3(_251);
    }
    else
    {
        _269 = _152;
    }
    out_color = vec4(textureLod(environment, _269, 0.0).xyz * clamp(material.reflectance, 0.0, 1.0), 1.0);
}

