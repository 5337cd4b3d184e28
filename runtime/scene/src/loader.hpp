// The state of one load_scene: the sections read so far and what the
// cross-references need. Its methods are spread over the files that read
// each part: scene.cpp (the top level and cross-references),
// loader_bindings.cpp (glTF files, placements and material bindings),
// loader_sections.cpp (textures, lights, probes, environment, views).
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "parts.hpp"

namespace glint::scene::detail {

struct Loader {
  std::string label;  // the scene file as the caller named it
  std::filesystem::path dir;  // its directory, for relative paths
  Errors errors;
  Scene scene;
  MaterialChecker materials;
  Sources sources;

  // A binding as read: the material, its definition and what it sets.
  struct Bound {
    MaterialRef ref;
    const Material* material = nullptr;
    std::map<std::string, ParamSetting> params;
    std::string field;
  };
  // Per bound material: the scene textures it samples, with the field that
  // bound it (for the error message).
  struct Need {
    std::string field, material, what;
  };
  std::vector<Need> texture_needs;
  // An explicit probe assignment and where it was given.
  struct Assignment {
    std::string field, probe;
  };
  std::vector<Assignment> assignments;

  size_t count_listed_lights = 0;
  bool geometry_ok = false, probes_ok = true;
  std::set<std::string> listed_textures;

  std::string path_label(const std::filesystem::path& rel) const {
    return (dir / rel).lexically_normal().string();
  }

  // scene.cpp
  void read_asset_root(Object& root);
  void file_name(Object& o, std::string& out);
  const json* array(Object& o, const std::string& key);
  void colour(Object& o, const std::string& key, glm::dvec3& out);
  void check_object_probes();
  void check_references();
  void check_names();
  void check_subjects();
  void check_assignments();

  // loader_bindings.cpp
  void load_materials(const json& root);
  bool bind(const std::string& text, const std::string& field, MaterialRef& out, const Material*& material);
  std::optional<Bound> bind_value(const json& v, const std::string& field);
  std::map<std::string, Bound> read_table(const json* table, const std::string& field,
                                          const std::set<std::string>& names, bool check, const std::string& owner);
  void place_and_bind(Object& root);
  void bind_instance(Instance& inst, const Bound& b, const GltfFile& file);
  void decode_gltf_textures(const Material& m, GltfFile& file, GltfSource& source);
  std::map<std::pair<const GltfFile*, int>, std::shared_ptr<const GltfTexture>> decoded;
  std::set<std::pair<const GltfFile*, int>> failed;  // images that did not decode (reported once)
  std::set<std::string> warned;

  // loader_sections.cpp
  void read_textures(Object& root);
  void read_lights(Object& root);
  void read_probes(Object& root);
  void read_probe(Object& o, Probe& p);
  bool read_proxy(Object& o, Probe& p);
  void read_environment(Object& root);
  void read_object(const json& j, const std::string& field, View& view);
  void read_views(Object& root);
  void read_view_clip(Object& o, View& v);
  void read_policy(Object& root);
  void read_assignments(Object& root);
};

}  // namespace glint::scene::detail
