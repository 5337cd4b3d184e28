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
    float _131 = dot(v_normal, v_normal);
    vec3 _161;
    if (_131 > 1.0000000031710768509710513471353e-30)
    {
        _161 = v_normal * inversesqrt(_131);
    }
    else
    {
        _161 = vec3(0.0, 1.0, 0.0);
    }
    vec3 _63 = material.diffuse_color * material.diffuse_intensity;
    vec3 _163;
    _163 = vec3(0.0);
    vec3 _107;
    for (int _162 = 0; _162 < 1; _163 = _107, _162++)
    {
        vec3 _88 = lighting.lights[_162].position.xyz - v_position;
        float _149 = dot(_88, _88);
        vec3 _164;
        if (_149 > 1.0000000031710768509710513471353e-30)
        {
            _164 = _88 * inversesqrt(_149);
        }
        else
        {
            _164 = _161;
        }
        _107 = _163 + ((_63 * lighting.lights[_162].diffuse.xyz) * max(dot(_161, _164), 0.0));
    }
    out_color = vec4(max(material.emissive_color, _163), 1.0);
}

