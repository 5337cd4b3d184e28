#include <draco/compression/decode.h>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>
#include <fmt/format.h>
#include <tiny_gltf.h>

#include "glint/compiler/loader.hpp"
#include "glint/runtime/image_io.hpp"

namespace glint::vk {
namespace {

// Adds each triangle's (area-weighted) face normal to its vertices, for the
// triangles from `first_index` on: meshes that carry no normals.
void accumulate_face_normals(Mesh& m, size_t first_index) {
  for (size_t t = first_index; t + 2 < m.indices.size(); t += 3) {
    const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
    const glm::vec3 fn = glm::cross(b - a, c - a);
    for (int k = 0; k < 3; ++k) m.normals[m.indices[t + size_t(k)]] += fn;
  }
}

// Reads accessor `index` as `n` floats per element.
bool read_floats(const tinygltf::Model& m, int index, int n, std::vector<float>& out) {
  if (index < 0 || size_t(index) >= m.accessors.size()) return false;
  const auto& acc = m.accessors[size_t(index)];
  const int want_type = n == 2 ? TINYGLTF_TYPE_VEC2 : TINYGLTF_TYPE_VEC3;
  if (acc.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || acc.type != want_type || acc.bufferView < 0 ||
      size_t(acc.bufferView) >= m.bufferViews.size())
    return false;
  const auto& view = m.bufferViews[size_t(acc.bufferView)];
  if (view.buffer < 0 || size_t(view.buffer) >= m.buffers.size()) return false;
  const auto& buf = m.buffers[size_t(view.buffer)];
  const size_t stride = view.byteStride ? view.byteStride : size_t(n) * 4;
  const size_t start = view.byteOffset + acc.byteOffset;
  // Overflow-safe: the last element must end inside the buffer.
  if (start > buf.data.size() || stride < size_t(n) * 4) return false;
  if (acc.count && (acc.count - 1 > (buf.data.size() - start) / stride ||
                    (acc.count - 1) * stride + size_t(n) * 4 > buf.data.size() - start))
    return false;
  out.resize(acc.count * size_t(n));
  for (size_t i = 0; i < acc.count; ++i) std::memcpy(&out[i * size_t(n)], &buf.data[start + i * stride], size_t(n) * 4);
  return true;
}

bool read_indices(const tinygltf::Model& m, int index, std::vector<uint32_t>& out) {
  if (index < 0 || size_t(index) >= m.accessors.size()) return false;
  const auto& acc = m.accessors[size_t(index)];
  if (acc.bufferView < 0 || size_t(acc.bufferView) >= m.bufferViews.size()) return false;
  const auto& view = m.bufferViews[size_t(acc.bufferView)];
  if (view.buffer < 0 || size_t(view.buffer) >= m.buffers.size()) return false;
  const auto& buf = m.buffers[size_t(view.buffer)];
  const int size = acc.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT ? 4
                   : acc.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2
                   : acc.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ? 1 : 0;
  if (!size) return false;
  const size_t stride = view.byteStride ? view.byteStride : size_t(size);
  const size_t start = view.byteOffset + acc.byteOffset;
  if (start > buf.data.size() || stride < size_t(size)) return false;
  if (acc.count && (acc.count - 1 > (buf.data.size() - start) / stride ||
                    (acc.count - 1) * stride + size_t(size) > buf.data.size() - start))
    return false;
  out.resize(acc.count);
  for (size_t i = 0; i < acc.count; ++i) {
    uint32_t v = 0;
    std::memcpy(&v, &buf.data[start + i * stride], size_t(size));
    out[i] = v;
  }
  return true;
}

// glTF binary whose primitives carry KHR_draco_mesh_compression: decode each
// primitive's Draco buffer (node transforms are not applied).
bool load_draco_glb(const std::filesystem::path& path, const std::string& bytes, const nlohmann::json& j,
                    uint32_t json_len, Mesh& out, std::string& error) {
  const size_t bin_header = 20 + size_t(json_len);
  if (bytes.size() < bin_header + 8) {
    error = fmt::format("{}: no binary chunk", path.string());
    return false;
  }
  uint32_t bin_len = 0;
  std::memcpy(&bin_len, bytes.data() + bin_header, 4);
  const size_t bin_start = bin_header + 8;
  if (bin_start + bin_len > bytes.size()) {
    error = fmt::format("{}: truncated binary chunk", path.string());
    return false;
  }
  out = Mesh{};
  try {
    for (const auto& mesh : j.at("meshes"))
      for (const auto& prim : mesh.at("primitives")) {
        if (!prim.contains("extensions") || !prim["extensions"].contains("KHR_draco_mesh_compression")) continue;
        const auto& ext = prim["extensions"]["KHR_draco_mesh_compression"];
        const auto& view = j.at("bufferViews").at(ext.at("bufferView").get<size_t>());
        const size_t off = view.value("byteOffset", size_t(0)), len = view.at("byteLength").get<size_t>();
        if (off + len > bin_len) {
          error = fmt::format("{}: Draco buffer view out of range", path.string());
          return false;
        }
        draco::DecoderBuffer buffer;
        buffer.Init(bytes.data() + bin_start + off, len);
        draco::Decoder decoder;
        auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
        if (!decoded.ok()) {
          error = fmt::format("{}: Draco decoding failed: {}", path.string(), decoded.status().error_msg_string());
          return false;
        }
        const std::unique_ptr<draco::Mesh> dm = std::move(decoded).value();
        const auto& attrs = ext.at("attributes");
        auto attribute = [&](const char* name) -> const draco::PointAttribute* {
          return attrs.contains(name) ? dm->GetAttributeByUniqueId(attrs[name].get<uint32_t>()) : nullptr;
        };
        const draco::PointAttribute* pos = attribute("POSITION");
        const draco::PointAttribute* nrm = attribute("NORMAL");
        const draco::PointAttribute* uv = attribute("TEXCOORD_0");
        if (!pos) {
          error = fmt::format("{}: Draco primitive without POSITION", path.string());
          return false;
        }
        const uint32_t base = uint32_t(out.positions.size());
        const size_t first_index = out.indices.size();
        for (uint32_t i = 0; i < dm->num_points(); ++i) {
          const draco::PointIndex pi(i);
          float p[3] = {0, 0, 0}, n[3] = {0, 0, 0}, t[2] = {0, 0};
          pos->ConvertValue<float, 3>(pos->mapped_index(pi), p);
          if (nrm) nrm->ConvertValue<float, 3>(nrm->mapped_index(pi), n);
          if (uv) uv->ConvertValue<float, 2>(uv->mapped_index(pi), t);
          out.positions.push_back({p[0], p[1], p[2]});
          out.normals.push_back({n[0], n[1], n[2]});
          out.uvs.push_back({t[0], t[1]});
        }
        for (draco::FaceIndex f(0); f < dm->num_faces(); ++f) {
          const auto& face = dm->face(f);
          for (int k = 0; k < 3; ++k) out.indices.push_back(base + face[k].value());
        }
        if (!nrm) accumulate_face_normals(out, first_index);
      }
  } catch (const nlohmann::json::exception& e) {
    error = fmt::format("{}: malformed glTF JSON: {}", path.string(), e.what());
    return false;
  }
  if (out.indices.empty()) {
    error = fmt::format("{}: no triangle mesh found", path.string());
    return false;
  }
  return true;
}

}  // namespace

bool load_glb(const std::filesystem::path& path, Mesh& out, std::string& error) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string warn;
  // Draco-compressed files (every @pmndrs/assets model) go through libdraco;
  // tinygltf cannot read their accessors.
  if (auto bytes = read_file_bytes(path); bytes && bytes->size() >= 20 && bytes->compare(0, 4, "glTF") == 0) {
    uint32_t json_len = 0;
    std::memcpy(&json_len, bytes->data() + 12, 4);
    auto j = nlohmann::json::parse(bytes->substr(20, std::min<size_t>(json_len, bytes->size() - 20)), nullptr, false);
    if (j.is_object() && j.contains("extensionsRequired") && j["extensionsRequired"].is_array()) {
      bool draco = false;
      for (const auto& ext : j["extensionsRequired"]) {
        if (ext == "KHR_draco_mesh_compression") {
          draco = true;
        } else if (ext.is_string() && ext != "KHR_materials_emissive_strength" && ext != "KHR_texture_transform") {
          error = fmt::format("{}: requires the glTF extension {}, which glint cannot decode", path.string(),
                              ext.get<std::string>());
          return false;
        }
      }
      if (draco) return load_draco_glb(path, *bytes, j, json_len, out, error);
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
      const size_t first_index = out.indices.size();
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
      if (n.size() != count * 3) accumulate_face_normals(out, first_index);
    }
  if (out.indices.empty()) {
    error = fmt::format("{}: no triangle mesh found", path.string());
    return false;
  }
  return true;
}

}  // namespace glint::vk
