#include <glm/geometric.hpp>
#include <fmt/format.h>
#include <tiny_gltf.h>

#include "glint/compiler/loader.hpp"
#include "glint/runtime/image_io.hpp"

namespace glint::vk {
namespace {

// Reads accessor `index` as `n` floats per element.
bool read_floats(const tinygltf::Model& m, int index, int n, std::vector<float>& out) {
  if (index < 0 || size_t(index) >= m.accessors.size()) return false;
  const auto& acc = m.accessors[size_t(index)];
  if (acc.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || acc.bufferView < 0) return false;
  const auto& view = m.bufferViews[size_t(acc.bufferView)];
  const auto& buf = m.buffers[size_t(view.buffer)];
  const size_t stride = view.byteStride ? view.byteStride : size_t(n) * 4;
  const size_t start = view.byteOffset + acc.byteOffset;
  if (start + (acc.count ? (acc.count - 1) * stride + size_t(n) * 4 : 0) > buf.data.size()) return false;
  out.resize(acc.count * size_t(n));
  for (size_t i = 0; i < acc.count; ++i) std::memcpy(&out[i * size_t(n)], &buf.data[start + i * stride], size_t(n) * 4);
  return true;
}

bool read_indices(const tinygltf::Model& m, int index, std::vector<uint32_t>& out) {
  const auto& acc = m.accessors[size_t(index)];
  if (acc.bufferView < 0) return false;
  const auto& view = m.bufferViews[size_t(acc.bufferView)];
  const auto& buf = m.buffers[size_t(view.buffer)];
  const int size = acc.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT ? 4
                   : acc.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2
                   : acc.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ? 1 : 0;
  if (!size) return false;
  const size_t stride = view.byteStride ? view.byteStride : size_t(size);
  const size_t start = view.byteOffset + acc.byteOffset;
  if (acc.count && start + (acc.count - 1) * stride + size_t(size) > buf.data.size()) return false;
  out.resize(acc.count);
  for (size_t i = 0; i < acc.count; ++i) {
    uint32_t v = 0;
    std::memcpy(&v, &buf.data[start + i * stride], size_t(size));
    out[i] = v;
  }
  return true;
}

}  // namespace

bool load_glb(const std::filesystem::path& path, Mesh& out, std::string& error) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string warn;
  // Name required extensions glint cannot decode before tinygltf reports a
  // less helpful accessor error (all @pmndrs/assets models use Draco).
  if (auto bytes = read_file_bytes(path); bytes && bytes->size() >= 20 && bytes->compare(0, 4, "glTF") == 0) {
    uint32_t json_len = 0;
    std::memcpy(&json_len, bytes->data() + 12, 4);
    auto j = nlohmann::json::parse(bytes->substr(20, json_len), nullptr, false);
    if (j.is_object() && j.contains("extensionsRequired") && j["extensionsRequired"].is_array())
      for (const auto& ext : j["extensionsRequired"])
        if (ext.is_string() && ext != "KHR_materials_emissive_strength" && ext != "KHR_texture_transform") {
          error = fmt::format("{}: requires the glTF extension {}, which glint cannot decode yet", path.string(),
                              ext.get<std::string>());
          return false;
        }
  }
  if (!loader.LoadBinaryFromFile(&model, &error, &warn, path.string())) {
    error = fmt::format("{}: not a readable glTF binary: {}", path.string(), error);
    return false;
  }
  out = Mesh{};
  for (const auto& mesh : model.meshes)
    for (const auto& prim : mesh.primitives) {
      if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) continue;
      auto pos = prim.attributes.find("POSITION");
      if (pos == prim.attributes.end()) continue;
      std::vector<float> p, n, uv;
      if (!read_floats(model, pos->second, 3, p)) {
        error = fmt::format("{}: malformed POSITION accessor", path.string());
        return false;
      }
      const size_t count = p.size() / 3;
      auto nit = prim.attributes.find("NORMAL");
      if (nit != prim.attributes.end() && !read_floats(model, nit->second, 3, n)) n.clear();
      auto uit = prim.attributes.find("TEXCOORD_0");
      if (uit != prim.attributes.end() && !read_floats(model, uit->second, 2, uv)) uv.clear();
      std::vector<uint32_t> idx;
      if (prim.indices >= 0) {
        if (!read_indices(model, prim.indices, idx)) {
          error = fmt::format("{}: malformed index accessor", path.string());
          return false;
        }
      } else {
        for (uint32_t i = 0; i < count; ++i) idx.push_back(i);
      }
      const uint32_t base = uint32_t(out.positions.size());
      for (size_t i = 0; i < count; ++i) {
        out.positions.push_back({p[i * 3], p[i * 3 + 1], p[i * 3 + 2]});
        out.normals.push_back(n.size() == count * 3 ? glm::vec3(n[i * 3], n[i * 3 + 1], n[i * 3 + 2]) : glm::vec3(0.0f));
        out.uvs.push_back(uv.size() == count * 2 ? glm::vec2(uv[i * 2], uv[i * 2 + 1]) : glm::vec2(0.0f));
      }
      for (uint32_t i : idx) {
        if (i >= count) {
          error = fmt::format("{}: index {} out of range", path.string(), i);
          return false;
        }
        out.indices.push_back(base + i);
      }
      if (n.size() != count * 3)  // no normals: accumulate face normals
        for (size_t t = 0; t + 2 < idx.size(); t += 3) {
          glm::vec3 a = out.positions[base + idx[t]], b = out.positions[base + idx[t + 1]], c = out.positions[base + idx[t + 2]];
          glm::vec3 fn = glm::cross(b - a, c - a);
          for (int k = 0; k < 3; ++k) out.normals[base + idx[t + size_t(k)]] += fn;
        }
    }
  if (out.indices.empty()) {
    error = fmt::format("{}: no triangle mesh found", path.string());
    return false;
  }
  return true;
}

}  // namespace glint::vk
