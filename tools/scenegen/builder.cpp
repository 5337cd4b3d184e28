#include "builder.hpp"

#include <cmath>
#include <cstring>
#include <sstream>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

namespace glint::scenegen {
namespace {
constexpr float kPi = 3.14159265358979f;

// Appends bufferViews (each 4-byte aligned) and accessors to a model's buffer 0.
class Buffers {
 public:
  explicit Buffers(tinygltf::Model& m) : m_(m) {}
  int view(const void* bytes, size_t size, int target) {
    auto& data = m_.buffers[0].data;
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = data.size();
    v.byteLength = size;
    v.target = target;
    const auto* p = static_cast<const unsigned char*>(bytes);
    data.insert(data.end(), p, p + size);
    while (data.size() % 4) data.push_back(0);
    m_.bufferViews.push_back(v);
    return int(m_.bufferViews.size() - 1);
  }
  int accessor(int bufferView, int component, int type, size_t count) {
    tinygltf::Accessor a;
    a.bufferView = bufferView;
    a.componentType = component;
    a.type = type;
    a.count = count;
    m_.accessors.push_back(a);
    return int(m_.accessors.size() - 1);
  }

 private:
  tinygltf::Model& m_;
};

// One triangle-list primitive: positions (times `unit_scale`, with their
// min and max), normals, UVs and 32-bit indices.
tinygltf::Mesh mesh(Buffers& b, tinygltf::Model& m, const Part& part, int material, float unit_scale) {
  tinygltf::Primitive prim;
  const size_t n = part.positions.size();
  std::vector<glm::vec3> positions(part.positions);
  for (auto& p : positions) p *= unit_scale;
  const int pos = b.accessor(b.view(positions.data(), n * 12, TINYGLTF_TARGET_ARRAY_BUFFER),
                             TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n);
  glm::vec3 lo = positions[0], hi = lo;
  for (const auto& p : positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  m.accessors[size_t(pos)].minValues = {lo.x, lo.y, lo.z};
  m.accessors[size_t(pos)].maxValues = {hi.x, hi.y, hi.z};
  prim.attributes["POSITION"] = pos;
  prim.attributes["NORMAL"] = b.accessor(b.view(part.normals.data(), n * 12, TINYGLTF_TARGET_ARRAY_BUFFER),
                                         TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n);
  prim.attributes["TEXCOORD_0"] = b.accessor(b.view(part.uvs.data(), n * 8, TINYGLTF_TARGET_ARRAY_BUFFER),
                                             TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, n);
  prim.indices = b.accessor(b.view(part.indices.data(), part.indices.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                            TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, part.indices.size());
  prim.material = material;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh mesh;
  mesh.primitives.push_back(prim);
  return mesh;
}

tinygltf::Material gltf_material(const std::string& name, const Pbr& pbr) {
  tinygltf::Material mat;
  mat.name = name;
  auto& mr = mat.pbrMetallicRoughness;
  if (pbr.base_color) mr.baseColorFactor.assign(pbr.base_color->begin(), pbr.base_color->end());
  if (pbr.metallic) mr.metallicFactor = *pbr.metallic;
  if (pbr.roughness) mr.roughnessFactor = *pbr.roughness;
  if (pbr.base_color_texture >= 0) mr.baseColorTexture.index = pbr.base_color_texture;
  if (pbr.emissive) mat.emissiveFactor.assign(pbr.emissive->begin(), pbr.emissive->end());
  return mat;
}
}  // namespace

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

void Part::box_outside(glm::vec3 lo, glm::vec3 hi) { six_faces(lo, hi, false); }
void Part::panel(glm::vec3 lo, glm::vec3 hi) { six_faces(lo, hi, true); }

void Part::six_faces(glm::vec3 lo, glm::vec3 hi, bool unit_uvs) {
  const Uv zy = unit_uvs ? Uv::unit : Uv::zy, xz = unit_uvs ? Uv::unit : Uv::xz, xy = unit_uvs ? Uv::unit : Uv::xy;
  quad({hi.x, lo.y, lo.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {hi.x, hi.y, lo.z}, {1, 0, 0}, 1, zy);
  quad({lo.x, lo.y, lo.z}, {lo.x, lo.y, hi.z}, {lo.x, hi.y, hi.z}, {lo.x, hi.y, lo.z}, {-1, 0, 0}, 1, zy);
  quad({lo.x, hi.y, lo.z}, {hi.x, hi.y, lo.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}, {0, 1, 0}, 1, xz);
  quad({lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, lo.y, hi.z}, {lo.x, lo.y, hi.z}, {0, -1, 0}, 1, xz);
  quad({lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}, {0, 0, 1}, 1, xy);
  quad({lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {lo.x, hi.y, lo.z}, {0, 0, -1}, 1, xy);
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


Builder::Builder(std::string scene, float unit_scale) : scene_(std::move(scene)), unit_scale_(unit_scale) {}

int Builder::material(const std::string& name, const Pbr& pbr) {
  materials_.push_back({name, pbr});
  return int(materials_.size() - 1);
}

int Builder::png_texture(const std::string& name, std::string png) {
  textures_.push_back({name, std::move(png)});
  return int(textures_.size() - 1);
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
  if (parent < 0)
    roots_.push_back(index);
  else
    nodes_[size_t(parent)].children.push_back(index);
  return index;
}

void Builder::point_light(const std::string& name, std::array<double, 3> color, double intensity,
                          std::array<double, 3> position) {
  lights_.push_back({name, color, intensity});
  nodes_.push_back({name, -1, int(lights_.size() - 1), {}, position, {0, 0, 0, 1}});
  roots_.push_back(int(nodes_.size() - 1));
}

// Materials, then the meshes' data in buffer 0, then the embedded images
// after them (one shared sampler), so a builder without textures writes
// exactly what it did before textures existed.
void Builder::fill(tinygltf::Model& m) const {
  m.asset.version = "2.0";
  m.asset.generator = "glint-scenegen";
  m.buffers.emplace_back();
  Buffers buffers(m);
  for (const auto& r : materials_) m.materials.push_back(gltf_material(r.name, r.pbr));
  for (const auto& [part, material] : meshes_) m.meshes.push_back(mesh(buffers, m, part, material, unit_scale_));
  fill_textures(m);
  for (const auto& l : lights_) {
    tinygltf::Light light;
    light.name = l.name;
    light.type = "point";
    light.color = {l.color[0], l.color[1], l.color[2]};
    light.intensity = l.intensity;
    m.lights.push_back(light);
  }
  fill_nodes(m);
  tinygltf::Scene scene;
  scene.name = scene_;
  scene.nodes = roots_;
  m.scenes.push_back(scene);
  m.defaultScene = 0;
}

void Builder::fill_textures(tinygltf::Model& m) const {
  Buffers buffers(m);
  if (!textures_.empty()) {
    tinygltf::Sampler s;
    s.wrapS = s.wrapT = TINYGLTF_TEXTURE_WRAP_REPEAT;
    s.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
    s.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR;
    m.samplers.push_back(s);
  }
  for (const auto& t : textures_) {
    tinygltf::Image image;
    image.name = t.name;
    image.mimeType = "image/png";
    image.bufferView = buffers.view(t.png.data(), t.png.size(), 0);
    m.images.push_back(image);
    tinygltf::Texture texture;
    texture.name = t.name;
    texture.sampler = 0;
    texture.source = int(m.images.size() - 1);
    m.textures.push_back(texture);
  }
}

void Builder::fill_nodes(tinygltf::Model& m) const {
  for (const auto& r : nodes_) {
    tinygltf::Node node;
    node.name = r.name;
    node.mesh = r.mesh;
    node.children = r.children;
    if (r.translation != std::array<double, 3>{})
      for (double t : r.translation) node.translation.push_back(t * unit_scale_);
    if (r.rotation != std::array<double, 4>{0, 0, 0, 1})
      node.rotation = {r.rotation[0], r.rotation[1], r.rotation[2], r.rotation[3]};
    if (r.light >= 0) {
      tinygltf::Value::Object ext;
      ext["light"] = tinygltf::Value(r.light);
      node.extensions["KHR_lights_punctual"] = tinygltf::Value(ext);
    }
    m.nodes.push_back(node);
  }
}

std::string Builder::write_glb() const {
  tinygltf::Model m;
  fill(m);
  tinygltf::TinyGLTF writer;
  std::ostringstream out;
  if (!writer.WriteGltfSceneToStream(&m, out, false, true)) return {};
  return out.str();
}

// tinygltf writes a stream's buffers as data: URIs, so the buffer's bytes
// are taken out first and its entry replaced by the external URI after.
Builder::Gltf Builder::write_gltf(const std::string& bin_uri) const {
  tinygltf::Model m;
  fill(m);
  Gltf out;
  out.bin.assign(m.buffers[0].data.begin(), m.buffers[0].data.end());
  m.buffers[0].data.clear();
  tinygltf::TinyGLTF writer;
  std::ostringstream text;
  if (!writer.WriteGltfSceneToStream(&m, text, true, false)) return {};
  nlohmann::json j = nlohmann::json::parse(text.str(), nullptr, false);
  if (j.is_discarded() || !j.contains("buffers") || j["buffers"].size() != 1) return {};
  j["buffers"][0] = {{"byteLength", out.bin.size()}, {"uri", bin_uri}};
  out.json = j.dump(2) + "\n";
  return out;
}

}  // namespace glint::scenegen
