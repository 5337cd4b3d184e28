#include "builder.hpp"

#include <cmath>
#include <cstring>
#include <sstream>

#include <glm/geometric.hpp>
#include <tiny_gltf.h>

namespace glint::scenegen {
namespace {
constexpr float kPi = 3.14159265358979f;
}

uint32_t Part::vertex(glm::vec3 p, glm::vec3 n, glm::vec2 uv) {
  positions.push_back(p);
  normals.push_back(glm::normalize(n));
  uvs.push_back(uv);
  return uint32_t(positions.size() - 1);
}

void Part::triangle(uint32_t a, uint32_t b, uint32_t c) {
  const glm::vec3 face = glm::cross(positions[b] - positions[a], positions[c] - positions[a]);
  if (glm::length(face) < 1e-10f) return;  // degenerate (a lathe's pole)
  if (glm::dot(face, normals[a] + normals[b] + normals[c]) < 0) std::swap(b, c);
  indices.insert(indices.end(), {a, b, c});
}

void Part::quad(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, glm::vec3 n, float tile, Uv uv) {
  auto map = [&](glm::vec3 p, glm::vec2 unit) -> glm::vec2 {
    switch (uv) {
      case Uv::xy: return glm::vec2(p.x, p.y) / tile;
      case Uv::xz: return glm::vec2(p.x, p.z) / tile;
      case Uv::zy: return glm::vec2(p.z, p.y) / tile;
      case Uv::unit: break;
    }
    return unit;
  };
  const uint32_t ia = vertex(a, n, map(a, {0, 0})), ib = vertex(b, n, map(b, {1, 0})), ic = vertex(c, n, map(c, {1, 1})),
                 id = vertex(d, n, map(d, {0, 1}));
  triangle(ia, ib, ic);
  triangle(ia, ic, id);
}

void Part::lathe(const std::vector<std::pair<float, float>>& profile, int segments) {
  const size_t n = profile.size();
  std::vector<glm::vec2> normal2(n);
  std::vector<float> arc(n, 0.0f);
  for (size_t i = 0; i < n; ++i) {
    const auto& p = profile[i == 0 ? 0 : i - 1];
    const auto& q = profile[i + 1 == n ? n - 1 : i + 1];
    const glm::vec2 t(q.first - p.first, q.second - p.second);
    normal2[i] = glm::normalize(glm::vec2(t.y, -t.x));  // (radial, up)
    if (i) arc[i] = arc[i - 1] + glm::length(glm::vec2(profile[i].first - profile[i - 1].first,
                                                       profile[i].second - profile[i - 1].second));
  }
  const uint32_t base = uint32_t(positions.size());
  for (int s = 0; s <= segments; ++s) {
    const float phi = 2.0f * kPi * float(s % segments) / float(segments);
    const float cx = std::cos(phi), sz = std::sin(phi);
    for (size_t i = 0; i < n; ++i)
      vertex({profile[i].first * cx, profile[i].second, profile[i].first * sz},
             {normal2[i].x * cx, normal2[i].y, normal2[i].x * sz}, {float(s) / float(segments), arc[i]});
  }
  for (int s = 0; s < segments; ++s)
    for (size_t i = 0; i + 1 < n; ++i) {
      const uint32_t a = base + uint32_t(size_t(s) * n + i), b = a + 1, c = a + uint32_t(n), d = c + 1;
      triangle(a, c, d);
      triangle(a, d, b);
    }
}

void Part::cylinder(glm::vec3 p0, glm::vec3 p1, float radius, int segments) {
  const glm::vec3 axis = glm::normalize(p1 - p0);
  const glm::vec3 helper = std::abs(axis.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  const glm::vec3 u = glm::normalize(glm::cross(axis, helper)), v = glm::cross(axis, u);
  const float length = glm::length(p1 - p0);
  const uint32_t side = uint32_t(positions.size());
  for (int s = 0; s <= segments; ++s) {
    const float phi = 2.0f * kPi * float(s % segments) / float(segments);
    const glm::vec3 r = std::cos(phi) * u + std::sin(phi) * v;
    vertex(p0 + radius * r, r, {float(s) / float(segments), 0});
    vertex(p1 + radius * r, r, {float(s) / float(segments), length});
  }
  for (int s = 0; s < segments; ++s) {
    const uint32_t a = side + uint32_t(2 * s);
    triangle(a, a + 2, a + 3);
    triangle(a, a + 3, a + 1);
  }
  for (int end = 0; end < 2; ++end) {
    const glm::vec3 c = end ? p1 : p0, n = end ? axis : -axis;
    const uint32_t centre = vertex(c, n, {0.5f, 0.5f});
    for (int s = 0; s <= segments; ++s) {
      const float phi = 2.0f * kPi * float(s % segments) / float(segments);
      vertex(c + radius * (std::cos(phi) * u + std::sin(phi) * v), n, {0.5f + 0.5f * std::cos(phi), 0.5f + 0.5f * std::sin(phi)});
    }
    for (int s = 0; s < segments; ++s) triangle(centre, centre + 1 + uint32_t(s), centre + 2 + uint32_t(s));
  }
}

void Part::sphere(glm::vec3 center, float radius, int segments, int rings) {
  const uint32_t base = uint32_t(positions.size());
  for (int r = 0; r <= rings; ++r) {
    const float theta = kPi * float(r) / float(rings);
    for (int s = 0; s <= segments; ++s) {
      const float phi = 2.0f * kPi * float(s % segments) / float(segments);
      const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
      vertex(center + radius * n, n, {float(s) / float(segments), float(r) / float(rings)});
    }
  }
  const uint32_t row = uint32_t(segments + 1);
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const uint32_t a = base + uint32_t(r) * row + uint32_t(s), b = a + 1, c = a + row, d = c + 1;
      triangle(a, c, d);
      triangle(a, d, b);
    }
}

void Part::box_outside(glm::vec3 lo, glm::vec3 hi) {
  quad({hi.x, lo.y, lo.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {hi.x, hi.y, lo.z}, {1, 0, 0}, 1, Uv::zy);
  quad({lo.x, lo.y, lo.z}, {lo.x, lo.y, hi.z}, {lo.x, hi.y, hi.z}, {lo.x, hi.y, lo.z}, {-1, 0, 0}, 1, Uv::zy);
  quad({lo.x, hi.y, lo.z}, {hi.x, hi.y, lo.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}, {0, 1, 0}, 1, Uv::xz);
  quad({lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, lo.y, hi.z}, {lo.x, lo.y, hi.z}, {0, -1, 0}, 1, Uv::xz);
  quad({lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}, {0, 0, 1}, 1, Uv::xy);
  quad({lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {lo.x, hi.y, lo.z}, {0, 0, -1}, 1, Uv::xy);
}

void Part::box_inside(glm::vec3 lo, glm::vec3 hi) {
  quad({hi.x, lo.y, lo.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {hi.x, hi.y, lo.z}, {-1, 0, 0}, 1, Uv::zy);
  quad({lo.x, lo.y, lo.z}, {lo.x, lo.y, hi.z}, {lo.x, hi.y, hi.z}, {lo.x, hi.y, lo.z}, {1, 0, 0}, 1, Uv::zy);
  quad({lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, lo.y, hi.z}, {lo.x, lo.y, hi.z}, {0, 1, 0}, 1, Uv::xz);
  quad({lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}, {0, 0, -1}, 1, Uv::xy);
  quad({lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {lo.x, hi.y, lo.z}, {0, 0, 1}, 1, Uv::xy);
}

void Part::frame_top(glm::vec3 lo, glm::vec3 hi, float rim) {
  const float y = hi.y, x0 = lo.x, x1 = hi.x, z0 = lo.z, z1 = hi.z;
  const float ix0 = x0 + rim, ix1 = x1 - rim, iz0 = z0 + rim, iz1 = z1 - rim;
  const glm::vec3 up(0, 1, 0);
  quad({x0, y, z0}, {x1, y, z0}, {x1, y, iz0}, {x0, y, iz0}, up, 1, Uv::xz);
  quad({x0, y, iz1}, {x1, y, iz1}, {x1, y, z1}, {x0, y, z1}, up, 1, Uv::xz);
  quad({x0, y, iz0}, {ix0, y, iz0}, {ix0, y, iz1}, {x0, y, iz1}, up, 1, Uv::xz);
  quad({ix1, y, iz0}, {x1, y, iz0}, {x1, y, iz1}, {ix1, y, iz1}, up, 1, Uv::xz);
}

int Builder::material(const std::string& name) {
  materials_.push_back(name);
  return int(materials_.size() - 1);
}

int Builder::group(const std::string& name) {
  nodes_.push_back({name, -1, -1, {}, {}, {0, 0, 0, 1}});
  roots_.push_back(int(nodes_.size() - 1));
  return roots_.back();
}

int Builder::node(int parent, const std::string& name, const Part& part, int material, std::array<double, 3> translation,
                  std::array<double, 4> rotation) {
  meshes_.push_back({part, material});
  nodes_.push_back({name, int(meshes_.size() - 1), -1, {}, translation, rotation});
  const int index = int(nodes_.size() - 1);
  nodes_[size_t(parent)].children.push_back(index);
  return index;
}

void Builder::point_light(const std::string& name, std::array<double, 3> color, double intensity,
                          std::array<double, 3> position) {
  lights_.push_back({name, color, intensity});
  nodes_.push_back({name, -1, int(lights_.size() - 1), {}, position, {0, 0, 0, 1}});
  roots_.push_back(int(nodes_.size() - 1));
}

std::string Builder::write_glb() const {
  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = "glint-scenegen";
  m.buffers.emplace_back();
  auto& data = m.buffers[0].data;
  auto view = [&](const void* bytes, size_t size, int target) {
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = data.size();
    v.byteLength = size;
    v.target = target;
    const auto* p = static_cast<const unsigned char*>(bytes);
    data.insert(data.end(), p, p + size);
    while (data.size() % 4) data.push_back(0);
    m.bufferViews.push_back(v);
    return int(m.bufferViews.size() - 1);
  };
  auto accessor = [&](int bufferView, int component, int type, size_t count) {
    tinygltf::Accessor a;
    a.bufferView = bufferView;
    a.componentType = component;
    a.type = type;
    a.count = count;
    m.accessors.push_back(a);
    return int(m.accessors.size() - 1);
  };
  for (const auto& name : materials_) {
    tinygltf::Material mat;
    mat.name = name;
    m.materials.push_back(mat);
  }
  for (const auto& [part, material] : meshes_) {
    tinygltf::Primitive prim;
    const size_t n = part.positions.size();
    const int pos = accessor(view(part.positions.data(), n * 12, TINYGLTF_TARGET_ARRAY_BUFFER),
                             TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n);
    glm::vec3 lo = part.positions[0], hi = lo;
    for (const auto& p : part.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    m.accessors[size_t(pos)].minValues = {lo.x, lo.y, lo.z};
    m.accessors[size_t(pos)].maxValues = {hi.x, hi.y, hi.z};
    prim.attributes["POSITION"] = pos;
    prim.attributes["NORMAL"] = accessor(view(part.normals.data(), n * 12, TINYGLTF_TARGET_ARRAY_BUFFER),
                                         TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n);
    prim.attributes["TEXCOORD_0"] = accessor(view(part.uvs.data(), n * 8, TINYGLTF_TARGET_ARRAY_BUFFER),
                                             TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, n);
    prim.indices = accessor(view(part.indices.data(), part.indices.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                            TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, part.indices.size());
    prim.material = material;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    tinygltf::Mesh mesh;
    mesh.primitives.push_back(prim);
    m.meshes.push_back(mesh);
  }
  for (const auto& l : lights_) {
    tinygltf::Light light;
    light.name = l.name;
    light.type = "point";
    light.color = {l.color[0], l.color[1], l.color[2]};
    light.intensity = l.intensity;
    m.lights.push_back(light);
  }
  for (size_t i = 0; i < nodes_.size(); ++i) {
    const auto& r = nodes_[i];
    tinygltf::Node node;
    node.name = r.name;
    node.mesh = r.mesh;
    node.children = r.children;
    if (r.translation != std::array<double, 3>{}) node.translation = {r.translation[0], r.translation[1], r.translation[2]};
    if (r.rotation != std::array<double, 4>{0, 0, 0, 1})
      node.rotation = {r.rotation[0], r.rotation[1], r.rotation[2], r.rotation[3]};
    if (r.light >= 0) {
      tinygltf::Value::Object ext;
      ext["light"] = tinygltf::Value(r.light);
      node.extensions["KHR_lights_punctual"] = tinygltf::Value(ext);
    }
    m.nodes.push_back(node);
  }
  tinygltf::Scene scene;
  scene.name = "bathroom";
  scene.nodes = roots_;
  m.scenes.push_back(scene);
  m.defaultScene = 0;

  tinygltf::TinyGLTF writer;
  std::ostringstream out;
  if (!writer.WriteGltfSceneToStream(&m, out, false, true)) return {};
  return out.str();
}

}  // namespace glint::scenegen
