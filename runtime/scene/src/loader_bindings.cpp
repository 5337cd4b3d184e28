// The glTF files a scene places and the materials its draws are bound to:
// every bound material file analysed once; binding tables at the top level,
// per file and per placement (the narrowest wins); each draw's parameter
// values and glTF textures; one warning per glTF material for what no
// bound material takes (docs/scene.md, "Composition", "glTF materials").
#include <array>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "glint/base/gltf_values.hpp"
#include "loader.hpp"

namespace glint::scene::detail {
namespace fs = std::filesystem;

namespace {

// The "FILE.glint:NAME" of a binding value: the string, or its "material".
const json* material_text(const json& v) {
  if (v.is_string()) return &v;
  if (v.is_object() && v.contains("material") && v["material"].is_string()) return &v["material"];
  return nullptr;
}

}  // namespace

void Loader::load_materials(const json& root) {
  std::vector<MaterialRef> refs;
  auto note = [&](const json& v) {
    MaterialRef ref;
    std::string ignore;
    if (const json* t = material_text(v);
        t && parse_material_ref(t->get<std::string>(), dir.empty() ? fs::path(".") : dir, ref, ignore))
      refs.push_back(ref);
  };
  auto note_table = [&](const json* table) {
    if (table && table->is_object())
      for (const auto& [key, v] : table->items()) note(v);
  };
  note_table(root.contains("materials") ? &root["materials"] : nullptr);
  for (const GltfFile& f : sources.files) note_table(f.bindings);
  for (const Placement& p : sources.placements) note_table(p.bindings);
  if (auto vs = root.find("views"); vs != root.end() && vs->is_array())
    for (const auto& v : *vs)
      if (auto objects = v.find("objects"); v.is_object() && objects != v.end() && objects->is_array())
        for (const auto& o : *objects)
          if (o.is_object() && o.contains("material")) note(o["material"]);
  materials.load(refs);
  scene.materials = materials.sources();
}

bool Loader::bind(const std::string& text, const std::string& field, MaterialRef& out, const Material*& material) {
  std::string problem;
  if (!parse_material_ref(text, dir.empty() ? fs::path(".") : dir, out, problem)) {
    errors.add(label, field, problem);
    return false;
  }
  std::vector<std::string> textures;
  problem = materials.check(out, material, textures);
  if (!problem.empty()) {
    errors.add(label, field, problem);
    // The front end's own messages, with their source lines, once a file.
    for (std::string& d : materials.details_once(out)) errors.out->push_back(std::move(d));
    return false;
  }
  for (const auto& t : textures)
    if (!is_gltf_texture(t)) texture_needs.push_back({field, out.name, t});
  return true;
}

std::optional<Loader::Bound> Loader::bind_value(const json& v, const std::string& field) {
  Bound b;
  b.field = field;
  if (v.is_string()) {
    if (!bind(v.get<std::string>(), field, b.ref, b.material)) return std::nullopt;
    return b;
  }
  if (!v.is_object()) {
    errors.add(label, field, "expected \"FILE.glint:NAME\" or {\"material\": \"FILE.glint:NAME\", \"params\": {...}}");
    return std::nullopt;
  }
  Object o(v, field, label, errors);
  std::string text;
  const bool have = o.string("material", text, true);
  const json* params = o.get("params");
  o.finish();
  if (!have || !bind(text, o.field("material"), b.ref, b.material)) return std::nullopt;
  if (params && !read_params(*params, o.field("params"), *b.material, label, errors, b.params)) return std::nullopt;
  return b;
}

std::map<std::string, Loader::Bound> Loader::read_table(const json* table, const std::string& field,
                                                        const std::set<std::string>& names, bool check,
                                                        const std::string& owner) {
  std::map<std::string, Bound> out;
  if (!table) return out;
  Object o(*table, field, label, errors);
  if (!o.ok()) return out;
  for (auto it = table->begin(); it != table->end(); ++it) {
    o.get(it.key());  // every key is a glTF material name, never unknown to the reader
    const std::string at = o.field(it.key());
    if (check && !names.count(it.key())) {
      errors.add(label, at,
                 fmt::format("\"{}\" is not a material of {} (it has: {})", it.key(), owner, fmt::join(names, ", ")));
      continue;
    }
    if (auto b = bind_value(it.value(), at)) out.emplace(it.key(), std::move(*b));
  }
  return out;
}

void Loader::decode_gltf_textures(const Material& m, GltfFile& file, GltfSource& source) {
  auto decode = [&](const vk::GltfTextureRef& t, const char* slot, const char* what,
                    std::shared_ptr<const GltfTexture>& out) {
    if (out || !t.present()) return;
    bool sampled = false;
    for (const ColorInput* c : {&m.ambient.color, &m.diffuse.color, &m.specular.color, &m.emissive})
      sampled = sampled || (c->texture && *c->texture == gltf_texture_name(slot));
    if (!sampled) return;
    const auto at = std::make_pair(&file, t.image);
    if (failed.count(at)) return;  // reported once, at its first draw
    auto& cached = decoded[at];
    if (!cached) {
      const vk::GltfImage& image = file.model.images[size_t(t.image)];
      auto img = std::make_shared<GltfTexture>();
      std::string problem;
      img->extension = image.mime_type == "image/jpeg" ? ".jpg" : ".png";
      img->bytes = image.bytes;
      if (!decode_texture(file.path.string() + "#" + image.name + img->extension, image.bytes, true, img->image,
                          problem)) {
        errors.add(file.label, fmt::format("images[{}]", t.image),
                   fmt::format("the {} of glTF material \"{}\" does not decode: {}", what, source.data.name, problem));
        decoded.erase(at);
        failed.insert(at);
        return;
      }
      cached = std::move(img);
    }
    out = cached;
  };
  decode(source.data.base_color_texture, "base_color", "baseColorTexture", source.base_color_texture);
  decode(source.data.emissive_texture, "emissive", "emissiveTexture", source.emissive_texture);
}

void Loader::bind_instance(Instance& inst, const Bound& b, const GltfFile& file) {
  inst.material = b.ref;
  std::vector<std::string> clamped;
  inst.params = param_values(*b.material, b.params, inst.gltf ? &inst.gltf->data : nullptr, clamped);
  if (!inst.gltf) return;
  // One warning per glTF material and binding: what the draw leaves unused.
  const std::string key = fmt::format("{}\n{}\n{}", file.label, inst.gltf->index, b.field);
  if (!warned.insert(key).second) return;
  std::vector<std::string> dropped = dropped_gltf_data(inst.gltf->data, *b.material, b.params);
  dropped.insert(dropped.end(), clamped.begin(), clamped.end());
  if (!dropped.empty())
    scene.warnings.push_back(fmt::format("{}: materials[{}] \"{}\": warning: bound to {} ({}), which does not take: {}",
                                         file.label, inst.gltf->index, inst.gltf->data.name, b.ref.name, b.field,
                                         fmt::join(dropped, ", ")));
}

void Loader::place_and_bind(Object& root) {
  sources.label = label;
  sources.dir = dir;
  sources.asset_root = scene.asset_root;
  sources.errors = errors;
  read_sources(root, sources);
  for (const GltfFile& f : sources.files) {
    scene.geometry.push_back(f.path);
    scene.geometry_files.insert(scene.geometry_files.end(), f.model.external_files.begin(),
                                f.model.external_files.end());
  }
  geometry_ok = !sources.files.empty();
  for (const GltfFile& f : sources.files) geometry_ok = geometry_ok && f.ok;
  load_materials(root.json_value());

  std::set<std::string> all_names;
  for (const GltfFile& f : sources.files)
    for (const auto& n : f.material_names()) all_names.insert(n);
  const auto top = read_table(root.get("materials"), "materials", all_names, geometry_ok,
                              sources.files.size() == 1 ? "the " + fs::path(sources.files[0].label).extension().string()
                                                        : "any file");
  std::vector<std::map<std::string, Bound>> per_file;
  for (const GltfFile& f : sources.files)
    per_file.push_back(read_table(f.bindings, key_path(f.field, "materials"), f.material_names(), f.ok, f.label));
  std::set<std::string> reported;
  for (const Placement& p : sources.placements) {
    GltfFile& file = sources.files[p.file];
    if (!file.ok) continue;
    const auto own = read_table(p.bindings, key_path(p.field, "materials"), file.material_names(), true, file.label);
    std::vector<Instance> instances;
    std::vector<Light> lights;
    walk_nodes(file, errors, p, instances, lights);
    scene.lights.insert(scene.lights.end(), lights.begin(), lights.end());
    for (Instance& inst : instances) {
      inst.probe = p.probe;
      const Bound* b = nullptr;
      using Table = std::map<std::string, Bound>;
      for (const Table* table : std::array<const Table*, 3>{&own, &per_file[p.file], &top})
        if (!b)
          if (auto it = table->find(inst.gltf_material); it != table->end()) b = &it->second;
      if (!b) {
        const bool listed = (p.bindings && p.bindings->contains(inst.gltf_material)) ||
                            (file.bindings && file.bindings->contains(inst.gltf_material)) ||
                            (root.get("materials") && root.get("materials")->contains(inst.gltf_material));
        if (!listed && reported.insert(file.label + "\n" + inst.gltf_material).second)
          errors.add(label, key_path("materials", inst.gltf_material),
                     fmt::format("glTF material \"{}\" (used by \"{}\"{}) is not bound to a glint material",
                                 inst.gltf_material, inst.name,
                                 sources.files.size() > 1 ? " in " + file.label : ""));
        continue;
      }
      decode_gltf_textures(*b->material, file, *file.sources[size_t(inst.gltf->index)]);
      bind_instance(inst, *b, file);
      scene.instances.push_back(std::move(inst));
    }
  }
}

}  // namespace glint::scene::detail
