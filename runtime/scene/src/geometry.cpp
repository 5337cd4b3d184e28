// The .glb of a scene: node hierarchy → instances with world transforms,
// KHR_lights_punctual point lights → scene lights, once per placement.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/vector_relational.hpp>

#include "glint/runtime/gltf.hpp"
#include "parts.hpp"

namespace glint::scene::detail {
namespace {

bool finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x) || std::abs(x) > 1e30) return false;
  return true;
}

bool finite(const glm::dmat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r]) || std::abs(m[c][r]) > 1e30) return false;
  return true;
}

template <class V>
bool finite_vectors(const std::vector<V>& v, size_t& bad) {
  for (size_t i = 0; i < v.size(); ++i)
    for (int k = 0; k < V::length(); ++k)
      if (!std::isfinite(v[i][k])) return bad = i, false;
  return true;
}

}  // namespace

bool node_local(const vk::GlbNode& node, glm::dmat4& out, std::string& property, std::string& problem) {
  auto check = [&](const std::vector<double>& v, const char* name, size_t size) {
    if (v.empty()) return true;
    property = name;
    if (v.size() != size) return problem = fmt::format("expected {} numbers, found {}", size, v.size()), false;
    if (!finite(v)) return problem = "not finite (NaN, Inf or beyond 1e30)", false;
    return true;
  };
  if (!check(node.matrix, "matrix", 16) || !check(node.translation, "translation", 3) ||
      !check(node.rotation, "rotation", 4) || !check(node.scale, "scale", 3))
    return false;
  if (!node.matrix.empty()) {
    out = glm::make_mat4(node.matrix.data());  // glTF and glm are both column-major
    return true;
  }
  glm::dmat4 t(1.0), r(1.0), s(1.0);
  if (!node.translation.empty()) t = glm::translate(glm::dmat4(1.0), glm::make_vec3(node.translation.data()));
  if (!node.rotation.empty()) {
    const auto& q = node.rotation;  // x y z w
    glm::dquat quat(q[3], q[0], q[1], q[2]);
    const double len = glm::length(quat);
    if (!(len > 1e-12)) return property = "rotation", problem = "zero-length quaternion", false;
    r = glm::mat4_cast(quat / len);  // exporters round; glTF asks for unit quaternions
  }
  if (!node.scale.empty()) s = glm::scale(glm::dmat4(1.0), glm::make_vec3(node.scale.data()));
  out = t * r * s;
  return true;
}

bool read_model(const std::filesystem::path& file, const std::string& label, const Errors& errors,
                const std::filesystem::path& asset_root, GltfFile& out) {
  std::string error;
  if (!vk::read_gltf(file, out.model, error, vk::GltfReadOptions{asset_root})) {
    // read_gltf's messages start with the path; restate them in our format.
    const std::string prefix = file.string() + ": ";
    if (error.rfind(prefix, 0) == 0) error = error.substr(prefix.size());
    errors.add(label, "", error);
    return false;
  }
  out.meshes.clear();
  out.sources.clear();
  for (size_t i = 0; i < out.model.materials.size(); ++i) {
    auto source = std::make_shared<GltfSource>();
    source->file = out.key.empty() ? label : out.key;
    source->index = int(i);
    source->data = out.model.materials[i];
    out.sources.push_back(std::move(source));
  }
  for (const auto& prims : out.model.meshes) {
    auto& shared = out.meshes.emplace_back();
    for (const auto& prim : prims) shared.push_back(std::make_shared<const vk::Mesh>(prim.mesh));
  }
  return true;
}

bool walk_nodes(const GltfFile& file, const Errors& errors, const Placement& at, std::vector<Instance>& instances,
                std::vector<Light>& lights) {
  const vk::GlbModel& model = file.model;
  const std::string& label = file.label;
  const size_t before = errors.count();
  // Roots: the default scene's, else every node that is nobody's child.
  std::vector<int> roots = model.roots;
  if (roots.empty()) {
    std::vector<bool> child(model.nodes.size(), false);
    for (const auto& n : model.nodes)
      for (int c : n.children)
        if (c >= 0 && size_t(c) < child.size()) child[size_t(c)] = true;
    for (size_t i = 0; i < model.nodes.size(); ++i)
      if (!child[i]) roots.push_back(int(i));
  }
  std::vector<bool> seen(model.nodes.size(), false);
  std::set<std::string> names;
  // Depth first; an explicit stack so a deep (or hostile) hierarchy cannot
  // overflow the call stack.
  struct Item {
    int node;
    glm::dmat4 parent;
    std::string field;  // how this node was reached
  };
  std::vector<Item> stack;
  for (size_t i = roots.size(); i-- > 0;) stack.push_back({roots[i], at.world, index_path("scenes[0].nodes", i)});
  while (!stack.empty()) {
    const Item item = stack.back();
    stack.pop_back();
    if (item.node < 0 || size_t(item.node) >= model.nodes.size()) {
      errors.add(label, item.field, fmt::format("node index {} out of range", item.node));
      continue;
    }
    const auto& node = model.nodes[size_t(item.node)];
    const std::string field = index_path("nodes", size_t(item.node));
    if (seen[size_t(item.node)]) {
      errors.add(label, field, "reached twice (a cycle, or a node with two parents)");
      continue;
    }
    seen[size_t(item.node)] = true;
    glm::dmat4 local(1.0);
    std::string property, problem;
    if (!node_local(node, local, property, problem)) {
      errors.add(label, key_path(field, property), problem);
      continue;
    }
    const glm::dmat4 world = item.parent * local;
    if (!finite(world)) {
      errors.add(label, field, "the composed world transform is not finite");
      continue;
    }
    for (size_t i = node.children.size(); i-- > 0;)
      stack.push_back({node.children[i], world, index_path(key_path(field, "children"), i)});

    const std::string node_name = node.name.empty() ? field : node.name;
    const std::string name = at.name.empty() ? node_name : at.name + "/" + node_name;
    if (node.mesh >= 0) {
      if (size_t(node.mesh) >= model.meshes.size()) {
        errors.add(label, key_path(field, "mesh"), fmt::format("mesh index {} out of range", node.mesh));
        continue;
      }
      if (!names.insert(name).second) {
        errors.add(label, key_path(field, "name"), fmt::format("duplicate node name \"{}\"", name));
        continue;
      }
      const auto& prims = model.meshes[size_t(node.mesh)];
      for (size_t k = 0; k < prims.size(); ++k) {
        const int gltf_k = model.primitive_index[size_t(node.mesh)][k];
        const std::string pfield = index_path(key_path(index_path("meshes", size_t(node.mesh)), "primitives"), size_t(gltf_k));
        const auto& prim = prims[k];
        size_t bad = 0;
        if (!finite_vectors(prim.mesh.positions, bad) || !finite_vectors(prim.mesh.normals, bad) ||
            !finite_vectors(prim.mesh.uvs, bad)) {
          errors.add(label, key_path(pfield, "attributes"), fmt::format("vertex {} is not finite", bad));
          continue;
        }
        Instance inst;
        inst.name = prims.size() > 1 ? fmt::format("{}#{}", name, gltf_k) : name;
        inst.placement = at.name;
        inst.mesh = file.meshes[size_t(node.mesh)][k];
        inst.world = world;
        if (prim.material < 0) {
          errors.add(label, key_path(pfield, "material"),
                     fmt::format("node \"{}\" has a primitive without a material; give it a named glTF material", name));
          continue;
        }
        if (size_t(prim.material) >= model.materials.size()) {
          errors.add(label, key_path(pfield, "material"), fmt::format("material index {} out of range", prim.material));
          continue;
        }
        inst.gltf_material = model.materials[size_t(prim.material)].name;
        inst.gltf = file.sources[size_t(prim.material)];
        if (inst.gltf_material.empty()) {
          errors.add(label, key_path(index_path("materials", size_t(prim.material)), "name"),
                     fmt::format("unnamed glTF material (used by node \"{}\"); scenes bind materials by name", name));
          continue;
        }
        instances.push_back(std::move(inst));
      }
    }
    if (node.light >= 0) {
      const std::string lfield = index_path("extensions.KHR_lights_punctual.lights", size_t(node.light));
      if (size_t(node.light) >= model.lights.size()) {
        errors.add(label, key_path(key_path(key_path(field, "extensions"), "KHR_lights_punctual"), "light"),
                   fmt::format("light index {} out of range", node.light));
        continue;
      }
      const auto& gl = model.lights[size_t(node.light)];
      if (gl.type != "point") {
        errors.add(label, key_path(lfield, "type"),
                   fmt::format("\"{}\" lights are not supported; glint scenes have point lights only", gl.type));
        continue;
      }
      const std::vector<double> values = {gl.color.x, gl.color.y, gl.color.z, gl.intensity};
      if (!finite(values) || gl.intensity < 0 || glm::any(glm::lessThan(gl.color, glm::dvec3(0.0)))) {
        errors.add(label, lfield, "colour and intensity must be finite and non-negative");
        continue;
      }
      Light light;
      light.name = gl.name.empty() ? name : at.name.empty() ? gl.name : at.name + "/" + gl.name;
      light.position = glm::dvec3(world * glm::dvec4(0.0, 0.0, 0.0, 1.0));
      // docs/scene.md: glint's lights have no falloff, so the intensity (cd)
      // is read as a plain factor on the colour for both terms.
      light.diffuse = light.specular = gl.color * gl.intensity;
      // KHR_lights_punctual: range undefined (tinygltf reads 0) is infinite;
      // a range is in the node's units, so it scales with the placement's
      // units and the node's transform (the largest axis scale).
      const double scale = std::max({glm::length(glm::dvec3(world[0])), glm::length(glm::dvec3(world[1])),
                                     glm::length(glm::dvec3(world[2]))});
      if (gl.range > 0.0) light.range = gl.range * scale;
      lights.push_back(std::move(light));
    }
  }
  return errors.count() == before;
}

}  // namespace glint::scene::detail
