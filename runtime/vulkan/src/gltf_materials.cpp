// glTF materials and images from the file's JSON: the PBR values a glint
// material can take (docs/scene.md, "glTF materials"), and what it cannot,
// so a build can name what it drops.
#include "gltf_parts.hpp"

#include <cmath>

#include <fmt/format.h>

namespace glint::vk::detail {
namespace {

using json = nlohmann::json;

// A finite number at `key` of `o`, or `fallback` when absent.
bool number_at(const json& o, const char* key, double fallback, double& out, std::string& error,
               const std::string& where) {
  out = fallback;
  const auto it = o.find(key);
  if (it == o.end()) return true;
  if (!it->is_number() || !std::isfinite(it->get<double>()))
    return error = fmt::format("{}.{} is not a finite number", where, key), false;
  out = it->get<double>();
  return true;
}

// `n` finite numbers at `key`, or `fallback` when absent.
template <size_t N>
bool numbers_at(const json& o, const char* key, std::array<double, N>& out, std::string& error,
                const std::string& where) {
  const auto it = o.find(key);
  if (it == o.end()) return true;
  if (!it->is_array() || it->size() != N)
    return error = fmt::format("{}.{} is not an array of {} numbers", where, key, N), false;
  for (size_t i = 0; i < N; ++i) {
    if (!(*it)[i].is_number() || !std::isfinite((*it)[i].get<double>()))
      return error = fmt::format("{}.{}[{}] is not a finite number", where, key, i), false;
    out[i] = (*it)[i].get<double>();
  }
  return true;
}

int integer_or(const json& o, const char* key, int fallback) {
  const auto it = o.find(key);
  return it != o.end() && it->is_number_integer() ? it->get<int>() : fallback;
}

// A textureInfo: its texture's image and sampler, checked against the lists.
bool texture_ref(const json& j, const json& info, GltfTextureRef& out, std::string& error, const std::string& where) {
  if (!info.is_object()) return error = where + " is not an object", false;
  const int t = integer_or(info, "index", -1);
  const json& textures = j.value("textures", json::array());
  if (t < 0 || size_t(t) >= textures.size() || !textures[size_t(t)].is_object())
    return error = fmt::format("{}.index {} names no texture", where, t), false;
  const json& tex = textures[size_t(t)];
  out.image = integer_or(tex, "source", -1);
  const size_t images = j.value("images", json::array()).size();
  if (out.image < 0 || size_t(out.image) >= images)
    return error = fmt::format("textures[{}].source names no image", t), false;
  out.texcoord = integer_or(info, "texCoord", 0);
  out.transformed = info.contains("extensions") && info["extensions"].is_object() &&
                    info["extensions"].contains("KHR_texture_transform");
  const int s = integer_or(tex, "sampler", -1);
  const json& samplers = j.value("samplers", json::array());
  if (s >= 0 && size_t(s) < samplers.size() && samplers[size_t(s)].is_object()) {
    out.wrap_s = integer_or(samplers[size_t(s)], "wrapS", 10497);
    out.wrap_t = integer_or(samplers[size_t(s)], "wrapT", 10497);
  }
  return true;
}

bool read_material(const json& j, const json& m, size_t i, GltfMaterial& out, std::string& error) {
  const std::string where = fmt::format("materials[{}]", i);
  if (!m.is_object()) return error = where + " is not an object", false;
  out.name = m.value("name", std::string());
  if (const auto pbr = m.find("pbrMetallicRoughness"); pbr != m.end() && pbr->is_object()) {
    const std::string w = where + ".pbrMetallicRoughness";
    if (!numbers_at(*pbr, "baseColorFactor", out.base_color, error, w) ||
        !number_at(*pbr, "metallicFactor", 1.0, out.metallic, error, w) ||
        !number_at(*pbr, "roughnessFactor", 1.0, out.roughness, error, w))
      return false;
    if (pbr->contains("baseColorTexture") &&
        !texture_ref(j, (*pbr)["baseColorTexture"], out.base_color_texture, error, w + ".baseColorTexture"))
      return false;
    out.metallic_roughness_texture = pbr->contains("metallicRoughnessTexture");
  }
  std::array<double, 3> emissive{0.0, 0.0, 0.0};
  if (!numbers_at(m, "emissiveFactor", emissive, error, where)) return false;
  if (m.contains("emissiveTexture") &&
      !texture_ref(j, m["emissiveTexture"], out.emissive_texture, error, where + ".emissiveTexture"))
    return false;
  double strength = 1.0;
  if (const auto ext = m.find("extensions"); ext != m.end() && ext->is_object())
    for (const auto& [name, value] : ext->items()) {
      if (name != "KHR_materials_emissive_strength") {
        out.extensions.push_back(name);
      } else if (value.is_object() && !number_at(value, "emissiveStrength", 1.0, strength, error, where + ".extensions." + name)) {
        return false;
      }
    }
  out.emissive = glm::dvec3(emissive[0], emissive[1], emissive[2]) * strength;
  out.normal_texture = m.contains("normalTexture");
  out.occlusion_texture = m.contains("occlusionTexture");
  out.alpha_mode = m.value("alphaMode", std::string("OPAQUE"));
  out.double_sided = m.value("doubleSided", false);
  return true;
}

}  // namespace

bool read_materials(const json& j, std::vector<GltfMaterial>& out, std::string& error) {
  out.clear();
  const auto list = j.find("materials");
  if (list == j.end()) return true;
  if (!list->is_array()) return error = "materials is not an array", false;
  for (size_t i = 0; i < list->size(); ++i) {
    GltfMaterial m;
    if (!read_material(j, (*list)[i], i, m, error)) return false;
    out.push_back(std::move(m));
  }
  return true;
}

std::string image_mime(const std::string& declared, const std::string& uri) {
  if (!declared.empty()) return declared;
  const auto dot = uri.rfind('.');
  const std::string ext = dot == std::string::npos ? "" : uri.substr(dot + 1);
  if (ext == "png" || ext == "PNG") return "image/png";
  if (ext == "jpg" || ext == "jpeg" || ext == "JPG" || ext == "JPEG") return "image/jpeg";
  return "";
}

std::string image_label(const std::string& name, size_t index) {
  return name.empty() ? fmt::format("images[{}]", index) : name;
}

bool read_chunk_images(const json& j, std::string_view bin, std::vector<GltfImage>& out, std::string& error) {
  out.clear();
  const json& images = j.value("images", json::array());
  const json& views = j.value("bufferViews", json::array());
  for (size_t i = 0; i < images.size(); ++i) {
    const json& im = images[i];
    GltfImage image;
    image.name = image_label(im.is_object() ? im.value("name", std::string()) : std::string(), i);
    const int v = im.is_object() ? integer_or(im, "bufferView", -1) : -1;
    if (v < 0 || size_t(v) >= views.size() || !views[size_t(v)].is_object())
      return error = fmt::format("images[{}]: a Draco-compressed file's images must lie in its binary chunk", i), false;
    const json& view = views[size_t(v)];
    const double off = view.value("byteOffset", 0.0), len = view.value("byteLength", 0.0);
    if (!(off >= 0 && len >= 0 && off + len <= double(bin.size())))
      return error = fmt::format("images[{}]: bufferViews[{}] lies outside the binary chunk", i, v), false;
    image.mime_type = image_mime(im.value("mimeType", std::string()), "");
    image.bytes = std::string(bin.substr(size_t(off), size_t(len)));
    out.push_back(std::move(image));
  }
  return true;
}

}  // namespace glint::vk::detail
