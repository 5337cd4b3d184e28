#version 330

struct PointLight
{
    vec4 position;
    vec4 diffuse;
};

layout(std140) uniform Material
{
    vec3 diffuse_color;
    float diffuse_intensity;
    vec3 emissive_color;
} material;

layout(std140) uniform Lighting
{
    PointLight lights[1];
} lighting;

in vec3 v_position;
in vec3 v_normal;
layout(location = 0) out vec4 out_color;

void main()
{
    float _129 = dot(v_normal, v_normal);
    vec3 _159;
    if (_129 > 1.0000000031710768509710513471353e-30)
    {
        _159 = v_normal * inversesqrt(_129);
    }
    else
    {
        _159 = vec3(0.0, 1.0, 0.0);
    }
    vec3 _63 = material.diffuse_color * material.diffuse_intensity;
    vec3 _161;
    _161 = vec3(0.0);
    vec3 _105;
    for (int _160 = 0; _160 < 1; _161 = _105, _160++)
    {
        vec3 _88 = lighting.lights[_160].position.xyz - v_position;
        float _147 = dot(_88, _88);
        vec3 _162;
        if (_147 > 1.0000000031710768509710513471353e-30)
        {
            _162 = _88 * inversesqrt(_147);
        }
        else
        {
            _162 = _159;
        }
        _105 = _161 + ((_63 * lighting.lights[_160].diffuse.xyz) * max(dot(_159, _162), 0.0));
    }
    out_color = vec4(max(material.emissive_color, _161), 1.0);
}

