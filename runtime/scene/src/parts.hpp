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
// External buffers and images must lie under `asset_root`; the files read
// for them are appended to `external_files`.
bool load_geometry(const std::filesystem::path& glb, const std::string& label, const Errors& errors,
                   const std::filesystem::path& asset_root, std::vector<Instance>& instances,
                   std::vector<Light>& lights, std::set<std::string>& material_names,
                   std::vector<std::filesystem::path>& external_files);

// The node's local transform (matrix, else T·R·S); false with `problem` and
// the offending property when a value is missing its size or not finite.
bool node_local(const vk::GlbNode& node, glm::dmat4& out, std::string& property, std::string& problem);

// "FILE.glint:NAME" → MaterialRef with FILE resolved against `base`.
bool parse_material_ref(const std::string& text, const std::filesystem::path& base, MaterialRef& out,
                        std::string& problem);

// Checks bound materials against the compiler front end, over every bound
// file loaded and analysed once (load): each file compiles, each name is
// defined in the file or what it imports and is concrete. Collects the
// textures and probes the materials use.
class MaterialChecker {
 public:
  // Loads every file `refs` name (those that exist), with their imports.
  void load(const std::vector<MaterialRef>& refs);
  // Empty result means fine; then `textures` holds the texture names the
  // material samples and `probe` the probe it reflects ("" when it does not).
  std::string check(const MaterialRef& ref, std::vector<std::string>& textures, std::string& probe) const;
  std::shared_ptr<const AnalyzedSources> sources() const { return sources_; }
  // The front end's errors in the files `ref` reads, formatted with their
  // source lines (at most kMaxDetails), the first time a file is asked for:
  // a file bound many times is explained once.
  std::vector<std::string> details_once(const MaterialRef& ref);
  static constexpr size_t kMaxDetails = 10;

 private:
  // The errors in the files `index` reads.
  std::vector<const Diagnostic*> errors_in(size_t index) const;
  std::shared_ptr<const AnalyzedSources> sources_;
  std::set<std::filesystem::path> explained_;
};

// Decodes an image file to linear RGBA (sRGB decoded when `srgb`).
bool load_texture(const std::filesystem::path& file, bool srgb, ImageRGBA& out, std::string& problem);
// The same for an image file's bytes already in memory; `name` gives the
// format (by extension) and the messages.
bool decode_texture(const std::filesystem::path& name, std::string bytes, bool srgb, ImageRGBA& out,
                    std::string& problem);

}  // namespace glint::scene::detail
