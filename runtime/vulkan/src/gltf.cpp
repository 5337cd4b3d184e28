#include <cctype>

#include <draco/compression/decode.h>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>
#include <fmt/format.h>
#include <tiny_gltf.h>

#include "glint/base/files.hpp"
#include "glint/runtime/gltf.hpp"
#include "gltf_parts.hpp"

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

// The binary chunk of a .glb: where it starts and how long it is.
bool bin_chunk(const std::filesystem::path& path, const std::string& bytes, uint32_t json_len, size_t& start,
               size_t& length, std::string& error) {
  const size_t bin_header = 20 + size_t(json_len);
  if (bytes.size() < bin_header + 8) {
    error = fmt::format("{}: no binary chunk", path.string());
    return false;
  }
  uint32_t bin_len = 0;
  std::memcpy(&bin_len, bytes.data() + bin_header, 4);
  start = bin_header + 8;
  length = bin_len;
  if (start + length > bytes.size()) {
    error = fmt::format("{}: truncated binary chunk", path.string());
    return false;
  }
  return true;
}

// One KHR_draco_mesh_compression primitive, decoded by libdraco.
bool decode_draco_primitive(const std::filesystem::path& path, const std::string& bytes, size_t bin_start,
                            size_t bin_len, const nlohmann::json& j, const nlohmann::json& ext, Mesh& out,
                            std::string& error) {
  const auto& view = j.at("bufferViews").at(ext.at("bufferView").get<size_t>());
  const size_t off = view.value("byteOffset", size_t(0)), len = view.at("byteLength").get<size_t>();
  if (off > bin_len || len > bin_len - off) {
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
  out = Mesh{};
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
    for (int k = 0; k < 3; ++k) out.indices.push_back(face[k].value());
  }
  if (!nrm) accumulate_face_normals(out, 0);
  return true;
}

std::vector<double> json_numbers(const nlohmann::json& node, const char* key) {
  std::vector<double> v;
  if (node.contains(key))
    for (const auto& x : node.at(key)) v.push_back(x.get<double>());
  return v;
}

// glTF binary whose primitives carry KHR_draco_mesh_compression: tinygltf
// rejects their data-less accessors, so the JSON is read here and each
// primitive's Draco buffer is decoded.
bool read_draco_glb(const std::filesystem::path& path, const std::string& bytes, const nlohmann::json& j,
                    uint32_t json_len, GlbModel& out, std::string& error) {
  size_t bin_start = 0, bin_len = 0;
  if (!bin_chunk(path, bytes, json_len, bin_start, bin_len, error)) return false;
  out = GlbModel{};
  try {
    if (j.contains("meshes"))
      for (const auto& mesh : j.at("meshes")) {
        auto& prims = out.meshes.emplace_back();
        auto& index = out.primitive_index.emplace_back();
        int k = 0;
        for (const auto& prim : mesh.at("primitives")) {
          const int this_k = k++;
          if (!prim.contains("extensions") || !prim["extensions"].contains("KHR_draco_mesh_compression")) continue;
          if (prim.value("mode", 4) != 4) continue;
          GlbPrimitive p;
          if (!decode_draco_primitive(path, bytes, bin_start, bin_len, j, prim["extensions"]["KHR_draco_mesh_compression"],
                                      p.mesh, error))
            return false;
          p.material = prim.value("material", -1);
          prims.push_back(std::move(p));
          index.push_back(this_k);
        }
      }
    std::string why;
    if (!detail::read_materials(j, out.materials, why) ||
        !detail::read_chunk_images(j, std::string_view(bytes).substr(bin_start, bin_len), out.images, why)) {
      error = fmt::format("{}: {}", path.string(), why);
      return false;
    }
    if (j.contains("nodes"))
      for (const auto& n : j.at("nodes")) {
        GlbNode node;
        node.name = n.value("name", std::string());
        node.mesh = n.value("mesh", -1);
        if (n.contains("children"))
          for (const auto& c : n.at("children")) node.children.push_back(c.get<int>());
        node.matrix = json_numbers(n, "matrix");
        node.translation = json_numbers(n, "translation");
        node.rotation = json_numbers(n, "rotation");
        node.scale = json_numbers(n, "scale");
        if (n.contains("extensions") && n["extensions"].contains("KHR_lights_punctual"))
          node.light = n["extensions"]["KHR_lights_punctual"].value("light", -1);
        out.nodes.push_back(std::move(node));
      }
    if (j.contains("scenes") && !j.at("scenes").empty()) {
      const size_t s = j.value("scene", 0);
      for (const auto& r : j.at("scenes").at(s).value("nodes", nlohmann::json::array())) out.roots.push_back(r.get<int>());
    }
    if (j.contains("extensions") && j["extensions"].contains("KHR_lights_punctual"))
      for (const auto& l : j["extensions"]["KHR_lights_punctual"].value("lights", nlohmann::json::array())) {
        GlbLight light;
        light.name = l.value("name", std::string());
        light.type = l.value("type", std::string());
        if (l.contains("color")) {
          const auto c = json_numbers(l, "color");
          if (c.size() == 3) light.color = {c[0], c[1], c[2]};
        }
        light.intensity = l.value("intensity", 1.0);
        light.range = l.value("range", 0.0);
        out.lights.push_back(std::move(light));
      }
  } catch (const nlohmann::json::exception& e) {
    error = fmt::format("{}: malformed glTF JSON: {}", path.string(), e.what());
    return false;
  }
  return true;
}

enum class PrimitiveRead { ok, skipped, failed };

// One triangle primitive through tinygltf's accessors: the per-primitive
// reading shared by `load_glb` and the scene loader.
PrimitiveRead read_primitive(const std::filesystem::path& path, const tinygltf::Model& model,
                             const tinygltf::Primitive& prim, Mesh& out, std::string& error) {
  if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) return PrimitiveRead::skipped;
  auto pos = prim.attributes.find("POSITION");
  if (pos == prim.attributes.end()) return PrimitiveRead::skipped;
  std::vector<float> p, n, uv;
  if (!read_floats(model, pos->second, 3, p)) {
    error = fmt::format("{}: malformed POSITION accessor", path.string());
    return PrimitiveRead::failed;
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
      return PrimitiveRead::failed;
    }
  } else {
    for (uint32_t i = 0; i < count; ++i) idx.push_back(i);
  }
  out = Mesh{};
  for (size_t i = 0; i < count; ++i) {
    out.positions.push_back({p[i * 3], p[i * 3 + 1], p[i * 3 + 2]});
    out.normals.push_back(n.size() == count * 3 ? glm::vec3(n[i * 3], n[i * 3 + 1], n[i * 3 + 2]) : glm::vec3(0.0f));
    out.uvs.push_back(uv.size() == count * 2 ? glm::vec2(uv[i * 2], uv[i * 2 + 1]) : glm::vec2(0.0f));
  }
  for (uint32_t i : idx) {
    if (i >= count) {
      error = fmt::format("{}: index {} out of range", path.string(), i);
      return PrimitiveRead::failed;
    }
    out.indices.push_back(i);
  }
  if (n.size() != count * 3) accumulate_face_normals(out, 0);
  return PrimitiveRead::ok;
}

// tinygltf's file system, confined: a buffer or image URI resolves against
// the glTF file's folder (tinygltf joins it) and must name a regular file
// under the root; every file read is recorded for the input key. No `~`
// expansion, no other directory searched.
struct Confinement {
  std::filesystem::path root;
  std::vector<std::filesystem::path>* read = nullptr;
  std::string refused;  // the first refusal, for the message
};

bool inside(const std::filesystem::path& root, const std::filesystem::path& p) {
  const auto rel = p.lexically_relative(root);
  return !rel.empty() && rel.is_relative() && *rel.begin() != "..";
}

std::filesystem::path resolved(const std::string& file) {
  std::error_code ec;
  const auto canonical = std::filesystem::weakly_canonical(std::filesystem::absolute(file), ec);
  return ec ? std::filesystem::absolute(file).lexically_normal() : canonical;
}

bool confined_exists(const std::string& file, void* user) {
  auto& c = *static_cast<Confinement*>(user);
  const auto p = resolved(file);
  if (!inside(c.root, p)) {
    if (c.refused.empty()) c.refused = p.string() + " lies outside the asset root " + c.root.string();
    return false;
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec)) {
    if (c.refused.empty()) {
      const std::string kind = file_kind_problem(p);
      c.refused = p.string() + (kind.empty() ? " does not exist" : " " + kind);
    }
    return false;
  }
  return true;
}

std::string no_expansion(const std::string& file, void*) { return file; }

bool confined_read(std::vector<unsigned char>* out, std::string* err, const std::string& file, void* user) {
  auto& c = *static_cast<Confinement*>(user);
  if (!confined_exists(file, user)) return *err = c.refused, false;
  const FileBytes f = read_regular_file(resolved(file), kMaxGltfBytes);
  if (!f.bytes) return *err = file + " " + f.problem, false;
  out->assign(f.bytes->begin(), f.bytes->end());
  if (c.read) c.read->push_back(resolved(file));
  return true;
}

bool no_write(std::string*, const std::string&, const std::vector<unsigned char>&, void*) { return false; }

// Images are not decoded here: their bytes are kept as they are, for
// glint's image reader and its budgets.
bool keep_image_bytes(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                      const unsigned char* bytes, int size, void*) {
  image->image.assign(bytes, bytes + size);
  image->as_is = true;
  return true;
}

// The images tinygltf read (kept as their encoded bytes, keep_image_bytes).
void take_images(tinygltf::Model& model, GlbModel& out) {
  for (size_t i = 0; i < model.images.size(); ++i) {
    tinygltf::Image& im = model.images[i];
    GltfImage image;
    image.name = detail::image_label(im.name, i);
    image.mime_type = detail::image_mime(im.mimeType, im.uri);
    image.bytes.assign(im.image.begin(), im.image.end());
    out.images.push_back(std::move(image));
  }
}

// A .glb (`binary`) or .gltf through tinygltf, its file system confined.
bool read_tinygltf(const std::filesystem::path& path, const std::string& bytes, const nlohmann::json& j, bool binary,
                   const GltfReadOptions& o, GlbModel& out, std::string& error) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string warn;
  Confinement confinement{o.root.empty() ? resolved(path.string()).parent_path() : resolved(o.root.string()), nullptr,
                          {}};
  std::vector<std::filesystem::path> read;
  confinement.read = &read;
  loader.SetFsCallbacks({confined_exists, no_expansion, confined_read, no_write, &confinement});
  loader.SetImageLoader(keep_image_bytes, nullptr);
  const std::string base = resolved(path.string()).parent_path().string();
  const bool loaded =
      binary ? loader.LoadBinaryFromMemory(&model, &error, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                           unsigned(bytes.size()), base)
             : loader.LoadASCIIFromString(&model, &error, &warn, bytes.data(), unsigned(bytes.size()), base);
  if (!loaded) {
    error = fmt::format("{}: not a readable glTF {}: {}", path.string(), binary ? "binary" : "file",
                        confinement.refused.empty() ? error : confinement.refused);
    return false;
  }
  out = GlbModel{};
  std::string why;
  if (!detail::read_materials(j, out.materials, why)) return error = fmt::format("{}: {}", path.string(), why), false;
  take_images(model, out);
  for (const auto& mesh : model.meshes) {
    auto& prims = out.meshes.emplace_back();
    auto& index = out.primitive_index.emplace_back();
    for (size_t k = 0; k < mesh.primitives.size(); ++k) {
      GlbPrimitive p;
      const PrimitiveRead r = read_primitive(path, model, mesh.primitives[k], p.mesh, error);
      if (r == PrimitiveRead::failed) return false;
      if (r == PrimitiveRead::skipped) continue;
      p.material = mesh.primitives[k].material;
      prims.push_back(std::move(p));
      index.push_back(int(k));
    }
  }
  for (const auto& n : model.nodes) {
    GlbNode node;
    node.name = n.name;
    node.mesh = n.mesh;
    node.children = n.children;
    node.matrix = n.matrix;
    node.translation = n.translation;
    node.rotation = n.rotation;
    node.scale = n.scale;
    // tinygltf 2.7 keeps the node's light reference as a raw extension value.
    if (auto it = n.extensions.find("KHR_lights_punctual"); it != n.extensions.end() && it->second.IsObject() &&
                                                             it->second.Has("light") && it->second.Get("light").IsInt())
      node.light = it->second.Get("light").GetNumberAsInt();
    out.nodes.push_back(std::move(node));
  }
  if (!model.scenes.empty()) {
    const size_t s = model.defaultScene >= 0 && size_t(model.defaultScene) < model.scenes.size() ? size_t(model.defaultScene) : 0;
    out.roots = model.scenes[s].nodes;
  }
  for (const auto& l : model.lights) {
    GlbLight light;
    light.name = l.name;
    light.type = l.type;
    if (l.color.size() == 3) light.color = {l.color[0], l.color[1], l.color[2]};
    light.intensity = l.intensity;
    light.range = l.range;
    out.lights.push_back(std::move(light));
  }
  out.external_files = std::move(read);
  return true;
}

}  // namespace

namespace {

std::string percent_decoded(const std::string& uri) {
  std::string out;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
      out += char(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

// Every buffer and image URI, before any is read: an embedded one (data:)
// or a path relative to the glTF file that stays under the root. An
// absolute path or another scheme (file:, http:) is not followed.
bool external_uris_confined(const std::filesystem::path& path, const nlohmann::json& j,
                            const std::filesystem::path& root, std::string& error) {
  const std::filesystem::path base = resolved(path.string()).parent_path();
  for (const char* list : {"buffers", "images"}) {
    const auto items = j.find(list);
    if (items == j.end() || !items->is_array()) continue;
    for (size_t i = 0; i < items->size(); ++i) {
      const nlohmann::json& item = (*items)[i];
      if (!item.is_object() || !item.contains("uri") || !item["uri"].is_string()) continue;
      const std::string uri = item["uri"].get<std::string>();
      if (uri.rfind("data:", 0) == 0) continue;
      const size_t colon = uri.find(':'), slash = uri.find('/');
      const std::string where = fmt::format("{}[{}].uri '{}'", list, i, uri.substr(0, 200));
      if (!uri.empty() && (uri[0] == '/' || (colon != std::string::npos && (slash == std::string::npos || colon < slash))))
        return error = fmt::format("{}: {} is absolute; glint follows only paths relative to the glTF file",
                                   path.string(), where),
               false;
      const std::filesystem::path p = resolved((base / percent_decoded(uri)).string());
      if (!inside(root, p))
        return error = fmt::format("{}: {} resolves to {}, outside the asset root {}", path.string(), where, p.string(),
                                   root.string()),
               false;
    }
  }
  return true;
}

}  // namespace

int json_depth(std::string_view text, int limit) {
  int depth = 0, deepest = 0;
  bool in_string = false, escaped = false;
  for (char c : text) {
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') in_string = true;
    else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
      if (deepest > limit) return deepest;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return deepest;
}

namespace {

// Whether the file needs libdraco; false with `error` for an extension
// glint cannot decode.
bool required_extensions(const std::filesystem::path& path, const nlohmann::json& j, bool& draco, std::string& error) {
  draco = false;
  if (!j.contains("extensionsRequired") || !j["extensionsRequired"].is_array()) return true;
  for (const auto& ext : j["extensionsRequired"]) {
    if (ext == "KHR_draco_mesh_compression") {
      draco = true;
    } else if (ext.is_string() && ext != "KHR_materials_emissive_strength" && ext != "KHR_texture_transform") {
      error = fmt::format("{}: requires the glTF extension {}, which glint cannot decode", path.string(),
                          ext.get<std::string>());
      return false;
    }
  }
  return true;
}

}  // namespace

bool read_gltf(const std::filesystem::path& path, GlbModel& out, std::string& error, const GltfReadOptions& options) {
  const FileBytes file = read_regular_file(path, kMaxGltfBytes);
  if (!file.bytes) return error = fmt::format("{}: cannot read the glTF file: it {}", path.string(), file.problem), false;
  const std::string& bytes = *file.bytes;
  // A .glb starts with its magic; anything else is read as .gltf JSON text.
  const bool binary = bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0;
  uint32_t json_len = 0;
  std::string_view json_text = bytes;
  if (binary) {
    if (bytes.size() >= 20) std::memcpy(&json_len, bytes.data() + 12, 4);
    json_text = bytes.size() >= 20 ? std::string_view(bytes).substr(20, std::min<size_t>(json_len, bytes.size() - 20))
                                   : std::string_view();
  }
  // Before any parser: tinygltf's JSON reader recurses once per level.
  if (const int depth = json_depth(json_text, kMaxGltfJsonDepth); depth > kMaxGltfJsonDepth)
    return error = fmt::format("{}: its glTF JSON nests deeper than {} levels of arrays and objects", path.string(),
                               kMaxGltfJsonDepth),
           false;
  auto j = nlohmann::json::parse(json_text, nullptr, false);
  if (!j.is_object()) {
    if (!binary) return error = fmt::format("{}: neither a .glb nor glTF JSON", path.string()), false;
    j = nlohmann::json::object();  // tinygltf says what is wrong with the container
  }
  const std::filesystem::path root =
      options.root.empty() ? resolved(path.string()).parent_path() : resolved(options.root.string());
  if (!external_uris_confined(path, j, root, error)) return false;
  bool draco = false;
  if (!required_extensions(path, j, draco, error)) return false;
  // Draco-compressed files (every @pmndrs/assets model) go through libdraco;
  // tinygltf cannot read their accessors.
  if (draco && !binary)
    return error = fmt::format("{}: a Draco-compressed .gltf; glint reads Draco from .glb files only", path.string()),
           false;
  if (draco) return read_draco_glb(path, bytes, j, json_len, out, error);
  return read_tinygltf(path, bytes, j, binary, options, out, error);
}

bool load_glb(const std::filesystem::path& path, Mesh& out, std::string& error) {
  GlbModel model;
  if (!read_gltf(path, model, error)) return false;
  out = Mesh{};
  for (const auto& mesh : model.meshes)
    for (const auto& prim : mesh) {
      const uint32_t base = uint32_t(out.positions.size());
      out.positions.insert(out.positions.end(), prim.mesh.positions.begin(), prim.mesh.positions.end());
      out.normals.insert(out.normals.end(), prim.mesh.normals.begin(), prim.mesh.normals.end());
      out.uvs.insert(out.uvs.end(), prim.mesh.uvs.begin(), prim.mesh.uvs.end());
      for (uint32_t i : prim.mesh.indices) out.indices.push_back(base + i);
    }
  if (out.indices.empty()) {
    error = fmt::format("{}: no triangle mesh found", path.string());
    return false;
  }
  return true;
}

}  // namespace glint::vk
