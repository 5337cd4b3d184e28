// The pieces load_scene is made of, one file each: geometry (the .glb with
// node transforms and its lights), material bindings (through the compiler
// front end) and textures (through OpenImageIO).
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "glint/scene/scene.hpp"
#include "glint/runtime/gltf.hpp"
#include "json_fields.hpp"

namespace glint::scene::detail {

// Instances of every mesh node of the default scene (world = the product of
// the ancestors' transforms and the node's own) and the KHR_lights_punctual
// point lights placed by nodes. Errors name `label` (the .glb as the scene
// file names it) and the glTF JSON path.
bool load_geometry(const std::filesystem::path& glb, const std::string& label, const Errors& errors,
                   std::vector<Instance>& instances, std::vector<Light>& lights,
                   std::set<std::string>& material_names);

// The node's local transform (matrix, else T·R·S); false with `problem` and
// the offending property when a value is missing its size or not finite.
bool node_local(const vk::GlbNode& node, glm::dmat4& out, std::string& property, std::string& problem);

// "FILE.glint:NAME" → MaterialRef with FILE resolved against `base`.
bool parse_material_ref(const std::string& text, const std::filesystem::path& base, MaterialRef& out,
                        std::string& problem);

// Checks bound materials against the compiler front end: each file loads
// and analyses cleanly, each name exists and is concrete. Collects the
// textures and probes the materials use.
class MaterialChecker {
 public:
  // Empty result means fine; then `textures` holds the texture names the
  // material samples and `probe` the probe it reflects ("" when it does not).
  std::string check(const MaterialRef& ref, std::vector<std::string>& textures, std::string& probe);

 private:
  struct File;
  std::map<std::filesystem::path, std::shared_ptr<File>> files_;
};

// Decodes an image file to linear RGBA (sRGB decoded when `srgb`).
bool load_texture(const std::filesystem::path& file, bool srgb, ImageRGBA& out, std::string& problem);

}  // namespace glint::scene::detail
